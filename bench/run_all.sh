#!/usr/bin/env bash
# `make bench`: the benchmark table, medians of three, written to
# bench/results/<machine>/bench.csv and printed:
#   B1 (bonded tension) and B2 (granular) at 10 000, 100 000 and 1 000 000
#   discs on 1 and 2 threads: ns per particle-step, parallel efficiency
#   (t1 / (2 t2)), peak RSS per particle (one case per process);
#   the microbond vertical 7 degree case (real density, 0.1 m/s): time steps
#   per second and the projected wall time of the full 50 um run.
#   the yardstick beside B1: the bare bond kernel (bench/naive_bond_kernel.cpp)
#   on 10 080 discs, one thread, median of three, and the ratio B1 / naive
#   with B1 at 10 000 discs on one thread (written to naive.csv).
#   the 3D sphere packing of 100 000 spheres in a box on one core
#   (bench/packing3_bench.cpp; wall time, porosity, coordination), written to
#   packing3.txt;
#   the sphere engine: B1-3D (bonded tension) and B2-3D (granular) at 10 000
#   and 100 000 spheres on 1 and 2 threads, medians of three (bench3d.csv),
#   and B2-3D beside LAMMPS on one thread (bench/lammps3d/run.sh, only where
#   lmp is on PATH; lammps3d.csv).
# Quick look: bench/run_all.sh build --quick (10 000 discs only).
set -euo pipefail
build=${1:-build}
quick=${2:-}
root=$(cd "$(dirname "$0")/.." && pwd)
machine=$(hostname -s 2>/dev/null || echo local)
out="$root/bench/results/$machine"
mkdir -p "$out"
csv="$out/bench.csv"
echo "case,particles,threads,steps,seconds,ns_per_particle_step,peak_rss_bytes_per_particle" > "$csv"
sizes=(10000 100000 1000000)
[ "$quick" = "--quick" ] && sizes=(10000)
for n in "${sizes[@]}"; do
  case $n in
    10000) steps=2000; warmup=3000 ;;
    100000) steps=200; warmup=300 ;;
    *) steps=30; warmup=20 ;;
  esac
  for c in B1 B2; do
    for t in 1 2; do
      "$build/bench/debond_bench" --case "$c" -n "$n" --steps "$steps" --warmup "$warmup" \
        --threads "$t" --repeat 3 --csv "$csv" | tail -n +2
    done
  done
done

# The yardstick, right after the B1 rows of this run.
naive=()
for r in 1 2 3; do
  naive+=("$("$build/bench/debond_naive_bond_kernel" 140 72 10000 |
    sed -n 's/.*ns\/particle-step \([0-9.]*\).*/\1/p')")
done
naive_ns=$(printf '%s\n' "${naive[@]}" | sort -g | sed -n 2p)

# The microbond case: a short run of the paper scenario at real density.
mb="$build/bench/microbond-v7"
for t in 1 2; do
  rm -rf "$mb-$t"
  "$build/debond" --threads "$t" run "$root/scenarios/paper/microbond-vertical-7.toml" \
    -o "$mb-$t" --set stop.steps=20000 >/dev/null
done

/usr/bin/python3 - "$csv" "$mb" "$out/microbond.csv" "$naive_ns" "$out/naive.csv" <<'PY'
import csv, json, sys
rows = list(csv.DictReader(open(sys.argv[1])))
t = {(r["case"], int(r["particles"]), int(r["threads"])): r for r in rows}
print(f"{'case':<5}{'particles':>10}{'ns/p-step 1T':>14}{'ns/p-step 2T':>14}"
      f"{'efficiency':>12}{'B/particle':>12}")
for (c, n, th), r in sorted(t.items(), key=lambda k: (k[0][1], k[0][0], k[0][2])):
    if th != 1:
        continue
    one = float(r["ns_per_particle_step"])
    two = t.get((c, n, 2))
    two_ns = float(two["ns_per_particle_step"]) if two else float("nan")
    eff = one / (2 * two_ns) if two else float("nan")
    print(f"{c:<5}{n:>10}{one:>14.2f}{two_ns:>14.2f}{eff:>11.0%} {float(r['peak_rss_bytes_per_particle']):>11.0f}")
