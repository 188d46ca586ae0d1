#!/usr/bin/env bash
# Runs one fuzz target for a given time on one core (docs/fuzzing.md):
#   bash fuzz/run.sh <target> <seconds>     target: plain_text lammps_dump granet_hdf5 mode_file
# Builds the target in build-fuzz/ (clang, -DGRANET_FUZZ=ON) if needed. The working corpus
# grows in build-fuzz/fuzz-corpus/<target>/ (started from fuzz/corpus/<target>/); crashes,
# hangs and out-of-memory inputs go to build-fuzz/fuzz-findings/<target>/. libFuzzer runs in
# fork mode with one job, so a finding is recorded and the run goes on to the end.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
target=${1:?usage: fuzz/run.sh <target> <seconds>}
seconds=${2:?usage: fuzz/run.sh <target> <seconds>}
build=${GRANET_FUZZ_BUILD_DIR:-$root/build-fuzz}
export CCACHE_BASEDIR="$root"
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DGRANET_FUZZ=ON -DGRANET_BUILD_BENCHMARKS=OFF \
        -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang \
        -DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache
fi
cmake --build "$build" --target "${target}_fuzz" --parallel 1
corpus="$build/fuzz-corpus/$target"
findings="$build/fuzz-findings/$target"
mkdir -p "$corpus" "$findings"
options=()
[ -f "$root/fuzz/$target.dict" ] && options+=("-dict=$root/fuzz/$target.dict")
# Sizes: the text seeds are a few hundred bytes, the HDF5 seeds tens of kilobytes.
# A single input taking more than 10 s is a hang; more than 2 GB of memory, a finding too.
# An absurd allocation fails as it would without ASan (malloc returns NULL, which HDF5
# handles); HDF5's own leaks on corrupt files are suppressed (tools/lsan.supp), ours are not.
export ASAN_OPTIONS="allocator_may_return_null=1:${ASAN_OPTIONS:-}"
export LSAN_OPTIONS="suppressions=$root/tools/lsan.supp:${LSAN_OPTIONS:-}"
cd "$findings"
"$build/fuzz/${target}_fuzz" "$corpus" "$root/fuzz/corpus/$target" "${options[@]}" \
  -fork=1 -ignore_crashes=1 -ignore_timeouts=1 -ignore_ooms=1 \
  -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -artifact_prefix="$findings/" -print_final_stats=1
echo "fuzz/run.sh: $target: corpus $(ls "$corpus" | wc -l) inputs, findings $(ls "$findings" | grep -c -E '^(crash|timeout|oom|leak)-' || true)"
