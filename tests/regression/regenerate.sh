#!/usr/bin/env bash
# Regenerates the regression references (docs/testing.md, "Regression"), for a change that is
# meant to change the results:
#   bash tests/regression/regenerate.sh              references only: recompute the stored
#                                                    moduli, eigenvalues and floppy counts
#   bash tests/regression/regenerate.sh --packings   first remake the packings with granet prepare
# then review `git diff tests/regression` and say in the commit why the numbers moved.
# Uses the build in build/ (or $GRANET_BUILD_DIR); builds granet and regression_tests first.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
build=${GRANET_BUILD_DIR:-$root/build}
here="$root/tests/regression"
cmake --build "$build" --target granet regression_tests --parallel 2
granet="$build/apps/granet"
if [ "${1:-}" = "--packings" ]; then
  # name, state, grains, seed, final friction, extra options: small, so the files stay small.
  # The files were made before 24 December 2026: the frictionless stages by the damped dynamics,
  # DLo's dilation along axis 1, the time step 0.1 of sqrt(m*/K_N).
  while read -r name state n seed mu extra; do
    "$granet" prepare --state "$state" --n "$n" --seed "$seed" --mu "$mu" $extra --quiet --out "$here/packings/$name.h5"
  done <<'LIST'
dhi_64_frictional DHi 64 1 0.3 --damped-dynamics --dt-fraction 0.1
dhi_64_frictionless DHi 64 2 0 --damped-dynamics --dt-fraction 0.1
dlo_100_frictional DLo 100 3 0.3 --axial-dilation --damped-dynamics --dt-fraction 0.1
LIST
fi
"$build/tests/regression/regression_tests" --regenerate