naive = float(sys.argv[4])
b1 = float(t[("B1", 10000, 1)]["ns_per_particle_step"])
print(f"naive bond kernel (10 080 discs, 1 thread): {naive:.2f} ns/p-step; "
      f"B1 10 000 / naive = {b1 / naive:.2f}")
with open(sys.argv[5], "w") as f:
    f.write("naive_ns_per_particle_step,b1_ns_per_particle_step,ratio\n")
    f.write(f"{naive:.2f},{b1:.2f},{b1 / naive:.3f}\n")
with open(sys.argv[3], "w") as f:
    f.write("threads,particles,steps,wall_s,steps_per_s,time_step_s,full_run_steps,projected_full_run_s\n")
    for th in (1, 2):
        s = json.load(open(f"{sys.argv[2]}-{th}/summary.json"))
        perf = s["performance"]
        steps_per_s = perf["particle_steps_per_s"] / s["particles"]
        full = 50e-6 / 0.1 / s["time_step_s"]
        proj = full / steps_per_s
        f.write(f"{th},{s['particles']},{s['steps']},{perf['wall_time_s']:.2f},{steps_per_s:.1f},"
                f"{s['time_step_s']:.4e},{full:.0f},{proj:.0f}\n")
        print(f"microbond vertical 7 deg, {th} thread(s): {steps_per_s:.0f} steps/s, "
              f"{full:.3g} steps for 50 um at 0.1 m/s: projected {proj/60:.0f} min")
PY
echo "wrote $csv, $out/microbond.csv and $out/naive.csv"

# The 3D sphere packing: 100 000 spheres in a box, one core.
"$build/bench/debond_packing3_bench" 100000 | tee "$out/packing3.txt"

# The sphere engine.
csv3="$out/bench3d.csv"
echo "case,particles,threads,steps,seconds,ns_per_particle_step,ns_min,ns_max,world_bytes_per_particle,peak_rss_bytes_per_particle,touching_per_particle,bonds_per_particle,records_per_particle,cpu_ns_per_particle_step,used_world_bytes_per_particle" > "$csv3"
sizes3=(10000 100000)
[ "$quick" = "--quick" ] && sizes3=(10000)
for n in "${sizes3[@]}"; do
  case $n in
    10000) steps=300; warmup=300 ;;
    *) steps=200; warmup=200 ;;
  esac
  for c in B1 B2; do
    for t in 1 2; do
      "$build/bench/debond_bench3d" --case "$c" -n "$n" --steps "$steps" --warmup "$warmup" \
        --threads "$t" --repeat 3 --csv "$csv3" | tail -n +2
    done
  done
done
/usr/bin/python3 - "$csv3" <<'PY'
import csv, sys
rows = list(csv.DictReader(open(sys.argv[1])))
t = {(r["case"], int(r["particles"]), int(r["threads"])): r for r in rows}
print(f"{'case':<8}{'spheres':>9}{'ns/p-step 1T':>14}{'ns/p-step 2T':>14}{'efficiency':>12}"
      f"{'B/particle':>12}{'touch/p':>9}{'bonds/p':>9}{'cpu ns 1T':>11}")
for (c, n, th), r in sorted(t.items(), key=lambda k: (k[0][1], k[0][0], k[0][2])):
    if th != 1:
        continue
    one = float(r["ns_per_particle_step"])
    two = t.get((c, n, 2))
    two_ns = float(two["ns_per_particle_step"]) if two else float("nan")
    eff = one / (2 * two_ns) if two else float("nan")
    print(f"{c + '-3D':<8}{n:>9}{one:>14.2f}{two_ns:>14.2f}{eff:>11.0%} "
          f"{float(r['world_bytes_per_particle']):>11.0f}{float(r['touching_per_particle']):>9.2f}"
          f"{float(r['bonds_per_particle']):>9.2f}{float(r['cpu_ns_per_particle_step']):>11.2f}")
PY
echo "wrote $csv3"
bash "$root/bench/lammps3d/run.sh" "$build" "$quick"
