#!/usr/bin/env bash
# The scale benchmark of docs/benchmarks.md ("Replicated packings"): equilibrated DHi and LLi
# cells replicated to larger networks (exact answer: the cell's moduli), solved by `granet
# moduli` with CHOLMOD (direct), MUMPS and multigrid on 1 and 2 ranks; time and peak memory by
# /usr/bin/time -v, one process per run. Prints one JSON line per run; bench/scale_report.py
# makes the table. Not a test.
#   bench/run_scale_bench.sh CELL.h5 "n1 n2 n3" "direct mumps:2 multigrid:1 multigrid:2:FILE.xml" [results.jsonl]
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${GRANET_BUILD_DIR:-$root/build}
granet=$build/apps/granet
# BENCH_BLAS_THREADS: OpenBLAS threads of each process (1 unless set: one rank per core).
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
export OPENBLAS_NUM_THREADS=${BENCH_BLAS_THREADS:-1}
cell=$1
times=$2
variants=$3
results=${4:-$build/bench/scale-results.jsonl}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# Open MPI session directories of its own: a shared /tmp/ompi.* being cleaned by other jobs
# makes a singleton MPI_Init fail now and then on this machine.
export OMPI_MCA_orte_tmpdir_base=$work
replica=$work/replica.h5
"$granet" replicate "$cell" --times $times --out "$replica" > /dev/null
"$granet" moduli --json --solver direct "$cell" 2> /dev/null > "$work/cell.json"
# A variant is SOLVER[:RANKS[:PARAMS.xml]]; with a parameter file its label is SOLVER+PARAMS.
for variant in $variants; do
  IFS=: read -r solver ranks params <<< "$variant"
  ranks=${ranks:-1}
  label=$solver
  options=()
  if [[ -n ${params:-} ]]; then
    label=$solver+$(basename "$params" .xml)
    options=(--solver-params "$params")
  fi
  status=0
  /usr/bin/time -v -o "$work/time.txt" mpiexec -np "$ranks" --oversubscribe "$granet" moduli --json --solver "$solver" \
    "${options[@]}" "$replica" 2> /dev/null > "$work/run.json" || status=$?
  /usr/bin/python3 "$root/bench/scale_report.py" --record "$cell" "$times" "$label" "$ranks" "$status" \
    "$work/cell.json" "$work/run.json" "$work/time.txt" >> "$results"
done
