#!/usr/bin/env bash
# `debond dcb` (docs/virtual-tests.md section 4) on a short, coarse DCB
# (tests/runs/dcb-small.toml): the run folder holds history.csv,
# interface.csv, beam_theory.csv, scenario.toml and summary.json with status
# "completed", the arm's measured modulus (the bond modulus, for a square
# lattice pulled along a row) and the beam-theory comparison (the closed
# forms of beam theory from that modulus); the softening energy per new
# crack area is the interface's G. An existing -o folder is refused, --force
# takes the next free name and gives the same history bit for bit; bad
# input exits 2 with nothing written. Then `debond study` with command =
# "dcb": a dry run lists the run and the post-processing script, a real
# one-run study writes summary.csv and runs the script, a second call redoes
# nothing, a run folder left without a summary is run again, and a missing
# script is a file:line error.
set -u
debond=$(cd "$(dirname "$1")" && pwd)/$(basename "$1"); root=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
scenario="$root/tests/runs/dcb-small.toml"
fail=0
bad() { echo "FAIL: $*"; fail=1; }

# 1. One run, with its plots.
"$debond" dcb "$scenario" -o "$tmp/a" > "$tmp/1.out" 2> "$tmp/1.err"; rc=$?
[ "$rc" -eq 0 ] || { bad "debond dcb: exit $rc"; cat "$tmp/1.out" "$tmp/1.err"; }
for f in history.csv interface.csv beam_theory.csv scenario.toml summary.json; do
  [ -s "$tmp/a/$f" ] || bad "no $f in the run folder: $(ls "$tmp/a")"
done
if /usr/bin/python3 -c "import matplotlib" 2> /dev/null; then
  for f in force-opening.png crack-length.png interface.png; do
    [ -s "$tmp/a/$f" ] || bad "no plot $f: $(ls "$tmp/a")"
  done
fi
grep -q "100.0%" "$tmp/1.err" || bad "no progress bar on stderr: $(cat "$tmp/1.err")"
/usr/bin/python3 - "$tmp/a" <<'PY' || fail=1
import csv, json, math, sys
d = sys.argv[1]
s = json.load(open(f"{d}/summary.json"))
err = []
def near(name, got, want, rel):
    if not (abs(got - want) <= rel * abs(want)):
        err.append(f"{name} = {got:.6g}, expected {want:.6g} (within {100 * rel:g} %)")
if s.get("status") != "completed":
    err.append(f"status {s.get('status')!r}")
# The arm: a square lattice pulled along a row carries tension in the
# parallel bonds only, so its modulus is the bond modulus, 60 GPa.
E = s["arm"]["modulus_Pa"]
near("arm modulus", E, 60e9, 0.01)
bt, r = s["beam_theory"], s["results"]
b, h, G = 1.0, 1e-3, 100.0  # width (thickness 1 m), arm thickness, interface G
near("beam_theory.modulus_Pa", bt["modulus_Pa"], E, 1e-12)
near("beam_theory.arm_thickness_m", bt["arm_thickness_m"], h, 1e-9)
near("beam_theory.fracture_energy_J_per_m2", bt["fracture_energy_J_per_m2"], G, 1e-12)
I = b * h**3 / 12
near("beam_theory.inertia_m4", bt["inertia_m4"], I, 1e-9)
# The initial crack: from the pulled column (x = R = 0.5 mm) to the first
# bonded contact beyond x = 20 mm (x = 20.5 mm).
a0 = r["initial_crack_m"]
near("initial crack", a0, 20e-3, 1e-6)
# Beam theory of a rigidly held cantilever pair: delta = 2 P a^3 / (3 E I),
# the crack starts at P = sqrt(G b E I) / a.
near("elastic_compliance_simple", r["elastic_compliance_simple_m_per_N"], 2 * a0**3 / (3 * E * I), 1e-9)
near("peak_force_simple", r["peak_force_simple_N"], math.sqrt(G * b * E * I) / a0, 1e-9)
# The DEM's elastic branch lies between rigid-root and root-rotation theory.
c = r["elastic_compliance_m_per_N"]
if not (r["elastic_compliance_simple_m_per_N"] < c < 1.02 * r["elastic_compliance_corrected_m_per_N"]):
    err.append(f"elastic compliance {c:.4g} m/N outside [{r['elastic_compliance_simple_m_per_N']:.4g}, "
               f"{r['elastic_compliance_corrected_m_per_N']:.4g}]")
