#!/usr/bin/env bash
# Command (1) of the README: set up, build, and run a small study of the seed's kind: states
# DHi and LLo, 500 grains, one sample, five sigma1 levels from 10 kPa to 31.2 MPa and back, the
# moduli with Hertz and linear contacts; prints a short table and the path of the figures.
# Rerunning resumes (finished states are kept in build/example-study). Extra arguments go to
# `granet study` (docs/study.md), e.g. --jobs 1 or --states DHi,DLo,LLo.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${GRANET_BUILD_DIR:-$root/build}
"$root/tools/setup.sh"
# I = 1e-2 (the seed's quality is I = 1e-3, the default) keeps this within a few minutes.
"$build/apps/granet" study --out "$build/example-study" --states DHi,LLo --n 500 --samples 1 \
  --sigma1 1e4,7.47e4,5.59e5,4.18e6,3.12e7 --preparation-inertia 1e-2 --path-inertia 1e-2 "$@"
