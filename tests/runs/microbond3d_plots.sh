#!/usr/bin/env bash
# scripts/microbond3d_plots.py on hand-made run folders shaped as a 3D
# microbond run writes them (summary.json results.microbond, history.csv
# blade columns): three runs (one with the IFSS key, two where it is computed
# from F_max / (pi d_f L_e), d_f from fibre_radius_m or the default) give
# three PNG files and one table line each, sorted by L_e, with the
# closed-form IFSS; called as a study's post script (the study folder first)
# the plots go into the study folder; other key and column names work through
# the options; a missing key or column exits 2 naming the file and key.
# Skipped (77) where matplotlib is missing.
set -u
root=$2
script="$root/scripts/microbond3d_plots.py"
py=/usr/bin/python3
"$py" -c 'import matplotlib' 2> /dev/null || { echo "SKIP: no matplotlib for $py"; exit 77; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
bad() { echo "FAIL: $*"; fail=1; }

# run LE_UM FMAX [IFSS] [RF_M]: a run folder with a summary and a short force curve.
run() {
  local d="$tmp/study/le-$1"; mkdir -p "$d"
  local le_m; le_m=$(awk -v l="$1" 'BEGIN { printf "%.10g", l * 1e-6 }')
  local extra=${3:+, \"IFSS_MPa\": $3}
  extra="$extra${4:+, \"fibre_radius_m\": $4}"
  printf '{"name": "le-%s", "results": {"microbond": {"F_max_N": %s, "embedded_length_m": %s%s}}}\n' \
    "$1" "$2" "$le_m" "$extra" > "$d/summary.json"
  printf 'time_s,step,blade_disp_m,blade_force_x_N\n0,0,0,0\n1e-5,10,1e-6,%s\n2e-5,20,2e-6,%s\n3e-5,30,3e-6\n' \
    "$(awk -v f="$2" 'BEGIN { print f / 2 }')" "$2" > "$d/history.csv"   # last row partial: skipped
  echo "$d"
}
a=$(run 120 0.1 "" 14.17e-6); b=$(run 60 0.06 12.5); c=$(run 366.7 0.25 "" 10e-6)
"$py" "$script" "$a" "$b" "$c" --out-dir "$tmp/plots" > "$tmp/out" 2> "$tmp/err" || { bad "exit $?"; cat "$tmp/err"; }
for f in fmax_vs_area ifss_vs_length force_curves; do
  [ "$(head -c 4 "$tmp/plots/$f.png" 2> /dev/null | tail -c 3)" = PNG ] || bad "$f.png missing or not a PNG"
done
# Sorted by L_e; IFSS = F / (pi d_f L_e) where not given, d_f = 2 r_f or 28.34 um.
want=$("$py" -c '
import math
for le, f, ifss, d in ((60, 0.06, 12.5, 28.34e-6), (120, 0.1, None, 28.34e-6), (366.7, 0.25, None, 20e-6)):
    area = math.pi * d * le * 1e-6
    print(f"{le:.6g},{area * 1e12:.6g},{f:.6g},{(ifss if ifss else f / area * 1e-6):.6g}")')
got=$(tail -n +2 "$tmp/out" | cut -d, -f2-)
[ "$got" = "$want" ] || bad "table: got
$got
expected
$want"
[ "$(tail -n +2 "$tmp/out" | cut -d, -f1 | xargs -n1 basename | tr '\n' ' ')" = "le-60 le-120 le-366.7 " ] \
  || bad "runs not sorted by L_e: $(cat "$tmp/out")"

# As a study's post script: the study folder first, the plots go there.
touch "$tmp/study/summary.csv"
"$py" "$script" "$tmp/study" "$a" "$b" > /dev/null 2> "$tmp/errs" || { bad "study: exit $?"; cat "$tmp/errs"; }
[ -f "$tmp/study/ifss_vs_length.png" ] || bad "study: no plots in the study folder"

# Other names through options (a 2D-style summary and history).
d="$tmp/two-d"; mkdir -p "$d"
printf '{"results": {"peak_force_N": 0.2, "L_e_um": 200}}\n' > "$d/summary.json"
printf 'disp_m,force_N\n0,0\n1e-6,0.2\n' > "$d/history.csv"
"$py" "$script" "$d" --out-dir "$tmp/p2" --length-key L_e_um --length-unit 1e-6 \
  --x-column disp_m --y-column force_N > "$tmp/out2" 2> "$tmp/err2" || { bad "options: exit $?"; cat "$tmp/err2"; }
grep -q ",200,.*,0.2," "$tmp/out2" || bad "options: $(cat "$tmp/out2")"

# Missing key, missing column, missing folder: exit 2 naming what is missing.
"$py" "$script" "$d" --out-dir "$tmp/p3" > /dev/null 2> "$tmp/err3"; rc=$?
[ $rc -eq 2 ] || bad "missing key: exit $rc"
grep -qF "$d/summary.json: no key 'embedded_length_m'" "$tmp/err3" || bad "missing key: $(cat "$tmp/err3")"
"$py" "$script" "$d" --out-dir "$tmp/p4" --length-key L_e_um --length-unit 1e-6 > /dev/null 2> "$tmp/err4"; rc=$?
[ $rc -eq 2 ] || bad "missing column: exit $rc"
grep -qF "$d/history.csv: no column 'blade_disp_m'" "$tmp/err4" || bad "missing column: $(cat "$tmp/err4")"
"$py" "$script" "$tmp/nowhere" > /dev/null 2> "$tmp/err5"; rc=$?
[ $rc -eq 2 ] || bad "missing folder: exit $rc"

[ $fail -eq 0 ] && echo "microbond3d_plots: 3 plots, table with closed-form IFSS, study post mode, bad input exits 2"
exit $fail
