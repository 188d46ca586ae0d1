#!/usr/bin/env python3
"""Markdown table of the eigenmode benchmark (bench/run_modes_bench.sh): medians over the
repetitions of each variant, ratios to ARPACK, and how far each variant's 50 eigenvalues are
from the dense reference and from ARPACK's (max relative difference). Standard library only."""
import json
import statistics
import sys


def main(path):
    runs = [json.loads(line) for line in open(path) if line.strip()]
    groups = {}
    for r in runs:
        groups.setdefault((r["variant"], r["ranks"]), []).append(r)
    def first_ok(variant):
        for (v, _), rs in groups.items():
            for r in rs:
                if v == variant and "error" not in r:
                    return r
        return None
    dense, arpack = first_ok("dense-values"), first_ok("arpack-shift-invert")
    def deviation(values, reference):
        if reference is None or len(values) != len(reference["eigenvalues"]):
            return "n/a"
        return "%.1e" % max(abs(a - b) / b for a, b in zip(values, reference["eigenvalues"]))
    arpack_time = statistics.median(r["seconds"] for r in groups[("arpack-shift-invert", 1)]) if arpack else None
    print("| variant | ranks | runs | seconds (median) | / ARPACK | peak MB | zero modes | modes | vs dense | vs ARPACK |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for (variant, ranks), rs in groups.items():
        ok = [r for r in rs if "error" not in r]
        if not ok:
            failed = rs[0]
            when = " after %.1f s" % failed["seconds"] if "seconds" in failed else ""
            memory = "%.0f" % failed["peak_mb"] if "peak_mb" in failed else ""
            print("| %s | %d | %d | failed%s: %s | | %s | | | | |" % (
                variant, ranks, len(rs), when, failed["error"], memory))
            continue
        seconds = statistics.median(r["seconds"] for r in ok)
        memory = statistics.median(r["peak_mb"] for r in ok)
        ratio = "%.2f" % (seconds / arpack_time) if arpack_time else "n/a"
        values = ok[0]["eigenvalues"]
        print("| %s | %d | %d | %.2f | %s | %.0f | %d | %d | %s | %s |" % (
            variant, ranks, len(ok), seconds, ratio, memory, ok[0]["zero_modes"], len(values),
            deviation(values, dense), deviation(values, arpack)))
    if dense:
        print("\nlowest non-zero eigenvalues (dense): %s ... %s" % (dense["eigenvalues"][:3], dense["eigenvalues"][-1]))


if __name__ == "__main__":
    main(sys.argv[1])
