#!/usr/bin/env python3
"""Success rate against segmentation-noise strength, one line per planner.

Usage: plot_robustness.py [--out DIR] REPORT.json...
Each report is one run of the same suite under the noisy segmentation model
at some strength (read from the report's echoed suite); the points are the
pooled ("all") success rates with their Wilson 95 % intervals.
"""
import argparse
import json
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_report import PALETTE, save, style  # noqa: E402


def strength(report):
    seg = report["context"]["suite"].get("segmentation", {})
    return 0.0 if seg.get("model", "perfect") == "perfect" else seg.get("strength", 1.0)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("reports", nargs="+")
    parser.add_argument("--out", default=".")
    args = parser.parse_args()
    points = {}  # planner -> [(strength, rate, lo, hi)]
    n = set()
    for path in args.reports:
        with open(path) as f:
            report = json.load(f)
        s = strength(report)
        for row in report["summary"]:
            if row["scenario"] != "all":
                continue
            lo, hi = row["success_ci95"]
            points.setdefault(row["planner"], []).append((s, row["success_rate"], lo, hi))
            n.add(row["n"])
    style()
    fig, ax = plt.subplots(figsize=(3.5, 2.3))
    for i, (planner, pts) in enumerate(points.items()):
        pts.sort()
        xs = [p[0] for p in pts]
        ys = [p[1] for p in pts]
        yerr = [[p[1] - p[2] for p in pts], [p[3] - p[1] for p in pts]]
        ax.errorbar(xs, ys, yerr=yerr, marker="o", markersize=3, capsize=2,
                    color=PALETTE[i % len(PALETTE)], label=planner, linewidth=1)
    # Strengths span 0.1 to 4 and 0 is the perfect model: linear near 0,
    # logarithmic beyond.
    ax.set_xscale("symlog", linthresh=0.1, linscale=0.5)
    xs_all = sorted({p[0] for pts in points.values() for p in pts})
    ax.set_xticks(xs_all)
    ax.set_xticklabels([f"{x:g}" for x in xs_all])
    ax.set_xlabel("segmentation noise strength (1 = robustness.json's model)")
    ax.set_ylabel("success rate")
    ax.set_ylim(-0.02, 1.05)
    ax.set_title(f"Success under segmentation noise, env1/3/5 (n = {'/'.join(map(str, sorted(n)))} per point)")
    ax.legend(frameon=False, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    os.makedirs(args.out, exist_ok=True)
    save(fig, args.out, "robustness")


if __name__ == "__main__":
    main()
