#!/usr/bin/python3
"""Trend plots of oedometric paths from `granet info --all-states` CSV tables (matplotlib).

    tools/plot_path.py OUT.svg|OUT.png|OUT.pdf LABEL=path.csv [LABEL=path.csv ...]

One panel per quantity (phi, z, z*, K0) against sigma11 on a log axis; loading solid, unloading
dashed. The format follows OUT's extension. Needs matplotlib (Debian python3-matplotlib)."""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

QUANTITIES = [("phi", "solid fraction Φ"), ("z", "coordination z"), ("z_star", "backbone z*"), ("K0", "K0")]


def read(path):
    with open(path, newline="") as f:
        return [{k: (v if k in ("label", "checks") else float(v)) for k, v in row.items()} for row in csv.DictReader(f)]


def branches(rows):
    """Splits a path at its largest sigma11 into loading and unloading."""
    peak = max(range(len(rows)), key=lambda k: rows[k]["sigma11"])
    return rows[: peak + 1], rows[peak:]


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    series = []
    for argument in argv[2:]:
        label, _, path = argument.partition("=")
        series.append((label, read(path)))
    fig, axes = plt.subplots(2, 2, figsize=(9, 6.5))
    for ax, (key, title) in zip(axes.flat, QUANTITIES):
        for index, (label, rows) in enumerate(series):
            colour = f"C{index}"
            for branch, style in zip(branches(rows), ("-", "--")):
                if len(branch) > 1:
                    ax.plot([r["sigma11"] for r in branch], [r[key] for r in branch], style, color=colour,
                            label=label if style == "-" else None)
        ax.set_xscale("log")
        ax.set_xlabel("σ11 [Pa]")
        ax.set_title(title, fontsize=10)
        ax.grid(True, which="both", linewidth=0.3, alpha=0.5)
    axes.flat[0].legend(fontsize=8, title="solid: loading, dashed: unloading", title_fontsize=7)
    fig.tight_layout()
    extension = os.path.splitext(argv[1])[1][1:] or "svg"
    fig.savefig(argv[1] + ".tmp", format=extension)
    os.replace(argv[1] + ".tmp", argv[1])


if __name__ == "__main__":
    main(sys.argv)