# The crack grew, and each unit of new crack area took G.
if not r["final_crack_length_m"] > a0 + 2e-3:
    err.append(f"the crack did not grow: {r['final_crack_length_m']}")
near("softening energy per crack area", r["softening_dissipated_per_crack_area_J_per_m2"], G, 0.05)
rows = list(csv.DictReader(open(f"{d}/history.csv")))
if len(rows) < 500:
    err.append(f"history.csv has {len(rows)} rows")
near("last opening", float(rows[-1]["opening_m"]), 3e-3, 0.01)
openings = {row["opening_m"] for row in csv.DictReader(open(f"{d}/interface.csv"))}
if len(openings) != 6:
    err.append(f"interface.csv has {len(openings)} openings, expected 6")
bt_rows = list(csv.DictReader(open(f"{d}/beam_theory.csv")))
if len(bt_rows) < 100:
    err.append(f"beam_theory.csv has {len(bt_rows)} rows")
for e in err:
    print("FAIL:", e)
sys.exit(1 if err else 0)
PY

# 2. An existing folder: refused before anything is built; --force: the
#    next free name, and the same history bit for bit.
"$debond" dcb "$scenario" -o "$tmp/a" --no-plot > "$tmp/2.out" 2> "$tmp/2.err"; rc=$?
if [ "$rc" -ne 2 ] || ! grep -q "already exists" "$tmp/2.err" || ! grep -q -- "--force" "$tmp/2.err"; then
  bad "existing -o: exit $rc, expected 2 with 'already exists' and the --force hint"; cat "$tmp/2.err"
fi
grep -q "particles" "$tmp/2.out" && bad "existing -o: the specimen was built before the refusal"
"$debond" dcb "$scenario" -o "$tmp/a" --force --no-plot > /dev/null 2> "$tmp/3.err" || bad "--force: exit $?"
[ -d "$tmp/a-2" ] || bad "--force did not write to a-2: $(ls "$tmp")"
cmp -s "$tmp/a/history.csv" "$tmp/a-2/history.csv" || bad "a second run's history.csv differs"

# 3. Bad input: exit 2, file:line (or the command line) named, nothing written.
"$debond" dcb "$scenario" -o "$tmp/bad" --set specimen.radius=-1 > /dev/null 2> "$tmp/4.err"; rc=$?
[ "$rc" -eq 2 ] || bad "bad --set: exit $rc, expected 2"
grep -q "specimen.radius" "$tmp/4.err" || bad "bad --set: the key is not named: $(cat "$tmp/4.err")"
printf 'include = ["%s"]\nname = "dcb-bad"\n[specimen]\nradius = "half a mm"\n' "$scenario" > "$tmp/bad.toml"
"$debond" dcb "$tmp/bad.toml" -o "$tmp/bad" > /dev/null 2> "$tmp/5.err"; rc=$?
[ "$rc" -eq 2 ] || bad "bad file: exit $rc, expected 2"
grep -q "bad.toml:4:" "$tmp/5.err" || bad "bad file: no file:line: $(cat "$tmp/5.err")"
# A scenario that is no DCB (no arms pulled apart): refused after building it.
"$debond" dcb "$root/tests/runs/tension-small.toml" -o "$tmp/bad" > /dev/null 2> "$tmp/6.err"; rc=$?
[ "$rc" -eq 2 ] || bad "no DCB: exit $rc, expected 2: $(cat "$tmp/6.err")"
grep -q "tension-small.toml: " "$tmp/6.err" || bad "no DCB: the file is not named: $(cat "$tmp/6.err")"
[ -e "$tmp/bad" ] && bad "bad input wrote $tmp/bad"

