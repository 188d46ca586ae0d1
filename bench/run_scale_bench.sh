#!/usr/bin/env bash
# The scale benchmark of docs/benchmarks.md ("Replicated packings"): equilibrated DHi and LLi
# cells replicated to larger networks (exact answer: the cell's moduli), solved by `granet
# moduli` with CHOLMOD (direct), MUMPS and multigrid on 1 and 2 ranks; time and peak memory by
# /usr/bin/time -v, one process per run. Prints one JSON line per run; bench/scale_report.py
# makes the table. Not a test.
#   bench/run_scale_bench.sh CELL.h5 "n1 n2 n3" "direct mumps:2 multigrid:1 multigrid:2:FILE.xml" [results.jsonl]
set -euo pipefail
cell=$1
times=$2
variants=$3
source "$(dirname "${BASH_SOURCE[0]}")/scale_replica.sh"
results=${4:-$build/bench/scale-results.jsonl}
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
