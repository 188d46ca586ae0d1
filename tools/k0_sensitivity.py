#!/usr/bin/python3
"""How the stress ratio K0 = (s22 + s33) / (2 s11) along the seed's oedometric loading follows the
DEM's settings (docs/preparation.md, "K0 against the protocol"): one stored state taken through
the seed's loading levels by `granet compress` once per variant of its options, side by side,
and, for each variant, K0, c2, f2, z* and the fraction of contacts at Coulomb's limit at a few
levels, as a Markdown table on stdout, the rows as DIR/k0_sensitivity.csv, and the K0 paths as
DIR/k0_sensitivity.png. A rerun keeps the variants already run.

usage: tools/k0_sensitivity.py GRANET START.h5 DIR [--jobs 2] [--only NAME,NAME]
"""
import argparse
import concurrent.futures
import csv
import io
import json
import os
import subprocess
import sys
import time

# name: extra options of `granet compress` (the defaults: I = 1e-3, Cundall 0.3, stabilization
# 2000 steps, normal damping 0.98, no tangential damping, dt 0.2 (0.1 until 24 December 2026),
# shear stresses imposed).
VARIANTS = {
    "default": [],
    "fixed shear": ["--fixed-shear"],
    "I 3e-4": ["--inertia", "3e-4"],
    "I 1e-4": ["--inertia", "1e-4"],
    "I 3e-3": ["--inertia", "3e-3"],
    "Cundall 0": ["--local-damping", "0"],
    "Cundall 0.7": ["--local-damping", "0.7"],
    "stabilization 0": ["--stabilization", "0"],
    "stabilization 20000": ["--stabilization", "20000"],
    "normal damping 0.3": ["--damping", "0.3"],
    "tangential damping 0.5": ["--tangential-damping", "0.5"],
    "dt 0.05": ["--dt-fraction", "0.05"],
    "dt 0.1": ["--dt-fraction", "0.1"],
    "no unloading rescale": ["--no-unloading-rescale"],
    "mu 0.1": ["--mu", "0.1"],
    "mu 0.5": ["--mu", "0.5"],
}
REPORTED = [1e4, 1e5, 1e6, 31.2e6]


def run_variant(granet, start, directory, name, options):
    slug = name.replace(" ", "_")
    out = os.path.join(directory, f"{slug}.h5")
    record = out + ".json"
    if os.path.exists(record):
        with open(record) as f:
            kept = json.load(f)
        # A variant is kept by its options, not its name alone (a record from before a rename
        # or a change of the variant's options is run again).
        if kept.get("options") == options:
            return kept
    begin = time.monotonic()
    with open(out + ".log", "w") as err:
        path = subprocess.run([granet, "compress", start, "--quiet", "--json", "--out", out] + options,
                              stdout=subprocess.PIPE, stderr=err, text=True)
    seconds = time.monotonic() - begin
    info = subprocess.run([granet, "info", out, "--all-states"], stdout=subprocess.PIPE, text=True)
    rows = list(csv.DictReader(io.StringIO(info.stdout)))
    levels = json.loads(path.stdout)["states"] if path.stdout.strip() else []
    result = {"name": name, "options": options, "exit_status": path.returncode, "seconds": seconds,
              "rows": rows, "levels": levels}
    with open(record + ".tmp", "w") as f:
        json.dump(result, f)
    os.replace(record + ".tmp", record)
    return result


def nearest(rows, sigma):
    return min(rows, key=lambda r: abs(float(r["sigma11"]) / sigma - 1.0))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("granet")
    parser.add_argument("start")
    parser.add_argument("directory")
    parser.add_argument("--jobs", type=int, default=2)
    parser.add_argument("--only", default="")
    args = parser.parse_args()
    names = args.only.split(",") if args.only else list(VARIANTS)
    os.makedirs(args.directory, exist_ok=True)
    with concurrent.futures.ThreadPoolExecutor(args.jobs) as pool:
        jobs = {n: pool.submit(run_variant, args.granet, args.start, args.directory, n, VARIANTS[n]) for n in names}
        results = {n: j.result() for n, j in jobs.items()}
    table = []
    print("| variant | K0 at " + " | ".join(f"{s / 1e6:g} MPa" for s in REPORTED) +
          " | c̃2, f̃2 at 31.2 MPa | K0 of the normal forces, of eq. (13), at 31.2 MPa"
          " | z* at 31.2 MPa | at Coulomb's limit, 31.2 MPa | wall s |")
    print("|---|" + "---|" * (len(REPORTED) + 5))
    for n in names:
        r = results[n]
        if r["exit_status"] != 0 or not r["rows"]:
            print(f"| {n} | exit {r['exit_status']} |" + " |" * (len(REPORTED) + 4))
            continue
        top = nearest(r["rows"], REPORTED[-1])
        slip = [lv.get("near_coulomb_fraction") for lv in r["levels"] if lv.get("branch") == "loading"]
        k0 = [float(nearest(r["rows"], s)["K0"]) for s in REPORTED]
        # Rows of runs recorded before `info` reported them have no such columns.
        parts = [f"{float(top[key]):.3f}" if top.get(key) else "–" for key in ("K0_normal_forces", "K0_first_order")]
        print(f"| {n} | " + " | ".join(f"{k:.3f}" for k in k0) +
              f" | {float(top['c2']):.3f}, {float(top['f2']):.3f} | {', '.join(parts)} | {float(top['z_star']):.2f} | "
              f"{slip[-1]:.3f} | {r['seconds']:.0f} |")
        for row in r["rows"]:
            table.append({"variant": n, "sigma11": row["sigma11"], "K0": row["K0"], "c2": row["c2"], "f2": row["f2"],
                          "z_star": row["z_star"], "phi": row["phi"]})
    with open(os.path.join(args.directory, "k0_sensitivity.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(table[0]))
        w.writeheader()
        w.writerows(table)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        return 0
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for n in names:
        rows = [t for t in table if t["variant"] == n]
        if rows:
            ax.plot([float(t["sigma11"]) for t in rows], [float(t["K0"]) for t in rows], marker=".", label=n)
    ax.axhspan(0.6, 0.8, color="0.85", zorder=0, label="seed: 0.6–0.8 at 31.2 MPa")
    ax.set_xscale("log")
    ax.set_xlabel("σ1 [Pa]")
    ax.set_ylabel("K0 = (σ2 + σ3) / 2σ1")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(args.directory, "k0_sensitivity.png"), dpi=120)
    return 0


if __name__ == "__main__":
    sys.exit(main())
