#!/usr/bin/env bash
# Command (1) of the README: set up, build, and run the main job on the packing shipped
# with granet.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${GRANET_BUILD_DIR:-$root/build}
"$root/tools/setup.sh"
"$build/apps/granet" info "$root/data/examples/perturbed_fcc_500.txt" "$@"
