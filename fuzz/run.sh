#!/usr/bin/env bash
# Fuzz the scenario parser and the specimen readers: fuzz/run.sh BUILD_DIR SECONDS
# Configures BUILD_DIR with clang-14 and -DDEBOND_FUZZ=ON, builds the two
# targets, then runs the scenario parser for two thirds of SECONDS on a copy
# of the seed corpus (the shipped and the test scenarios) and the particle,
# bond and LAMMPS readers for the rest on theirs (fuzz/seeds). Exits non-zero
# when the fuzzer finds a crash; the crashing input is left in
# BUILD_DIR/findings.
set -eu
build=${1:?usage: fuzz/run.sh BUILD_DIR SECONDS}
seconds=${2:?usage: fuzz/run.sh BUILD_DIR SECONDS}
root=$(cd "$(dirname "$0")/.." && pwd)
jobs=${JOBS:-2}

mkdir -p "$build"
CC=${CC:-clang-14} CXX=${CXX:-clang++-14} cmake -S "$root" -B "$build" -DDEBOND_FUZZ=ON \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo > "$build/configure.log" 2>&1 ||
  { cat "$build/configure.log"; exit 1; }
cmake --build "$build" -j "$jobs" --target fuzz_scenario fuzz_specimen

corpus=$(mktemp -d)
trap 'rm -rf "$corpus"' EXIT
n=0
while IFS= read -r -d '' f; do
  n=$((n + 1))
  cp "$f" "$corpus/seed_$n.toml"
done < <(find "$root/scenarios" "$root/tests/scenario/good" "$root/tests/scenario/bad" \
              -name '*.toml' -print0)
echo "fuzz: $n seed files, $seconds s"
mkdir -p "$build/findings"
# Scenario files are small: longer inputs only slow the search down.
scenario_seconds=$((seconds * 2 / 3))
"$build/fuzz/fuzz_scenario" "$corpus" -max_total_time="$scenario_seconds" -max_len=8192 \
  -timeout=10 -rss_limit_mb=2048 -artifact_prefix="$build/findings/" -print_final_stats=1
specimens=$(mktemp -d)
trap 'rm -rf "$corpus" "$specimens"' EXIT
cp "$root"/fuzz/seeds/* "$specimens/"
echo "fuzz: specimen readers, $((seconds - scenario_seconds)) s"
"$build/fuzz/fuzz_specimen" "$specimens" -max_total_time="$((seconds - scenario_seconds))" \
  -max_len=4096 -timeout=10 -rss_limit_mb=2048 -artifact_prefix="$build/findings/" \
  -print_final_stats=1
