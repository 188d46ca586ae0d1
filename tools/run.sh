#!/usr/bin/env bash
# Command (1) of the README: set up, build, and run the main job on the packing shipped with
# granet: equilibrate it under 100 kPa with the DEM, describe the state, compute its moduli.
# Extra arguments go to `granet moduli` (e.g. --json).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${GRANET_BUILD_DIR:-$root/build}
"$root/tools/setup.sh"
out=$build/example
mkdir -p "$out"
"$build/apps/granet" relax "$root/data/examples/perturbed_fcc_500.txt" --pressure 1e5 --out "$out/relaxed.h5" --quiet
"$build/apps/granet" info "$out/relaxed.h5"
"$build/apps/granet" moduli "$out/relaxed.h5" "$@"
