#!/usr/bin/env bash
# The moduli benchmark of docs/benchmarks.md: one 4000-grain disordered network, every solver
# variant three times in its own process (peak memory is per process), 1 and 2 ranks, and the
# `granet moduli` command itself; prints a markdown table of medians. Not a test.
#   bench/run_moduli_bench.sh [results.jsonl]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${GRANET_BUILD_DIR:-$root/build}
"$root/tools/setup.sh" > /dev/null
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
bench=$build/bench/moduli_bench
results=${1:-$build/bench/moduli-results.jsonl}
packing=$build/bench/disordered_4000.txt
"$bench" --write "$packing"
: > "$results"

run() {  # ranks variant
  local line status
  for repetition in 1 2 3; do
    status=0
    mpiexec -np "$1" --oversubscribe "$bench" "$2" "$packing" > "$results.run" 2>/dev/null || status=$?
    # The last JSON line: a library may print its own chatter on stdout.
    line=$(grep "^{" "$results.run" | tail -n 1 || true)
    if [ "$status" -ne 0 ] || [ -z "$line" ]; then
      line="{\"variant\":\"$2\",\"ranks\":$1,\"error\":\"process died (exit status $status)\"}"
    fi
    echo "$line" >> "$results"
  done
}

for variant in cholmod-reference granet-direct granet-klu2 granet-tacho granet-belos-ifpack2 granet-belos-muelu; do
  run 1 "$variant"
done
for variant in granet-direct granet-belos-ifpack2 amesos2-klu2-distributed; do
  run 2 "$variant"
done
# The command a user runs, start to finish (process start, MPI and Trilinos start-up included).
for repetition in 1 2 3; do
  start=$(date +%s%N)
  "$build/apps/granet" moduli "$packing" > /dev/null
  end=$(date +%s%N)
  echo "{\"variant\":\"granet moduli (whole command)\",\"ranks\":1,\"total_seconds\":$(( (end - start) / 1000000 ))e-3}" >> "$results"
done
"$bench" --report "$results"
