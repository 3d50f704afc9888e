#!/usr/bin/env bash
# Installs the build into a temporary prefix, builds the consumer project
# (tests/consumer) against it with find_package(debond) and runs it.
#   run.sh BUILD_DIR CMAKE_COMMAND CXX_COMPILER
set -u
build=$1; cmake=${2:-cmake}; cxx=${3:-c++}
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d "${TMPDIR:-/tmp}/debond-consumer.XXXXXX") || exit 1
trap 'rm -rf "$tmp"' EXIT
prefix=$tmp/prefix

step() {  # step NAME COMMAND...: run it quietly, show its output on failure
  local name=$1; shift
  if ! "$@" > "$tmp/$name.log" 2>&1; then
    echo "FAILED: $name: $*"; cat "$tmp/$name.log"; exit 1
  fi
}
step install "$cmake" --install "$build" --prefix "$prefix"
for f in include/debond/world/world.h include/debond/laws/linear_slip.h \
         lib/cmake/debond/debondConfig.cmake lib/cmake/debond/debondConfigVersion.cmake \
         include/debond/run/run_driver.h share/debond/scripts/plot_history.py \
         share/debond/scenarios/main.toml bin/debond; do
  [ -e "$prefix/$f" ] || { echo "FAILED: the install has no $f"; exit 1; }
done
step configure "$cmake" -S "$here" -B "$tmp/consumer-build" -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER="$cxx" -DCMAKE_PREFIX_PATH="$prefix"
step build "$cmake" --build "$tmp/consumer-build"
"$tmp/consumer-build/consumer" "$prefix/share/debond/scenarios/main.toml" "$tmp/run" || {
  echo "FAILED: the consumer program"; exit 1; }
# The installed program runs from the prefix too.
step program "$prefix/bin/debond" --help
echo "consumer built and ran against $prefix"
