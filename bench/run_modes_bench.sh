#!/usr/bin/env bash
# The eigenmode benchmark of docs/benchmarks.md: the lowest 50 non-zero modes of the 4000-grain
# disordered network (21 978 unknowns) by each Anasazi method, by ARPACK shift-and-invert
# (Debian's libarpack2-dev, installed here if missing) on the same matrix, shift and deflation,
# and by the dense reference (LAPACK dsyevd, eigenvalues only), each in its own process; prints a
# markdown table of medians and the agreement of the eigenvalues. Not a test.
#   bench/run_modes_bench.sh [results.jsonl [PACKING]]   SKIP_DENSE=1 leaves out the dense
#   reference (16 min and 3.8 GB here for the 4000-grain LLo state). PACKING: any file granet reads (default the
#   4000-grain disordered network written by moduli_bench; docs/benchmarks.md also runs it on a
#   4000-grain LLo state from granet prepare).
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${GRANET_BUILD_DIR:-$root/build}
"$root/tools/setup.sh" > /dev/null
if [ ! -f /usr/include/arpack/arpack.h ]; then
  DEBIAN_FRONTEND=noninteractive apt-get install -y libarpack2-dev > /dev/null
  cmake -S "$root" -B "$build" > /dev/null
fi
cmake --build "$build" --target modes_bench moduli_bench -j2 > /dev/null
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
bench=$build/bench/modes_bench
results=${1:-$build/bench/modes-results.jsonl}
packing=${2:-$build/bench/disordered_4000.txt}
nev=50
[ -n "${2:-}" ] || "$build/bench/moduli_bench" --write "$packing"
: > "$results"

run() {  # ranks variant repetitions [time limit, s]
  local line status limit=${4:-600}
  for ((repetition = 1; repetition <= $3; ++repetition)); do
    status=0
    timeout "$limit" mpiexec -np "$1" --oversubscribe "$bench" "$2" "$packing" "$nev" > "$results.run" 2>/dev/null || status=$?
    line=$(grep "^{" "$results.run" | tail -n 1 || true)
    if [ "$status" -eq 124 ]; then
      line="{\"variant\":\"$2\",\"ranks\":$1,\"error\":\"not finished in $limit s\"}"
    elif [ -z "$line" ] || { [ "$status" -ne 0 ] && [[ "$line" != *'"error"'* ]]; }; then
      line="{\"variant\":\"$2\",\"ranks\":$1,\"error\":\"process died (exit status $status)\"}"
    fi
    echo "$line" >> "$results"
  done
}

# One BLAS thread for the sparse variants (as CHOLMOD runs in granet's tests), two for dense.
for variant in arpack-shift-invert granet-krylov-schur; do
  OPENBLAS_NUM_THREADS=1 run 1 "$variant" 3
done
OPENBLAS_NUM_THREADS=1 run 2 granet-krylov-schur 3
# The slow ones once each, with a time limit.
for variant in granet-lobpcg granet-block-davidson; do
  OPENBLAS_NUM_THREADS=1 run 1 "$variant" 1 900
done
if [ "${SKIP_DENSE:-0}" != 1 ]; then
  OPENBLAS_NUM_THREADS=2 run 1 dense-values 1 7200
fi
python3 "$root/bench/modes_report.py" "$results"
