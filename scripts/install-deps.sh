#!/usr/bin/env bash
# Installs the Debian packages debond needs, if any are missing.
# Run as root (or with sudo). Only Debian's archive is used.
#   scripts/install-deps.sh        what `make run` and `make test` need
#   scripts/install-deps.sh --dev  also the checkers: clang-format, and clang-14
#                                  with libFuzzer and its sanitizer runtimes
set -euo pipefail

packages=(
  cmake g++ make pkg-config
  libgtest-dev libbenchmark-dev
  libtomlplusplus-dev libcli11-dev libfmt-dev libcairo2-dev nlohmann-json3-dev
  python3 python3-matplotlib python3-vtk9
  python3-dev pybind11-dev python3-numpy python3-pytest
)
if [ "${1:-}" = "--dev" ]; then
  packages+=(clang-format clang-14 libfuzzer-14-dev libclang-rt-14-dev)
fi

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[ ${#missing[@]} -eq 0 ] && exit 0

echo "debond: installing missing Debian packages: ${missing[*]}"
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then
    SUDO=sudo
  else
    echo "debond: these packages are missing and you are not root: ${missing[*]}" >&2
    echo "debond: run 'sudo apt-get install ${missing[*]}' or rerun as root." >&2
    exit 1
  fi
else
  SUDO=
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
