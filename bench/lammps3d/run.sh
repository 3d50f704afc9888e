#!/usr/bin/env bash
# B2-3D beside LAMMPS on one thread: the same spheres (debond_bench3d
# --lammps writes them), box, springs, time step, skin, warm-up and timed
# steps. The runs alternate (debond, LAMMPS, debond, ...: LMP_REPEAT LAMMPS
# runs between LMP_REPEAT + 1 debond runs) so that a machine shared with
# other work loads both alike; the medians and ranges are printed and
# written to bench/results/<machine>/lammps3d.csv.
#   bench/lammps3d/run.sh [build] [--quick]   (--quick: 10 000 spheres only)
# LAMMPS's ns per particle-step is its "Loop time of ..." of the timed run
# over (steps x atoms); its CPU figure that times its "% CPU use", beside
# debond's process CPU time over the timed steps (both less sensitive than
# the wall time to other work on the machine). Skipped, with a message, when
# lmp is not on PATH.
set -euo pipefail
build=${1:-build}
quick=${2:-}
root=$(cd "$(dirname "$0")/../.." && pwd)
here="$root/bench/lammps3d"
if ! command -v lmp > /dev/null; then
  echo "bench/lammps3d: lmp is not on PATH; the LAMMPS comparison is skipped"
  exit 0
fi
bench="$build/bench/debond_bench3d"
[ -x "$bench" ] || { echo "bench/lammps3d: $bench is missing (build debond_bench3d)" >&2; exit 2; }
repeat=${LMP_REPEAT:-2}
machine=$(hostname -s 2>/dev/null || echo local)
out="$root/bench/results/$machine"
mkdir -p "$out"
csv="$out/lammps3d.csv"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
sizes=(10000 100000)
[ "$quick" = "--quick" ] && sizes=(10000)
echo "case,particles,warmup,steps,debond_ns_median,debond_ns_min,debond_ns_max,lammps_ns_median,lammps_ns_min,lammps_ns_max,lammps_over_debond,debond_cpu_ns_median,lammps_cpu_ns_median,cpu_lammps_over_debond,load_1min" > "$csv"
for n in "${sizes[@]}"; do
  case $n in
    10000) steps=300; warmup=300 ;;
    *) steps=200; warmup=200 ;;
  esac
  "$bench" --lammps "$work" -n "$n" > /dev/null
  debond_ns=() lammps_ns=() debond_cpu=() lammps_cpu=()
  run_debond() {
    local row
    row=$(OMP_NUM_THREADS=1 "$bench" --case B2 -n "$n" --steps "$steps" --warmup "$warmup" \
      --threads 1 --repeat 1 | awk 'NR == 2')
    debond_ns+=("$(echo "$row" | awk '{ print $6 }')")
    debond_cpu+=("$(echo "$row" | awk '{ print $13 }')")
  }
  run_debond
  for ((r = 0; r < repeat; ++r)); do
    line=$(cd "$work" && OMP_NUM_THREADS=1 lmp -in "$here/in.b2" -var dir "$work" \
      -var warmup "$warmup" -var steps "$steps" -screen none -echo none \
      -log "$work/log.lammps" > /dev/null && grep "^Loop time of" "$work/log.lammps" | tail -1)
    # Loop time of T on P procs for S steps with N atoms
    lammps_ns+=("$(echo "$line" | awk '{ printf "%.3f", $4 * 1e9 / ($9 * $12) }')")
    # NN.N% CPU use with 1 MPI tasks x 1 OpenMP threads
    pct=$(grep "% CPU use" "$work/log.lammps" | tail -1 | sed 's/%.*//')
    lammps_cpu+=("$(echo "$line" | awk -v p="$pct" '{ printf "%.3f", p / 100 * $4 * 1e9 / ($9 * $12) }')")
    run_debond
  done
  load=$(cut -d' ' -f1 /proc/loadavg)
  /usr/bin/python3 - "$n" "$warmup" "$steps" "$load" "$csv" "${debond_ns[*]}" "${lammps_ns[*]}" \
    "${debond_cpu[*]}" "${lammps_cpu[*]}" <<'PY'
import statistics, sys
n, warmup, steps, load, csv = sys.argv[1:6]
d = [float(x) for x in sys.argv[6].split()]
l = [float(x) for x in sys.argv[7].split()]
dc = statistics.median(float(x) for x in sys.argv[8].split())
lc = statistics.median(float(x) for x in sys.argv[9].split())
dm, lm = statistics.median(d), statistics.median(l)
print(f"B2-3D {int(n):>7} spheres, {steps} steps after {warmup}, 1 thread: "
      f"debond {dm:.1f} ns/p-step ({min(d):.1f} to {max(d):.1f}), "
      f"LAMMPS {lm:.1f} ({min(l):.1f} to {max(l):.1f}), LAMMPS / debond {lm / dm:.2f}; "
      f"CPU time: debond {dc:.1f}, LAMMPS {lc:.1f}, LAMMPS / debond {lc / dc:.2f}; load {load}")
with open(csv, "a") as f:
    f.write(f"B2,{n},{warmup},{steps},{dm:.3f},{min(d):.3f},{max(d):.3f},"
            f"{lm:.3f},{min(l):.3f},{max(l):.3f},{lm / dm:.3f},{dc:.3f},{lc:.3f},{lc / dc:.3f},"
            f"{load}\n")
PY
done
echo "wrote $csv"
