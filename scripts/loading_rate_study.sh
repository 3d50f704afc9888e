#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: debond authors
#
# Loading-rate convergence (paper Fig. 5, docs/virtual-tests.md section 2): runs the
# virtual tension test of a scenario at the grip speeds 0.02, 0.05, 0.1, 0.2
# and 1.0 m/s (each grip; --set overrides of the two [[boundary]]
# velocities) and overlays the five stress-strain curves on one plot with
# scripts/plot_history.py. Each run keeps its own folder with tension.csv and
# summary.json (modulus, peak, wall time).
#
# Usage: scripts/loading_rate_study.sh [SCENARIO] [OUTDIR] [SPEEDS...]
#   SCENARIO  default scenarios/paper/loading-rate.toml (the fibre strip);
#             scenarios/paper/epoxy-tension.toml gives the epoxy study
#   OUTDIR    default runs/loading-rate (must not exist yet)
#   SPEEDS    default 0.02 0.05 0.1 0.2 1.0 (m/s)
# Environment: DEBOND (the debond binary, default build/debond), THREADS
# (default 1).
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
scenario="${1:-$here/scenarios/paper/loading-rate.toml}"
out="${2:-runs/loading-rate}"
shift $(( $# > 2 ? 2 : $# ))
speeds=("$@")
[ ${#speeds[@]} -gt 0 ] || speeds=(0.02 0.05 0.1 0.2 1.0)
debond="${DEBOND:-$here/build/debond}"
threads="${THREADS:-1}"

if [ -e "$out" ]; then
  echo "loading_rate_study: '$out' exists; give another output folder" >&2
  exit 2
fi
mkdir -p "$out"

csvs=()
labels=()
for v in "${speeds[@]}"; do
  dir="$out/v$v"
  echo "== v = $v m/s -> $dir"
  "$debond" --threads "$threads" tension "$scenario" -o "$dir" \
    --set "boundary[0].velocity=[-$v, 0]" --set "boundary[1].velocity=[$v, 0]"
  csvs+=("$dir/tension.csv")
  labels+=(--label "v = $v m/s")
done

overlays=()
for c in "${csvs[@]:1}"; do overlays+=(--overlay "$c"); done
/usr/bin/python3 "$here/scripts/plot_history.py" "${csvs[0]}" "${overlays[@]}" "${labels[@]}" \
  --x strain --y stress_Pa --xscale 100 --yscale 1e-6 \
  --xlabel "strain (%)" --ylabel "stress (MPa)" \
  --title "Loading-rate convergence ($(basename "$scenario" .toml))" \
  --out "$out/stress-strain.png"

# One line per speed: modulus and peak from each run's summary.json.
/usr/bin/python3 - "$out" "${speeds[@]}" <<'EOF'
import json, sys
out, speeds = sys.argv[1], sys.argv[2:]
rows = []
for v in speeds:
    s = json.load(open(f"{out}/v{v}/summary.json"))
    r = s["results"]
    rows.append((v, r["modulus_Pa"], r["grip_modulus_Pa"], r["peak_stress_Pa"],
                 s["performance"]["wall_time_s"]))
ref = rows[0]
print(f"{'v (m/s)':>8} {'E (GPa)':>9} {'dE':>8} {'E grip':>9} {'peak (MPa)':>11} {'dpeak':>8} {'wall (s)':>9}")
for v, e, eg, peak, wall in rows:
    print(f"{v:>8} {e*1e-9:9.4g} {100*(e/ref[1]-1):+7.2f}% {eg*1e-9:9.4g} {peak*1e-6:11.4g} "
          f"{100*(peak/ref[3]-1):+7.2f}% {wall:9.0f}")
EOF
echo "plot: $out/stress-strain.png"
