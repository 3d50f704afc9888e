#!/usr/bin/env bash
# The paper's microbond study (Figs. 14-17): the five vise variants, then one
# plot of the five cutting-force curves (our Fig. 17).
#   scripts/microbond_study.sh [OUT] [extra debond run options...]
# e.g. scripts/microbond_study.sh runs/study --set world.density_scale=400
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-runs/microbond-study}; shift || true
debond=${DEBOND:-$root/build/debond}
mkdir -p "$out"
variants=(vertical-7 vertical-14 inclined-7 inclined-14 inclined-30)
for v in "${variants[@]}"; do
  [ -f "$out/$v/summary.json" ] && continue
  "$debond" run "$root/scenarios/paper/microbond-$v.toml" -o "$out/$v" --force "$@"
done
files=(); labels=()
for v in "${variants[@]}"; do files+=("$out/$v/history.csv"); labels+=(--label "${v/-/ } deg"); done
/usr/bin/python3 "$root/scripts/plot_history.py" "${files[@]}" "${labels[@]}" --x disp_m --y force_x_N \
  --xscale 1e6 --yscale 1e-3 --xlabel "cutting displacement (um)" \
  --ylabel "cutting force (kN per m thickness)" --out "$out/fig17-cutting-force.png"
echo "wrote $out/fig17-cutting-force.png"
for v in "${variants[@]}"; do
  /usr/bin/python3 -c "import json,sys; r=json.load(open('$out/$v/summary.json'))['results']; print(f\"$v: peak {r['peak_force_x_N']/1e3:.2f} kN at {r['displacement_at_peak_m']*1e6:.1f} um, debonded {r['debonded_length_m']*1e6:.0f} um\")"
done
