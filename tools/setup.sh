#!/usr/bin/env bash
# Installs the Debian packages granet needs (only those missing), then configures and builds
# granet in build/ (or $GRANET_BUILD_DIR). Idempotent: a second run only rebuilds what changed.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${GRANET_BUILD_DIR:-$root/build}

packages=(build-essential cmake git ccache pkg-config
  trilinos-all-dev libptscotch-dev libscotch-dev
  libeigen3-dev libhdf5-openmpi-dev hdf5-tools libopenmpi-dev openmpi-bin
  libsuitesparse-dev libgtest-dev libcli11-dev nlohmann-json3-dev libopenblas0-pthread
  libmumps-dev
  python3-dev pybind11-dev python3-numpy python3-matplotlib python3-pytest python3-mpi4py
  lammps liblammps-dev python3-lammps
  clang libclang-rt-14-dev afl++
  time)  # /usr/bin/time -v: the benchmarks' peak memory (bench/)
missing=()
for package in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed" || missing+=("$package")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "granet setup: installing ${missing[*]}" >&2
  sudo=""
  [ "$(id -u)" -eq 0 ] || sudo=sudo
  $sudo apt-get update
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y --no-install-recommends "${missing[@]}"
fi

# A compiler cache keeps rebuilds (and CI's fresh clones on the same machine) quick; the
# base directory makes its hits independent of where the clone lives.
export CCACHE_BASEDIR="$root"
export CCACHE_MAXSIZE=${CCACHE_MAXSIZE:-5G}
# Extra configure options, applied to a new or an existing build directory (e.g.
# GRANET_CMAKE_ARGS="-DGRANET_BUILD_BENCHMARKS=OFF").
read -r -a extra <<< "${GRANET_CMAKE_ARGS:-}"
if [ ! -f "$build/CMakeCache.txt" ]; then
  # -Werror on granet's own code: this is the build of the project on the compiler it is
  # developed with (Debian 12's gcc), where every warning is one we fix; a package build
  # elsewhere leaves GRANET_WARNINGS_AS_ERRORS off (its default).
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER_LAUNCHER=ccache \
        -DCMAKE_C_COMPILER_LAUNCHER=ccache -DGRANET_WARNINGS_AS_ERRORS=ON "${extra[@]}"
elif [ ${#extra[@]} -gt 0 ]; then
  cmake "$build" "${extra[@]}"
fi
cmake --build "$build" --parallel "$(nproc)"

# `import granet` for Debian's python3 without setting PYTHONPATH (README, "From Python and
# LAMMPS"): a .pth file in its site-packages names this build's module. PYTHONPATH, when set,
# still comes first.
python=/usr/bin/python3
if [ -x "$python" ] && [ -d "$build/python/granet" ]; then
  site=$("$python" -c 'import site; print(site.getsitepackages()[0])' 2>/dev/null || true)
  if [ -n "$site" ] && { [ -w "$site" ] || { [ ! -e "$site" ] && [ -w "$(dirname "$site")" ]; }; }; then
    mkdir -p "$site"
    echo "$build/python" > "$site/granet-build.pth.tmp" && mv "$site/granet-build.pth.tmp" "$site/granet-build.pth"
  else
    echo "granet setup: cannot write to $python's site-packages; use PYTHONPATH=$build/python" >&2
  fi
fi
