#!/usr/bin/env bash
# The lowest modes of replicated packings by each method (docs/modes.md, "Without a
# factorization"): `granet modes --nev NEV --json` by shift and invert (CHOLMOD on rank 0, or
# MUMPS) and by LOBPCG preconditioned by multigrid, on 1 and 2 ranks; time and peak memory by
# /usr/bin/time -v, one process per run. Prints one JSON line per run, with the largest relative
# difference of its eigenvalues from those of the first variant that succeeded;
# bench/scale_modes_report.py makes the table. Not a test.
#   bench/run_scale_modes_bench.sh CELL.h5 "n1 n2 n3" "krylov-schur lobpcg-multigrid:2 krylov-schur:1:mumps" [results.jsonl]
#   NEV (default 20) modes.
set -euo pipefail
cell=$1
times=$2
variants=$3
nev=${NEV:-20}
source "$(dirname "${BASH_SOURCE[0]}")/scale_replica.sh"
results=${4:-$build/bench/scale-modes-results.jsonl}
reference=
# A variant is METHOD[:RANKS[:FACTORIZATION]].
for variant in $variants; do
  IFS=: read -r method ranks factorization <<< "$variant"
  ranks=${ranks:-1}
  factorization=${factorization:-cholmod}
  [[ "$method" == lobpcg-multigrid ]] && recorded=none || recorded=$factorization
  status=0
  /usr/bin/time -v -o "$work/time.txt" mpiexec -np "$ranks" --oversubscribe "$granet" modes --json --nev "$nev" \
    --method "$method" --factorization "$factorization" "$replica" 2> /dev/null > "$work/run.json" || status=$?
  if [[ -z "$reference" && "$status" -eq 0 ]]; then
    reference=$work/reference.json
    cp "$work/run.json" "$reference"
  fi
  /usr/bin/python3 "$root/bench/scale_modes_report.py" --record "$cell" "$times" "$method" "$ranks" "$recorded" \
    "$status" "$work/run.json" "${reference:-none}" "$work/time.txt" >> "$results"
done
