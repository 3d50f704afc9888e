#!/usr/bin/env bash
# scripts/microbond3d_plots.py on hand-made run folders: three runs (one
# with the IFSS key, two where it is computed from F_max / (pi d_f L_e))
# give three PNG files and one table line each, sorted by L_e, with the
# closed-form IFSS; a missing key or column exits 2 naming the file and key.
# Skipped (77) where matplotlib is missing.
set -u
root=$2
script="$root/scripts/microbond3d_plots.py"
py=/usr/bin/python3
"$py" -c 'import matplotlib' 2> /dev/null || { echo "SKIP: no matplotlib for $py"; exit 77; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail=0
bad() { echo "FAIL: $*"; fail=1; }

# run LE FMAX [IFSS]: a run folder with a summary and a short force curve.
run() {
  local d="$tmp/le-$1"; mkdir -p "$d"
  local ifss=${3:+, \"ifss_MPa\": $3}
  printf '{"name": "le-%s", "results": {"F_max_N": %s, "embedded_length_um": %s%s}}\n' \
    "$1" "$2" "$1" "$ifss" > "$d/summary.json"
  printf 'time_s,step,disp_m,force_N\n0,0,0,0\n1e-5,10,1e-6,%s\n2e-5,20,2e-6,%s\n3e-5,30,3e-6\n' \
    "$(awk -v f="$2" 'BEGIN { print f / 2 }')" "$2" > "$d/history.csv"   # last row partial: skipped
  echo "$d"
}
a=$(run 120 0.1); b=$(run 60 0.06 12.5); c=$(run 366.7 0.25)
"$py" "$script" "$a" "$b" "$c" --out-dir "$tmp/plots" > "$tmp/out" 2> "$tmp/err" || { bad "exit $?"; cat "$tmp/err"; }
for f in fmax_vs_area ifss_vs_length force_curves; do
  [ "$(head -c 4 "$tmp/plots/$f.png" 2> /dev/null | tail -c 3)" = PNG ] || bad "$f.png missing or not a PNG"
done
# Sorted by L_e; IFSS = F / (pi d_f L_e), d_f = 28.34 um, where not given.
want=$("$py" -c '
import math
d = 28.34e-6
for le, f, ifss in ((60, 0.06, 12.5), (120, 0.1, None), (366.7, 0.25, None)):
    area = math.pi * d * le * 1e-6
    print(f"{le:.6g},{area * 1e12:.6g},{f:.6g},{(ifss if ifss else f / area * 1e-6):.6g}")')
got=$(tail -n +2 "$tmp/out" | cut -d, -f2-)
[ "$got" = "$want" ] || bad "table: got
$got
expected
$want"
[ "$(tail -n +2 "$tmp/out" | cut -d, -f1 | xargs -n1 basename | tr '\n' ' ')" = "le-60 le-120 le-366.7 " ] \
  || bad "runs not sorted by L_e: $(cat "$tmp/out")"

# The 2D summary's key works through the fallback; other column names through options.
d="$tmp/two-d"; mkdir -p "$d"
printf '{"results": {"peak_force_N": 0.2, "L_e_m": 2e-4}}\n' > "$d/summary.json"
printf 'disp_m,blade_force_N\n0,0\n1e-6,0.2\n' > "$d/history.csv"
"$py" "$script" "$d" --out-dir "$tmp/p2" --length-key L_e_m --length-unit 1 \
  --y-column blade_force_N > "$tmp/out2" 2> "$tmp/err2" || { bad "options: exit $?"; cat "$tmp/err2"; }
grep -q ",200,.*,0.2," "$tmp/out2" || bad "options: $(cat "$tmp/out2")"

# Missing key, missing column, missing folder: exit 2 naming what is missing.
"$py" "$script" "$d" --out-dir "$tmp/p3" > /dev/null 2> "$tmp/err3"; rc=$?
[ $rc -eq 2 ] || bad "missing key: exit $rc"
grep -qF "$d/summary.json: no key 'embedded_length_um'" "$tmp/err3" || bad "missing key: $(cat "$tmp/err3")"
"$py" "$script" "$d" --out-dir "$tmp/p4" --length-key L_e_m --length-unit 1 > /dev/null 2> "$tmp/err4"; rc=$?
[ $rc -eq 2 ] || bad "missing column: exit $rc"
grep -qF "$d/history.csv: no column 'force_N'" "$tmp/err4" || bad "missing column: $(cat "$tmp/err4")"
"$py" "$script" "$tmp/nowhere" > /dev/null 2> "$tmp/err5"; rc=$?
[ $rc -eq 2 ] || bad "missing folder: exit $rc"

[ $fail -eq 0 ] && echo "microbond3d_plots: 3 plots, table with closed-form IFSS, bad input exits 2"
exit $fail
