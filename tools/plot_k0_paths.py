#!/usr/bin/python3
"""K0 = sigma2/sigma1 along the oedometric cycle of each initial state, beside what the seed
says of it (Sec. III: the initial K0 of the oedometric assemblies, the range reached at
31.2 MPa by the initially isotropic states and DHo, the unloading values), from `granet info
--all-states` CSV tables (matplotlib).

    tools/plot_k0_paths.py OUT.png STATE=path.csv [STATE=path.csv ...]

STATE is one of the seed's six (DHi, DHo, DLi, DLo, LLi, LLo); loading solid, unloading dashed,
the seed's statements in the same colour: markers at 10 kPa for the assembled K0 (DHo 0.94,
DLo 0.51, LLo 0.72), a bar at the top of the cycle for "down to the range 0.6-0.8" (DHi, DLi,
LLi, DHo), dotted lines for "stays roughly constant" (LLo, DLo), and bars at the end of the
cycle for "moderately (up to 0.7-0.9)" (LLo, DLo) and the marker 1.6 for DHi."""
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from plot_path import branches, read  # noqa: E402  (the same CSV tables and branches)

STATES = ["DHi", "DHo", "DLi", "DLo", "LLi", "LLo"]
BOTTOM, TOP = 1e4, 3.12e7  # the seed's cycle [Pa]
ASSEMBLED = {"DHi": 1.0, "DLi": 1.0, "LLi": 1.0, "DHo": 0.94, "DLo": 0.51, "LLo": 0.72}
RANGE_AT_TOP = {name: (0.6, 0.8) for name in ("DHi", "DLi", "LLi", "DHo")}
CONSTANT_ON_LOADING = ("LLo", "DLo")
RANGE_AT_END = {"LLo": (0.7, 0.9), "DLo": (0.7, 0.9)}
VALUE_AT_END = {"DHi": 1.6}


def seed_statements(ax, state, colour, offset):
    """The seed's words on `state` as marks; `offset` spreads the bars of several states."""
    ax.plot([BOTTOM], [ASSEMBLED[state]], marker="D", markersize=6, markerfacecolor="none", color=colour)
    if state in RANGE_AT_TOP:
        low, high = RANGE_AT_TOP[state]
        ax.vlines(TOP * offset, low, high, color=colour, linewidth=3, alpha=0.5)
    if state in CONSTANT_ON_LOADING:
        ax.hlines(ASSEMBLED[state], BOTTOM, TOP, color=colour, linestyle=":", linewidth=1)
    if state in RANGE_AT_END:
        low, high = RANGE_AT_END[state]
        ax.vlines(BOTTOM / offset, low, high, color=colour, linewidth=3, alpha=0.5)
    if state in VALUE_AT_END:
        ax.plot([BOTTOM / offset], [VALUE_AT_END[state]], marker="*", markersize=9, color=colour)


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.5), sharey=True)
    for index, argument in enumerate(argv[2:]):
        state, _, path = argument.partition("=")
        if state not in STATES:
            sys.exit(f"{argument}: the state must be one of {', '.join(STATES)}")
        colour = f"C{STATES.index(state)}"
        ax = axes[0] if state.endswith("i") else axes[1]
        rows = read(path)
        for branch, style in zip(branches(rows), ("-", "--")):
            if len(branch) > 1:
                ax.plot([r["sigma11"] for r in branch], [r["K0"] for r in branch], style, color=colour,
                        label=state if style == "-" else None)
        seed_statements(ax, state, colour, 1.0 + 0.25 * index)
    for ax, title in zip(axes, ("isotropic assemblies", "oedometric assemblies")):
        ax.set_xscale("log")
        ax.set_xlabel("σ1 [Pa]")
        ax.set_title(title, fontsize=10)
        ax.grid(True, which="both", linewidth=0.3, alpha=0.5)
        ax.legend(fontsize=8, title="granet: solid loading, dashed unloading", title_fontsize=7)
    axes[0].set_ylabel("K0 = σ2/σ1")
    fig.text(0.5, 0.005, "the seed (Sec. III): ◇ assembled K0; bar at 31.2 MPa: 'down to the range 0.6–0.8'; "
             "dotted: 'stays roughly constant'; bar at 10 kPa: 'moderately (up to 0.7–0.9)'; ★ DHi 1.6",
             ha="center", fontsize=7)
    fig.tight_layout(rect=(0, 0.03, 1, 1))
    extension = os.path.splitext(argv[1])[1][1:] or "png"
    fig.savefig(argv[1] + ".tmp", format=extension, dpi=120)
    os.replace(argv[1] + ".tmp", argv[1])


if __name__ == "__main__":
    main(sys.argv)
