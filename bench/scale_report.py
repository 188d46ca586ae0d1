#!/usr/bin/python3
"""The scale benchmark's records and table (bench/run_scale_bench.sh, docs/benchmarks.md).

  scale_report.py --record CELL TIMES SOLVER RANKS STATUS CELL.json RUN.json TIME.txt  -> one JSON line
  scale_report.py RESULTS.jsonl                                                      -> markdown table
"""
import json
import os
import re
import sys


def peak_memory_mb(time_file):
    # /usr/bin/time -v of mpiexec reports the largest resident set among its children (one rank).
    text = open(time_file).read()
    kb = int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", text).group(1))
    wall = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (\S+)", text).group(1)
    seconds = 0.0
    for part in wall.split(":"):
        seconds = 60.0 * seconds + float(part)
    return kb / 1024.0, seconds


def record(cell, times, solver, ranks, status, cell_json, run_json, time_file):
    memory, wall = peak_memory_mb(time_file)
    row = {"cell": cell, "times": times, "solver": solver, "ranks": int(ranks), "status": int(status),
           "peak_MB": memory, "wall_s": wall}
    if int(status) == 0:
        c_cell = json.load(open(cell_json))["C"]
        run = json.load(open(run_json))
        scale = max(abs(x) for r in c_cell for x in r)
        row.update({"grains": run["state"]["N"], "backbone": run["n_backbone_grains"],
                    "iterations": run["solver"]["iterations"], "residual": run["solver"]["residual"],
                    "setup_s": run["solver"]["setup_seconds"], "solve_s": run["solver"]["solve_seconds"],
                    "total_s": run["solver"]["seconds"], "name": run["solver"]["name"],
                    "vs_cell": max(abs(a - b) for ra, rb in zip(run["C"], c_cell) for a, b in zip(ra, rb)) / scale})
    print(json.dumps(row))


def table(path):
    rows = [json.loads(line) for line in open(path) if line.strip()]
    print("| cell | copies | grains | solver | ranks | iterations | setup s | solve s | moduli s | wall s | peak MB "
          "| peak / grain | residual | max\\|C−C_cell\\| / max\\|C_cell\\| |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        r["cell"] = os.path.splitext(os.path.basename(r["cell"]))[0]
        r["times"] = "×".join(r["times"].split())
        if r["status"] != 0:
            print(f"| {r['cell']} | {r['times']} | | {r['solver']} | {r['ranks']} | failed (exit {r['status']}) "
                  f"| | | | {r['wall_s']:.0f} | {r['peak_MB']:.0f} | | | |")
            continue
        print(f"| {r['cell']} | {r['times']} | {r['grains']} | {r['solver']} | {r['ranks']} | {r['iterations']} "
              f"| {r['setup_s']:.1f} | {r['solve_s']:.1f} | {r['total_s']:.1f} | {r['wall_s']:.1f} | {r['peak_MB']:.0f} "
              f"| {r['peak_MB'] / r['grains'] * 1e3:.1f} kB | {r['residual']:.1e} | {r['vs_cell']:.1e} |")


if __name__ == "__main__":
    if sys.argv[1] == "--record":
        record(*sys.argv[2:10])
    else:
        table(sys.argv[1])
