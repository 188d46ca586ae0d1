#!/usr/bin/env bash
# Command (2) of the README: set up, build, and run the whole test suite through ctest,
# including the tests under mpiexec -np 2. Exits non-zero on any failure.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${GRANET_BUILD_DIR:-$root/build}
"$root/tools/setup.sh"
ctest --test-dir "$build" --output-on-failure --parallel "$(nproc)" "$@"
