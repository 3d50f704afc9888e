#!/usr/bin/env bash
# `make bench`: the benchmark table (ns per particle-step, median of three)
# for B1 (bonded tension) and B2 (granular) at 10 000 and 100 000 discs on
# 1 and 2 threads, written to bench/results/<machine>/bench.csv.
set -euo pipefail
build=${1:-build}
root=$(cd "$(dirname "$0")/.." && pwd)
machine=$(hostname -s 2>/dev/null || echo local)
out="$root/bench/results/$machine"
mkdir -p "$out"
csv="$out/bench.csv"
echo "case,particles,threads,steps,seconds,ns_per_particle_step" > "$csv"
for n in 10000 100000; do
  steps=$(( n > 50000 ? 200 : 2000 ))
  for t in 1 2; do
    "$build/bench/debond_bench" --case B2 --case B1 -n "$n" --steps "$steps" --warmup 1000 \
      --threads "$t" --repeat 3 --csv "$csv" | tail -n +2
  done
done
echo "wrote $csv"
