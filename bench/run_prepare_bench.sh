#!/bin/bash
# Preparation wall time and steps of two variants of `granet prepare`, the two of each state side
# by side on the two cores, one force-loop thread each; a Markdown table on stdout
# (docs/benchmarks.md). By default the variants are the damped dynamics (--damped-dynamics)
# against FIRE from the gas (the default, docs/preparation.md "DH by minimisation"); A and B
# replace them, each as "label:options", e.g. the former time step against today's:
#   bash bench/run_prepare_bench.sh [N] [SEED] [STATES] [A] [B]
#   e.g. bash bench/run_prepare_bench.sh 1000 1 "DHi DHo DLi DLo"
#        bash bench/run_prepare_bench.sh 1000 1 "LLi LLo" "dt 0.1:--dt-fraction 0.1" "dt 0.2:--dt-fraction 0.2"
# GRANET_BUILD_DIR: the build to measure (default build/). GRANET_A, GRANET_B: the granet binary
# of variant A or B instead (e.g. a wrapper that runs a build of another commit with its own
# libraries), to measure a change of the code before and after:
#   GRANET_A=/tmp/before/granet bash bench/run_prepare_bench.sh 4000 1 "DHi" "before:" "after:"
# Not a test: timings wander by ±20 %.
set -euo pipefail
n=${1:-1000}
seed=${2:-1}
states=${3:-"DHi DHo DLi DLo"}
a=${4:-"dynamics:--damped-dynamics"}
b=${5:-"minimise:--minimise"}
for variant in "$a" "$b"; do
  [[ $variant == *:* ]] || { echo "run_prepare_bench.sh: a variant is label:options, got '$variant'" >&2; exit 2; }
done
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
granet=${GRANET_BUILD_DIR:-$root/build}/apps/granet
declare -A binary=([a]=${GRANET_A:-$granet} [b]=${GRANET_B:-$granet})
export OMP_NUM_THREADS=1 OPENBLAS_NUM_THREADS=1
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

for state in $states; do
  pids=()
  for k in a b; do
    variant=${!k}
    # shellcheck disable=SC2086  # the options are words
    "${binary[$k]}" prepare --state "$state" --n "$n" --seed "$seed" --threads 1 ${variant#*:} --quiet --json \
      --out "$work/$state-$k.h5" > "$work/$state-$k.json" &
    pids+=($!)
  done
  # A prepare that fails (not merely unconverged: status 5 still writes its report) stops the bench.
  for pid in "${pids[@]}"; do
    status=0
    wait "$pid" || status=$?
    [ "$status" -eq 0 ] || [ "$status" -eq 5 ] || { echo "run_prepare_bench.sh: $state: prepare exited $status" >&2; exit 1; }
  done
done

/usr/bin/python3 - "$work" "$n" "$seed" "$states" "${a%%:*}" "${b%%:*}" <<'EOF'
import json, sys
work, n, seed, states, label_a, label_b = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4].split(), sys.argv[5], sys.argv[6]
print(f"{n} grains, seed {seed}, one thread each, the two variants of a state side by side:\n")
print(f"| state | variant | wall s | steps (all stages) | Φ | z* | x0 | K0 | {label_a} / {label_b}, wall (steps) |")
print("|---|---|---|---|---|---|---|---|---|")
for state in states:
    runs = {k: json.load(open(f"{work}/{state}-{k}.json")) for k in ("a", "b")}
    steps = {k: sum(s["steps"] for s in d["stages"]) for k, d in runs.items()}
    for k, d in runs.items():
        ratio = (f"{runs['a']['seconds'] / d['seconds']:.1f} ({steps['a'] / steps['b']:.1f})" if k == "b" else "")
        label = {"a": label_a, "b": label_b}[k]
        label = label if d["converged"] else label + " (NOT in equilibrium)"
        print(f"| {state} | {label} | {d['seconds']:.1f} | {steps[k]} | {d['phi']:.4f} | {d['z_star']:.3f} | "
              f"{100 * d['x0']:.1f} % | {d['K0']:.3f} | {ratio} |")
EOF
