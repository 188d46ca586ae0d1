#!/bin/bash
# Preparation wall time, the damped dynamics (--damped-dynamics) against FIRE from the gas (the
# default, docs/preparation.md "DH by minimisation"), the two of each state side by side on the two
# cores, one force-loop thread each; a Markdown table on stdout (docs/benchmarks.md).
#   bash bench/run_prepare_bench.sh [N] [SEED] [STATES]
#   e.g. bash bench/run_prepare_bench.sh 1000 1 "DHi DHo DLi DLo"
# GRANET_BUILD_DIR: the build to measure (default build/). Not a test: timings wander by ±20 %.
set -euo pipefail
n=${1:-1000}
seed=${2:-1}
states=${3:-"DHi DHo DLi DLo"}
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
granet=${GRANET_BUILD_DIR:-$root/build}/apps/granet
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

for state in $states; do
  for route in dynamics minimise; do
    flag=--minimise
    [ "$route" = dynamics ] && flag=--damped-dynamics
    "$granet" prepare --state "$state" --n "$n" --seed "$seed" --threads 1 $flag --quiet --json \
      --out "$work/$state-$route.h5" > "$work/$state-$route.json" &
  done
  wait
done

/usr/bin/python3 - "$work" "$n" "$seed" "$states" <<'EOF'
import json, sys
work, n, seed, states = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4].split()
print(f"{n} grains, seed {seed}, one thread each, the two routes of a state side by side:\n")
print("| state | route | wall s | steps (all stages) | Φ | z* | x0 | K0 | dynamics / minimise |")
print("|---|---|---|---|---|---|---|---|---|")
for state in states:
    runs = {r: json.load(open(f"{work}/{state}-{r}.json")) for r in ("dynamics", "minimise")}
    for route, d in runs.items():
        ratio = f"{runs['dynamics']['seconds'] / d['seconds']:.1f}" if route == "minimise" else ""
        steps = sum(s["steps"] for s in d["stages"])
        label = route if d["converged"] else route + " (NOT in equilibrium)"
        print(f"| {state} | {label} | {d['seconds']:.1f} | {steps} | {d['phi']:.4f} | {d['z_star']:.3f} | "
              f"{100 * d['x0']:.1f} % | {d['K0']:.3f} | {ratio} |")
EOF
