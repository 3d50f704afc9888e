#!/usr/bin/env bash
# The 3D example scenarios end to end: both pass `debond check`; a short
# compression run and a tension run write the sphere world's run folder
# (history with the 3D loading and wall columns, summary with dimension 3,
# 3D world files that `debond info` reads); the tension run killed with
# SIGKILL and resumed ends with the same history.csv and final state as an
# uninterrupted one.
set -u
debond=$1; root=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAILED: $*"; exit 1; }
for s in compression tension; do
  "$debond" check "$root/scenarios/3d/$s.toml" > /dev/null 2> "$tmp/check.err" ||
    { cat "$tmp/check.err"; fail "debond check scenarios/3d/$s.toml"; }
done

"$debond" --threads 1 run "$root/scenarios/3d/compression.toml" -o "$tmp/c" \
  --set stop.displacement=2e-8 > "$tmp/c.log" 2>&1 || { cat "$tmp/c.log"; fail "compression run"; }
for f in history.csv summary.json specimen.dbw final.dbw scenario.toml; do
  [ -f "$tmp/c/$f" ] || fail "compression run wrote no $f"
done
head -1 "$tmp/c/history.csv" | grep -q '^time_s,step,disp_m,force_N,disp_x_m,disp_y_m,disp_z_m,force_x_N,force_y_N,force_z_N,' ||
  fail "history.csv header: $(head -1 "$tmp/c/history.csv")"
head -1 "$tmp/c/history.csv" | grep -q 'wall_top_fx_N,wall_top_fy_N,wall_top_fz_N,wall_top_disp_m' ||
  fail "no columns of wall top"
grep -q '"dimension": 3' "$tmp/c/summary.json" || fail "summary.json has no dimension 3"
# The top wall moved down 2e-8 m: the last row's disp_m and disp_z_m.
tail -1 "$tmp/c/history.csv" | awk -F, '{ if ($3 < 2e-8 || $3 > 2.01e-8 || $7 > -2e-8 || $7 < -2.01e-8) exit 1 }' ||
  fail "final displacement: $(tail -1 "$tmp/c/history.csv" | cut -d, -f1-7)"
"$debond" info "$tmp/c/final.dbw" > "$tmp/info.json" || fail "debond info final.dbw"
grep -q '"dimension": 3' "$tmp/info.json" || fail "info: not dimension 3"
grep -q '"particles": ' "$tmp/info.json" || fail "info: no particle count"
# export writes a sphere world as CSV: one row per sphere with z and the
# vector velocity and spin, the resolved scenario's density (no scaling);
# a LAMMPS data file is refused (exit 2, nothing written).
"$debond" export "$tmp/c" --format lammps -o "$tmp/exl" > /dev/null 2> "$tmp/ex.err"; rc=$?
[ $rc -eq 2 ] || fail "LAMMPS export of a 3D run: exit $rc"
grep -q "is a 3D (sphere) run: export writes it as CSV only" "$tmp/ex.err" ||
  fail "LAMMPS export of a 3D run: $(cat "$tmp/ex.err")"
[ ! -e "$tmp/exl" ] || fail "LAMMPS export of a 3D run wrote $(ls "$tmp/exl")"
"$debond" export "$tmp/c" --format csv -o "$tmp/ex" > "$tmp/ex.out" 2>&1 || { cat "$tmp/ex.out"; fail "CSV export of a 3D run"; }
[ "$(head -1 "$tmp/ex/particles.csv")" = "x,y,z,radius,group,tag,vx,vy,vz,wx,wy,wz,density" ] ||
  fail "3D particles.csv header: $(head -1 "$tmp/ex/particles.csv")"
n=$(grep -o '"particles": [0-9]*' "$tmp/info.json" | head -1 | grep -o '[0-9]*$')
[ "$(($(wc -l < "$tmp/ex/particles.csv") - 1))" = "$n" ] || fail "3D particles.csv rows against $n spheres"
python3 - "$tmp/ex/particles.csv" "$tmp/c/scenario.toml" <<'PY' || fail "3D particles.csv density"
import sys, re
rows = [l.split(",") for l in open(sys.argv[1]).read().split("\n")[1:] if l]
dens = set(round(float(r[12]), 6) for r in rows)
text = open(sys.argv[2]).read()
want = set(round(float(v), 6) for v in re.findall(r"^density = ([0-9.e+-]+)", text, re.M))
assert dens <= want and dens, (dens, want)
PY
"$debond" export "$tmp/c" --format csv -o "$tmp/ex" > /dev/null 2>&1 && fail "a second 3D export overwrote the files"

# Kill and resume, against a straight run.
set_t=(--set stop.displacement=6e-7 --set output.checkpoint_every=2000 --set output.record_every=10)
"$debond" --threads 1 run "$root/scenarios/3d/tension.toml" -o "$tmp/straight" "${set_t[@]}" \
  > "$tmp/t.log" 2>&1 || { cat "$tmp/t.log"; fail "straight tension run"; }
"$debond" --threads 1 run "$root/scenarios/3d/tension.toml" -o "$tmp/killed" "${set_t[@]}" \
  > /dev/null 2>&1 &
pid=$!
for _ in $(seq 1 600); do
  [ -f "$tmp/killed/checkpoint.dbw" ] && [ "$(wc -l < "$tmp/killed/history.csv" 2>/dev/null || echo 0)" -gt 400 ] && break
  sleep 0.02
done
kill -9 "$pid" 2> /dev/null; wait "$pid" 2> /dev/null
[ -f "$tmp/killed/summary.json" ] && fail "the run finished before it could be killed; nothing tested"
[ -f "$tmp/killed/checkpoint.dbw" ] || fail "no checkpoint written"
"$debond" --threads 1 resume "$tmp/killed" > "$tmp/r.log" 2>&1 || { cat "$tmp/r.log"; fail "resume"; }
cmp -s "$tmp/straight/history.csv" "$tmp/killed/history.csv" ||
  { diff "$tmp/straight/history.csv" "$tmp/killed/history.csv" | head -5; fail "history.csv differs"; }
cmp -s "$tmp/straight/final.dbw" "$tmp/killed/final.dbw" || fail "final.dbw differs"
echo "3D scenarios checked; compression ran; tension killed and resumed bit for bit ($(wc -l < "$tmp/straight/history.csv") lines)"
