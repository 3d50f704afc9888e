#!/usr/bin/env bash
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: debond authors
#
# The DCB study of docs/virtual-tests.md section 4 (paper Figs. 7-9) in one command:
# builds debond_dcb (Release, one job) if needed, then runs the four radii
# R = 0.5, 0.25, 0.125 and 0.0625 mm into a new folder runs/dcb/study[-N]
# (per run: history.csv, interface.csv, beam_theory.csv, summary.json; for
# the study: study.csv and the plots force-opening.png, crack-length.png,
# interface-traction.png, interface-<run>.png).
# Extra arguments go to debond_dcb, e.g. `scripts/dcb_study.sh --threads 2`
# or `scripts/dcb_study.sh --opening 2` (mm). On one core of a 2020s machine
# the finest radius takes about 12 minutes and the other three 2 minutes.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
build=${DEBOND_BUILD_DIR:-$root/build-dcb}
if [ ! -x "$build/debond_dcb" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release > /dev/null
  cmake --build "$build" --target debond_dcb -j1
fi
cd "$root"
exec "$build/debond_dcb" --threads 1 -o runs/dcb/study "$@" \
  scenarios/paper/dcb-r0.5.toml scenarios/paper/dcb-r0.25.toml \
  scenarios/paper/dcb-r0.125.toml scenarios/paper/dcb-r0.0625.toml
