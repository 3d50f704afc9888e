#!/usr/bin/env bash
# Two platen walls squeeze a small bonded disc; the top platen is the loading
# source. The run stops on the platen's displacement, reports a non-zero peak
# force, and history.csv carries both platens' forces: equal and opposite,
# and the loading force is the top platen's.
set -u
debond=$1; root=$2
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
"$debond" --threads 1 run "$root/tests/runs/platen-disc.toml" -o "$tmp/run" > "$tmp/log" 2>&1 ||
  { cat "$tmp/log"; echo "run failed"; exit 1; }
/usr/bin/python3 - "$tmp/run" <<'PY'
import csv, json, sys
run = sys.argv[1]
rows = list(csv.DictReader(open(f"{run}/history.csv")))
for c in ["wall_top_fx_N", "wall_top_fy_N", "wall_top_disp_m", "wall_bottom_fy_N", "wall_bottom_disp_m"]:
    assert c in rows[0], f"no column {c}"
last = rows[-1]
disp = float(last["disp_m"])
assert disp >= 0.3e-6 and disp < 0.31e-6, f"stopped at {disp} m, not at the 0.3 um displacement"
assert abs(float(last["wall_top_disp_m"]) - disp) < 1e-15, last
assert float(last["wall_bottom_disp_m"]) == 0
top, bottom, force = float(last["wall_top_fy_N"]), float(last["wall_bottom_fy_N"]), float(last["force_x_N"])
assert top > 0 and bottom < 0, (top, bottom)
assert force == top, (force, top)
assert abs(top + bottom) < 0.05 * top, f"platen forces {top} and {bottom} N are not equal and opposite"
res = json.load(open(f"{run}/summary.json"))["results"]
peak = res["peak_force_x_N"]
assert peak > 0 and peak >= 0.99 * force, f"peak force {peak} N, last force {force} N"
assert res["displacement_at_peak_m"] > 0
print(f"stopped at {disp * 1e6:.3f} um, peak {peak:.4g} N, platens {top:.4g} / {bottom:.4g} N")
PY
[ $? -eq 0 ] || exit 1

# The same squeeze with the platen's speed ramped up over 2 us: its travel
# follows v t^2 / (2 T) during the ramp and v (t - T / 2) after it.
"$debond" --threads 1 run "$root/tests/runs/platen-disc.toml" -o "$tmp/ramp" \
  --set "wall[1].ramp_time=2e-6" > "$tmp/log" 2>&1 || { cat "$tmp/log"; echo "ramp run failed"; exit 1; }
/usr/bin/python3 - "$tmp/ramp" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(f"{sys.argv[1]}/history.csv")))
v, T = 0.05, 2e-6
worst = 0
for r in rows:
    t, d = float(r["time_s"]), float(r["wall_top_disp_m"])
    exact = v * t * t / (2 * T) if t <= T else v * (t - T / 2)
    worst = max(worst, abs(d - exact))
assert worst < 1e-15, f"ramped platen off its closed-form travel by {worst} m"
assert float(rows[-1]["disp_m"]) >= 0.3e-6
print(f"ramped platen within {worst:.1e} m of v t^2 / 2T, stopped at {float(rows[-1]['disp_m']) * 1e6:.3f} um")
PY
