#!/usr/bin/python3
"""Density of states of contact networks from `granet modes --json --dos BINS` outputs (matplotlib).

    tools/plot_dos.py OUT.svg|OUT.png|OUT.pdf LABEL=modes.json [LABEL=modes.json ...]

Three panels against omega: the normalised density of states D(omega) (each JSON's "dos"), and
the mean participation ratio and mean rotational share of the modes in each bin (from "omega",
"participation", "rotational_share"). The format follows OUT's extension. Needs matplotlib."""
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def binned_mean(run, key):
    edges = run["dos"]["edges"]
    sums, counts = [0.0] * (len(edges) - 1), [0] * (len(edges) - 1)
    for omega, value in zip(run["omega"], run[key]):
        for b in range(len(edges) - 1):
            if edges[b] <= omega < edges[b + 1]:
                sums[b] += value
                counts[b] += 1
                break
    points = [(0.5 * (edges[b] + edges[b + 1]), sums[b] / counts[b]) for b in range(len(sums)) if counts[b] > 0]
    return [p[0] for p in points], [p[1] for p in points]


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    runs = []
    for argument in argv[2:]:
        label, _, path = argument.partition("=")
        with open(path) as f:
            runs.append((label, json.load(f)))
    fig, (density, participation, rotation) = plt.subplots(1, 3, figsize=(13, 4))
    for index, (label, run) in enumerate(runs):
        colour = f"C{index}"
        density.stairs(run["dos"]["density"], run["dos"]["edges"], color=colour, label=label)
        participation.plot(*binned_mean(run, "participation"), color=colour, label=label)
        rotation.plot(*binned_mean(run, "rotational_share"), color=colour, label=label)
    for ax, title, ylabel in [(density, "density of states D(ω)", "D(ω) [s/rad]"),
                              (participation, "participation ratio", "mean over the bin"),
                              (rotation, "rotational share", "mean over the bin")]:
        ax.set_title(title, fontsize=10)
        ax.set_xlabel("ω [rad/s]")
        ax.set_ylabel(ylabel)
        ax.set_xlim(left=0)
        ax.set_ylim(bottom=0)
        ax.grid(True, linewidth=0.3, alpha=0.5)
    density.legend(fontsize=8)
    fig.tight_layout()
    extension = os.path.splitext(argv[1])[1][1:] or "svg"
    fig.savefig(argv[1] + ".tmp", format=extension)
    os.replace(argv[1] + ".tmp", argv[1])


if __name__ == "__main__":
    main(sys.argv)
