#!/usr/bin/python3
"""The scale modes benchmark's records and table (bench/run_scale_modes_bench.sh, docs/modes.md).

  scale_modes_report.py --record CELL TIMES METHOD RANKS FACTORIZATION STATUS RUN.json REFERENCE.json TIME.txt
  scale_modes_report.py RESULTS.jsonl          -> markdown table
"""
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from scale_report import peak_memory_mb  # noqa: E402


def record(cell, times, method, ranks, factorization, status, run_json, reference_json, time_file):
    memory, wall = peak_memory_mb(time_file)
    row = {"cell": cell, "times": times, "method": method, "ranks": int(ranks), "factorization": factorization,
           "status": int(status), "peak_MB": memory, "wall_s": wall}
    if int(status) == 0:
        run = json.load(open(run_json))
        row.update({"grains": run["n_grains"], "unknowns": run["n_unknowns"], "modes": len(run["eigenvalue"]),
                    "seconds": run["seconds"], "setup_s": run["operator_setup_seconds"],
                    "operator_s": run["operator_seconds"], "applications": run["operator_applications"],
                    "runs": run["eigensolver_runs"], "max_residual": run["max_residual"],
                    "operator": run["preconditioner"] or run["shift_invert_solver"]})
        if reference_json != "none":
            reference = json.load(open(reference_json))["eigenvalue"]
            pairs = list(zip(run["eigenvalue"], reference))
            row["vs_first"] = max((abs(a - b) / b for a, b in pairs), default=0.0)
    print(json.dumps(row))


def table(path):
    rows = [json.loads(line) for line in open(path) if line.strip()]
    print("| cell | copies | grains | method | ranks | operator | applications | set-up s | operator s | modes s "
          "| wall s | peak MB | max residual | vs first |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        cell = os.path.splitext(os.path.basename(r["cell"]))[0]
        copies = "×".join(r["times"].split())
        if r["status"] != 0:
            print(f"| {cell} | {copies} | | {r['method']} | {r['ranks']} | failed (exit {r['status']}) | | | | "
                  f"| {r['wall_s']:.0f} | {r['peak_MB']:.0f} | | |")
            continue
        operator = r["operator"] if r["factorization"] == "none" else r["factorization"]
        print(f"| {cell} | {copies} | {r['grains']} | {r['method']} | {r['ranks']} | {operator.split(':')[0]} "
              f"| {r['applications']} | {r['setup_s']:.1f} | {r['operator_s']:.1f} | {r['seconds']:.1f} "
              f"| {r['wall_s']:.1f} | {r['peak_MB']:.0f} | {r['max_residual']:.1e} | {r.get('vs_first', 0.0):.1e} |")


if __name__ == "__main__":
    if sys.argv[1] == "--record":
        record(*sys.argv[2:11])
    else:
        table(sys.argv[1])
