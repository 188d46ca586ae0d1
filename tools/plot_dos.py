#!/usr/bin/env python3
"""Density of states of contact networks, as SVG, from `granet modes --json --dos BINS` outputs.

    tools/plot_dos.py OUT.svg LABEL=modes.json [LABEL=modes.json ...]

Three panels against omega: the normalised density of states D(omega) (each JSON's "dos"), and
the mean participation ratio and mean rotational share of the modes in each bin (from "omega",
"participation", "rotational_share"). Standard library only."""
import json
import os
import sys

COLOURS = ["#1b6ca8", "#c0392b", "#27ae60", "#8e44ad", "#d35400", "#2c3e50"]
PANEL_W, PANEL_H, MARGIN = 340, 250, 72


def binned_mean(run, key):
    edges = run["dos"]["edges"]
    sums, counts = [0.0] * (len(edges) - 1), [0] * (len(edges) - 1)
    for omega, value in zip(run["omega"], run[key]):
        for b in range(len(edges) - 1):
            if edges[b] <= omega < edges[b + 1]:
                sums[b] += value
                counts[b] += 1
                break
    return [(0.5 * (edges[b] + edges[b + 1]), sums[b] / counts[b]) for b in range(len(sums)) if counts[b] > 0]


def panel(x0, title, series, ylabel):
    xs = [x for _, points in series for x, _ in points]
    ys = [y for _, points in series for _, y in points]
    xmax, ymax = max(xs), max(ys) * 1.08 or 1.0
    sx = lambda x: x0 + MARGIN + x / xmax * (PANEL_W - MARGIN - 12)
    sy = lambda y: PANEL_H - 40 - y / ymax * (PANEL_H - 70)
    out = [f'<text x="{x0 + PANEL_W / 2}" y="16" text-anchor="middle" font-size="13">{title}</text>',
           f'<rect x="{x0 + MARGIN}" y="30" width="{PANEL_W - MARGIN - 12}" height="{PANEL_H - 70}" fill="none" stroke="#999"/>']
    for k in range(5):
        x, y = xmax * k / 4, ymax * k / 4
        out.append(f'<text x="{sx(x)}" y="{PANEL_H - 26}" text-anchor="middle" font-size="10">{x:.3g}</text>')
        out.append(f'<text x="{x0 + MARGIN - 4}" y="{sy(y) + 3}" text-anchor="end" font-size="10">{y:.3g}</text>')
    out.append(f'<text x="{x0 + PANEL_W / 2}" y="{PANEL_H - 10}" text-anchor="middle" font-size="10">ω [rad/s]</text>')
    out.append(f'<text x="{x0 + 14}" y="{PANEL_H / 2}" font-size="10" transform="rotate(-90 {x0 + 14} {PANEL_H / 2})" '
               f'text-anchor="middle">{ylabel}</text>')
    for index, (label, points) in enumerate(series):
        colour = COLOURS[index % len(COLOURS)]
        path = " ".join(f"{sx(x):.1f},{sy(y):.1f}" for x, y in points)
        out.append(f'<polyline points="{path}" fill="none" stroke="{colour}" stroke-width="1.6"/>')
    return out


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    runs = []
    for argument in argv[2:]:
        label, _, path = argument.partition("=")
        with open(path) as f:
            runs.append((label, json.load(f)))
    density = []
    for label, run in runs:
        edges, values = run["dos"]["edges"], run["dos"]["density"]
        steps = []
        for b, v in enumerate(values):
            steps += [(edges[b], v), (edges[b + 1], v)]
        density.append((label, steps))
    body = panel(0, "density of states D(ω)", density, "D(ω) [s/rad]")
    body += panel(PANEL_W, "participation ratio", [(l, binned_mean(r, "participation")) for l, r in runs], "mean over the bin")
    body += panel(2 * PANEL_W, "rotational share", [(l, binned_mean(r, "rotational_share")) for l, r in runs], "mean over the bin")
    width, height = 3 * PANEL_W, PANEL_H + 24
    for index, (label, _) in enumerate(runs):
        x = 20 + 140 * index
        colour = COLOURS[index % len(COLOURS)]
        body.append(f'<line x1="{x}" y1="{height - 10}" x2="{x + 25}" y2="{height - 10}" stroke="{colour}" stroke-width="2"/>')
        body.append(f'<text x="{x + 30}" y="{height - 6}" font-size="11">{label}</text>')
    svg = (f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" font-family="sans-serif">'
           + "".join(body) + "</svg>\n")
    temporary = argv[1] + ".tmp"
    with open(temporary, "w") as f:
        f.write(svg)
    os.replace(temporary, argv[1])


if __name__ == "__main__":
    main(sys.argv)
