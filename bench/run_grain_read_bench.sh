#!/usr/bin/env bash
# The grains of a packing read whole by every rank against read in parts (network/grain_part.hpp),
# on 1 and 2 ranks, the two readings one after the other (bench/grain_read_bench.cpp): one JSON
# line per rank and run. Not a test.
#   bench/run_grain_read_bench.sh PACKING.h5 [BUILD_DIR]
set -euo pipefail
packing=$1
build=${2:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/build}
for ranks in 1 2; do
  for mode in whole part; do
    mpiexec -np "$ranks" --oversubscribe "$build/bench/grain_read_bench" "$mode" "$packing"
  done
done