# 4. A study of DCB runs.
cat > "$tmp/study.toml" <<EOT
name = "dcb-one"
command = "dcb"
scenario = "$scenario"
post = "$root/scripts/plot_dcb.py"
EOT
out="$tmp/study"
"$debond" study "$tmp/study.toml" -o "$out" --dry-run > "$tmp/7.out" 2>&1 || { bad "dry run: exit $?"; cat "$tmp/7.out"; }
grep -q "^  start    dcb-small: .* dcb .*dcb-small.toml -o $out/dcb-small" "$tmp/7.out" ||
  bad "dry run: no 'debond dcb' run: $(cat "$tmp/7.out")"
grep -q "^  post     /usr/bin/python3 .*plot_dcb.py $out $out/dcb-small" "$tmp/7.out" ||
  bad "dry run: no post-processing line: $(cat "$tmp/7.out")"
[ -e "$out" ] && bad "a dry run made the study folder"
"$debond" study "$tmp/study.toml" -o "$out" > "$tmp/8.out" 2>&1; rc=$?
[ "$rc" -eq 0 ] || { bad "study: exit $rc"; cat "$tmp/8.out"; }
/usr/bin/python3 - "$out/summary.csv" "$tmp/a/summary.json" <<'PY' || fail=1
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1])))
ref = json.load(open(sys.argv[2]))["results"]
if len(rows) != 1 or rows[0]["run"] != "dcb-small" or rows[0]["status"] != "completed":
    sys.exit(f"FAIL: summary.csv rows {rows}")
# The same run as `debond dcb` by hand: the same numbers.
for k in ("peak_force_N", "peak_force_simple_N", "propagation_mean_error", "final_crack_length_m"):
    if float(rows[0]["results." + k]) != ref[k]:
        sys.exit(f"FAIL: results.{k} = {rows[0]['results.' + k]}, by hand {ref[k]}")
PY
cmp -s "$tmp/a/history.csv" "$out/dcb-small/history.csv" || bad "the study's history.csv differs from the run's"
[ -s "$out/dcb-small/run.log" ] || bad "no run.log"
if /usr/bin/python3 -c "import matplotlib" 2> /dev/null; then
  for f in curves.png force-opening.png crack-length.png interface-traction.png interface-dcb-small.png; do
    [ -s "$out/$f" ] || bad "no $f in the study folder: $(ls "$out")"
  done
fi
"$debond" study "$tmp/study.toml" -o "$out" --dry-run > "$tmp/9.out" 2>&1
grep -q "^  done     dcb-small" "$tmp/9.out" || bad "the completed run is not done: $(cat "$tmp/9.out")"
# A run stopped part way (its folder has scenario.toml, no summary): run again.
rm "$out/dcb-small/summary.json" "$out/dcb-small/history.csv"
"$debond" study "$tmp/study.toml" -o "$out" > "$tmp/10.out" 2>&1 || { bad "restart: exit $?"; cat "$tmp/10.out"; }
grep -q "1 to start" "$tmp/10.out" || bad "the unfinished run was not started again: $(cat "$tmp/10.out")"
cmp -s "$tmp/a/history.csv" "$out/dcb-small/history.csv" || bad "the rerun's history.csv differs"
# A missing post-processing script: the study file's line, nothing written.
printf 'command = "dcb"\nscenario = "%s"\npost = "no-such-script.py"\n' "$scenario" > "$tmp/nopost.toml"
"$debond" study "$tmp/nopost.toml" -o "$tmp/nopost" > /dev/null 2> "$tmp/11.err"; rc=$?
[ "$rc" -eq 2 ] || bad "missing post script: exit $rc, expected 2"
grep -q "nopost.toml:3:.*post" "$tmp/11.err" || bad "missing post script: no file:line: $(cat "$tmp/11.err")"
[ -e "$tmp/nopost" ] && bad "a bad study wrote its folder"
exit $fail
