#!/usr/bin/env bash
# The [thermal] stage in a 3D run (docs/models.md section 8): the 3D tension
# bar cooled by 5 K before it is pulled (its material given an expansion
# coefficient, the stage in 2 increments of 300 steps): the run reports the
# stage; a run killed after its first checkpoint and resumed ends with the
# same history.csv and final state as an uninterrupted one (the resume does
# not apply the stage again); [thermal] in a 2D scenario is refused (exit 2).
set -u
debond=$1; root=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAILED: $*"; exit 1; }
set_t=(--set 'material[0].thermal_expansion=6e-5' --set thermal.delta_T=-5
       --set thermal.increments=2 --set thermal.relax_steps=300
       --set stop.displacement=4e-7 --set output.checkpoint_every=1500
       --set output.record_every=10 --set output.vtu_every=0)
"$debond" --threads 1 run "$root/scenarios/3d/tension.toml" -o "$tmp/straight" "${set_t[@]}" \
  > "$tmp/t.log" 2>&1 || { cat "$tmp/t.log"; fail "straight run"; }
grep -q "thermal stage: dT = -5 K in 2 increments, 600 steps; largest radius change 0.03 %" \
  "$tmp/t.log" || { cat "$tmp/t.log"; fail "no thermal stage line"; }
grep -q '^delta_T = -5' "$tmp/straight/scenario.toml" || fail "scenario.toml has no [thermal]"

"$debond" --threads 1 run "$root/scenarios/3d/tension.toml" -o "$tmp/killed" "${set_t[@]}" \
  > /dev/null 2>&1 &
pid=$!
for _ in $(seq 1 1500); do
  [ -f "$tmp/killed/checkpoint.dbw" ] && [ "$(wc -l < "$tmp/killed/history.csv" 2>/dev/null || echo 0)" -gt 200 ] && break
  sleep 0.02
done
kill -9 "$pid" 2> /dev/null; wait "$pid" 2> /dev/null
[ -f "$tmp/killed/summary.json" ] && fail "the run finished before it could be killed; nothing tested"
[ -f "$tmp/killed/checkpoint.dbw" ] || fail "no checkpoint written"
"$debond" --threads 1 resume "$tmp/killed" > "$tmp/r.log" 2>&1 || { cat "$tmp/r.log"; fail "resume"; }
grep -q "thermal stage" "$tmp/r.log" && fail "the resume ran the thermal stage again"
cmp -s "$tmp/straight/history.csv" "$tmp/killed/history.csv" ||
  { diff "$tmp/straight/history.csv" "$tmp/killed/history.csv" | head -5; fail "history.csv differs"; }
cmp -s "$tmp/straight/final.dbw" "$tmp/killed/final.dbw" || fail "final.dbw differs"

# 2D: refused at the section, exit code 2, nothing written.
printf '[[material]]\nname = "m"\ncontact_modulus = 1e9\n[[group]]\nname = "all"\nmaterial = "m"\n[specimen]\nkind = "square"\nradius = "1 um"\nregion = { shape = "rectangle", min = [0, 0], max = ["10 um", "10 um"] }\n[stop]\nsteps = 1\n[thermal]\ndelta_T = -100\n' > "$tmp/two.toml"
"$debond" run "$tmp/two.toml" -o "$tmp/two" > "$tmp/two.log" 2>&1
rc=$?
[ "$rc" -eq 2 ] || { cat "$tmp/two.log"; fail "2D [thermal]: exit code $rc, not 2"; }
grep -q "two.toml:13:.*thermal: \[thermal\] is available in 3D only" "$tmp/two.log" ||
  { cat "$tmp/two.log"; fail "2D [thermal]: message"; }
[ -e "$tmp/two" ] && fail "2D [thermal]: a run folder was written"
echo "thermal stage ran before loading; killed and resumed bit for bit without a second stage ($(wc -l < "$tmp/straight/history.csv") lines); refused in 2D"
