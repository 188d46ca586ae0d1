#!/usr/bin/env python3
"""Trend plots of oedometric paths, as SVG, from `granet info --all-states` CSV tables.

    tools/plot_path.py OUT.svg LABEL=path.csv [LABEL=path.csv ...]

One panel per quantity (phi, z, z*, K0) against sigma11 on a log axis; loading solid, unloading
dashed. Standard library only, so that docs can be regenerated on any machine."""
import csv
import math
import sys

QUANTITIES = [("phi", "solid fraction Φ"), ("z", "coordination z"), ("z_star", "backbone z*"), ("K0", "K0")]
COLOURS = ["#1b6ca8", "#c0392b", "#27ae60", "#8e44ad", "#d35400", "#2c3e50"]
PANEL_W, PANEL_H, MARGIN = 360, 240, 55


def read(path):
    rows = []
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            rows.append({k: (float(v) if k not in ("label",) else v) for k, v in row.items()})
    return rows


def branches(rows):
    """Splits a path at its largest sigma11 into loading and unloading."""
    peak = max(range(len(rows)), key=lambda k: rows[k]["sigma11"])
    return rows[: peak + 1], rows[peak:]


def panel(x0, y0, title, series, key):
    xs = [math.log10(r["sigma11"]) for _, rows in series for r in rows]
    ys = [r[key] for _, rows in series for r in rows]
    xmin, xmax = min(xs), max(xs)
    ymin, ymax = min(ys), max(ys)
    pad = 0.08 * (ymax - ymin or abs(ymax) or 1.0)
    ymin, ymax = ymin - pad, ymax + pad
    sx = lambda x: x0 + MARGIN + (x - xmin) / (xmax - xmin or 1.0) * (PANEL_W - MARGIN - 10)
    sy = lambda y: y0 + PANEL_H - 35 - (y - ymin) / (ymax - ymin) * (PANEL_H - 60)
    out = [f'<text x="{x0 + PANEL_W / 2}" y="{y0 + 16}" text-anchor="middle" font-size="13">{title}</text>',
           f'<rect x="{x0 + MARGIN}" y="{y0 + 25}" width="{PANEL_W - MARGIN - 10}" height="{PANEL_H - 60}" '
           'fill="none" stroke="#999"/>']
    for decade in range(math.ceil(xmin), math.floor(xmax) + 1):
        out.append(f'<text x="{sx(decade)}" y="{y0 + PANEL_H - 20}" text-anchor="middle" font-size="10">1e{decade}</text>')
    for k in range(5):
        y = ymin + (ymax - ymin) * k / 4
        out.append(f'<text x="{x0 + MARGIN - 4}" y="{sy(y) + 3}" text-anchor="end" font-size="10">{y:.3g}</text>')
    out.append(f'<text x="{x0 + PANEL_W / 2}" y="{y0 + PANEL_H - 5}" text-anchor="middle" font-size="10">σ11 [Pa]</text>')
    for index, (label, rows) in enumerate(series):
        colour = COLOURS[index % len(COLOURS)]
        for branch, dash in zip(branches(rows), ("", ' stroke-dasharray="5,3"')):
            if len(branch) < 2:
                continue
            points = " ".join(f"{sx(math.log10(r['sigma11'])):.1f},{sy(r[key]):.1f}" for r in branch)
            out.append(f'<polyline points="{points}" fill="none" stroke="{colour}" stroke-width="1.6"{dash}/>')
    return out


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    series = []
    for argument in argv[2:]:
        label, _, path = argument.partition("=")
        series.append((label, read(path)))
    width, height = 2 * PANEL_W, 2 * PANEL_H + 30
    body = []
    for k, (key, title) in enumerate(QUANTITIES):
        body += panel((k % 2) * PANEL_W, (k // 2) * PANEL_H, title, series, key)
    for index, (label, _) in enumerate(series):
        x = 20 + 110 * index
        colour = COLOURS[index % len(COLOURS)]
        body.append(f'<line x1="{x}" y1="{height - 12}" x2="{x + 25}" y2="{height - 12}" stroke="{colour}" stroke-width="2"/>')
        body.append(f'<text x="{x + 30}" y="{height - 8}" font-size="11">{label}</text>')
    body.append(f'<text x="{width - 10}" y="{height - 8}" text-anchor="end" font-size="10">solid: loading, dashed: unloading</text>')
    svg = (f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" font-family="sans-serif">'
           + "".join(body) + "</svg>\n")
    temporary = argv[1] + ".tmp"
    with open(temporary, "w") as f:
        f.write(svg)
    import os
    os.replace(temporary, argv[1])


if __name__ == "__main__":
    main(sys.argv)
