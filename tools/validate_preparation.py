#!/usr/bin/python3
"""The validation of docs/preparation.md: every state of the seed prepared from SAMPLES gases
(`granet prepare --state S --n N --seed K --json`), the sample means and spreads of Phi, z, z*,
x0, K0, c2, f2 and the wall time, and the seed-1 state of each taken through the seed's path
(`granet compress --unload`), as a Markdown table on stdout. Runs JOBS commands side by side
and keeps what it made in DIR, so that a rerun only makes what is missing.

usage: tools/validate_preparation.py GRANET DIR [--n 1000] [--samples 3] [--jobs 2]
       [--states DHi,DHo,...] [-- EXTRA PREPARE OPTIONS]
"""
import argparse
import concurrent.futures
import csv
import io
import json
import os
import statistics
import subprocess
import sys
import time

STATES = ["DHi", "DHo", "DLi", "DLo", "LLi", "LLo"]


def run(command, log):
    begin = time.monotonic()
    with open(log, "w") as err:
        out = subprocess.run(command, stdout=subprocess.PIPE, stderr=err, text=True)
    return out.returncode, out.stdout, time.monotonic() - begin


def prepare(granet, directory, state, n, seed, extra):
    out = os.path.join(directory, f"{state}_s{seed}.h5")
    report = out + ".json"
    if os.path.exists(report):
        with open(report) as f:
            return json.load(f)
    code, text, seconds = run([granet, "prepare", "--state", state, "--n", str(n), "--seed", str(seed), "--json",
                               "--quiet", "--out", out] + extra, out + ".log")
    result = json.loads(text) if text.strip() else {}
    result["exit_status"] = code
    result["wall_seconds"] = seconds
    with open(report + ".tmp", "w") as f:
        json.dump(result, f)
    os.replace(report + ".tmp", report)
    return result


def compress(granet, directory, state, extra):
    start = os.path.join(directory, f"{state}_s1.h5")
    out = os.path.join(directory, f"{state}_path.h5")
    table = out + ".csv"
    if not os.path.exists(table):
        code, _, seconds = run([granet, "compress", start, "--unload", "--quiet", "--json", "--out", out] + extra,
                               out + ".log")
        code_info, text, _ = run([granet, "info", out, "--all-states"], out + ".info.log")
        with open(table + ".tmp", "w") as f:
            f.write(f"# exit {code}, {seconds:.0f} s\n" + text)
        os.replace(table + ".tmp", table)
    with open(table) as f:
        header = f.readline()
        rows = list(csv.DictReader(io.StringIO(f.read())))
    return header.strip("# \n"), rows


def spread(values, digits):
    if len(values) == 1:
        return f"{values[0]:.{digits}f}"
    return f"{statistics.mean(values):.{digits}f} ± {statistics.stdev(values):.{digits}f}"


def walls(results):
    return "/".join(f"{x['wall_seconds']:.0f}" for x in results)


def steps(results):
    """Thousands of DEM steps per sample, every stage: unlike wall seconds, not moved by load."""
    return "/".join(f"{sum(st['steps'] for st in x.get('stages', [])) / 1000:.0f}" for x in results)


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("granet")
    parser.add_argument("directory")
    parser.add_argument("--n", type=int, default=1000)
    parser.add_argument("--samples", type=int, default=3)
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--states", default=",".join(STATES))
    parser.add_argument("--no-path", action="store_true")
    args, extra = parser.parse_known_args()
    extra = [e for e in extra if e != "--"]
    states = args.states.split(",")
    os.makedirs(args.directory, exist_ok=True)
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        jobs = {(s, k): pool.submit(prepare, args.granet, args.directory, s, args.n, k, extra)
                for s in states for k in range(1, args.samples + 1)}
        results = {key: job.result() for key, job in jobs.items()}
        paths = {} if args.no_path else {s: pool.submit(compress, args.granet, args.directory, s, []) for s in states}
        paths = {s: job.result() for s, job in paths.items()}
    print("| state | samples | Φ | z | z* | x0 | K0 | c̃2 | f̃2 | |σ_shear|/σ1 max | steps (thousands) | wall s per sample |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    for s in states:
        r = [results[(s, k)] for k in range(1, args.samples + 1)]
        ok = [x for x in r if x.get("exit_status") == 0]
        if not ok:
            print(f"| {s} | 0 of {len(r)} converged | | | | | | | | | | |")
            continue
        shear = max(max(abs(x["sigma"][0][1]), abs(x["sigma"][1][2]), abs(x["sigma"][0][2])) / x["sigma"][0][0] for x in ok)
        print(f"| {s} | {len(ok)}" + ("" if len(ok) == len(r) else f" of {len(r)}") +
              f" | {spread([x['phi'] for x in ok], 4)} | {spread([x['z'] for x in ok], 2)}"
              f" | {spread([x['z_star'] for x in ok], 2)} | {spread([100 * x['x0'] for x in ok], 1)} %"
              f" | {spread([x['K0'] for x in ok], 3)} | {spread([x['c2'] for x in ok], 3)}"
              f" | {spread([x['f2'] for x in ok], 3)} | {shear:.1e}"
              f" | {steps(r)} | {walls(r)} |")
    if paths:
        print()
        print("| state | Φ start → top → end | z | z* | K0 | c̃2 at top, end | f̃2 at top"
              " | K0 of the normal forces, of eq. (13), at top | path |")
        print("|---|---|---|---|---|---|---|---|---|")
        for s, (status, rows) in paths.items():
            if not rows:
                print(f"| {s} | ({status}) | | | | | | | |")
                continue
            top = max(rows, key=lambda row: float(row["sigma11"]))
            first, last = rows[0], rows[-1]
            f = lambda key, d: f"{float(first[key]):.{d}f} → {float(top[key]):.{d}f} → {float(last[key]):.{d}f}"
            # Paths tabulated before `info` reported the normal forces' K0 lack those columns.
            parts = [f"{float(top[key]):.3f}" if top.get(key) else "–" for key in ("K0_normal_forces", "K0_first_order")]
            print(f"| {s} | {f('phi', 4)} | {f('z', 2)} | {f('z_star', 2)} | {f('K0', 3)} | "
                  f"{float(top['c2']):.3f}, {float(last['c2']):.3f} | {float(top['f2']):.3f} | {', '.join(parts)}"
                  f" | {status} |")


if __name__ == "__main__":
    sys.exit(main())
