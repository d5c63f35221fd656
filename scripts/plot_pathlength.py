#!/usr/bin/env python3
"""Path length per navigation task and planner (the paper's Figs. C3, C4).

Usage: plot_pathlength.py [--out DIR] [--scenarios a,b] REPORT.json...

For each scenario (default: those named pathlength_*, else every one) one
figure, <scenario>.{png,svg} in DIR: the tasks (pairs) along x in order of
their shortest collision-free path length (the episodes' optimal_length_m),
and per planner the mean path length of the successful trials with their
min-max range; the lower panel shows the same as the excess over the
shortest path (path - shortest), where the planners' differences are
visible. A trial is one episode of (scenario, pair, planner): one per pair,
or one per repeat when the suite has "repeats". Failed trials are left out
of the points and counted in the labels: a planner's legend entry gives its
failures, and "s/n" above a task marks a planner that failed some of its n
trials there.

Prints a Markdown table on stdout: per task and planner, successes/trials
and the mean and sample standard deviation of the successful trials' path
length. Several reports (shards, or runs to pool) are read as one.
Matplotlib comes from Debian's python3-matplotlib (scripts/plot installs it).
"""
import argparse
import contextlib
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from plot_report import PALETTE, save, style  # noqa: E402

# The roles of scripts/make_pathlength_tasks' pairs, by pair index: in
# tables, and shorter under the figures' ticks.
ROLES = ["longest", "obstacle-free", "1/4 of longest", "2/4 of longest", "3/4 of longest"]
SHORT_ROLES = ["longest", "obst.-free", "1/4 way", "2/4 way", "3/4 way"]


def load(paths):
    episodes, scenarios, planners, geometry = [], [], [], {}
    for path in paths:
        with open(path) as f:
            report = json.load(f)
        if report.get("schema") != "povbench.report/1":
            sys.exit(f"{path}: schema: expected povbench.report/1")
        ctx = report.get("context", {})
        order = ctx.get("order", {})
        for e in report["episodes"]:
            episodes.append(e)
        for name in order.get("scenarios", []) + [e["scenario"] for e in report["episodes"]]:
            if name not in scenarios:
                scenarios.append(name)
        for name in order.get("planners", []) + [e["planner"] for e in report["episodes"]]:
            if name not in planners:
                planners.append(name)
        geometry.update(ctx.get("scenarios", {}))
    return episodes, scenarios, planners, geometry


def role(scenario, pair, roles=ROLES):
    if scenario.startswith("pathlength_") and pair < len(roles):
        return roles[pair]
    return ""


def mean_sd(xs):
    if not xs:
        return None, None
    m = sum(xs) / len(xs)
    if len(xs) < 2:
        return m, None
    return m, math.sqrt(sum((x - m) ** 2 for x in xs) / (len(xs) - 1))


def tasks_of(episodes, scenario):
    """{pair: shortest path length} for the scenario's episodes."""
    out = {}
    for e in episodes:
        if e["scenario"] == scenario:
            out.setdefault(e["pair"], e.get("optimal_length_m", 0.0))
    return sorted(out.items(), key=lambda kv: (kv[1], kv[0]))


def trials(episodes, scenario, pair, planner):
    return [e for e in episodes
            if e["scenario"] == scenario and e["pair"] == pair and e["planner"] == planner]


def figure(episodes, planners, scenario, out):
    tasks = tasks_of(episodes, scenario)
    if not tasks:
        print(f"no episodes of {scenario}", file=sys.stderr)
        return
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(3.5, 3.6), sharex=True,
                                      gridspec_kw={"height_ratios": [1, 1.2], "hspace": 0.12})
    width = 0.8 / len(planners)
    failed_total = {p: [0, 0] for p in planners}
    top_y = max(l for _, l in tasks) * 1.12
    for i, p in enumerate(planners):
        colour = PALETTE[i % len(PALETTE)]
        for k, (pair, shortest) in enumerate(tasks):
            x = k + (i - (len(planners) - 1) / 2) * width
            es = trials(episodes, scenario, pair, p)
            ok = [e["path_length_m"] for e in es if e["outcome"] == "success"]
            failed_total[p][0] += len(es) - len(ok)
            failed_total[p][1] += len(es)
            if es and len(ok) < len(es):
                top.text(x, top_y, f"{len(ok)}/{len(es)}", color=colour, fontsize=5,
                         rotation=90, ha="center", va="bottom")
            if not ok:
                continue
            m = sum(ok) / len(ok)
            for ax, base in ((top, 0.0), (bottom, shortest)):
                ax.errorbar([x], [m - base], yerr=[[m - min(ok)], [max(ok) - m]], fmt="o",
                            ms=2.5, color=colour, elinewidth=0.9, capsize=1.5)
    for k, (pair, shortest) in enumerate(tasks):
        top.hlines(shortest, k - 0.45, k + 0.45, color="black", lw=0.8,
                   label="shortest path" if k == 0 else None, zorder=0)
    bottom.axhline(0, color="black", lw=0.8, zorder=0)
    # Legend entries: one per planner with its failures, and the reference.
    for i, p in enumerate(planners):
        failed, n = failed_total[p]
        top.plot([], [], "o", ms=2.5, color=PALETTE[i % len(PALETTE)],
                 label=f"{p} ({failed} of {n} failed)")
    top.set_ylim(0, top_y * 1.1)
    top.set_ylabel("path length (m)")
    bottom.set_ylabel("path - shortest (m)")
    bottom.set_xticks(range(len(tasks)))
    bottom.set_xticklabels([f"{role(scenario, pair, SHORT_ROLES)}\npair {pair}\n{shortest:.1f} m"
                            .lstrip() for pair, shortest in tasks], fontsize=6)
    bottom.set_xlabel("navigation task (shortest collision-free path length)")
    n_trials = sorted({len(trials(episodes, scenario, pair, p))
                       for pair, _ in tasks for p in planners})
    top.set_title(f"Path length per task, {scenario}: successful trials, mean and "
                  f"min-max\n(trials per task and planner: {'/'.join(map(str, n_trials))})")
    top.legend(frameon=False, loc="upper left", bbox_to_anchor=(1.0, 1.0))
    os.makedirs(out, exist_ok=True)
    with contextlib.redirect_stdout(sys.stderr):
        save(fig, out, scenario)


def table(episodes, planners, scenario):
    lines = [f"### {scenario}", "",
             "| Task | Shortest m | Planner | Successes / trials | Mean path m | SD m |",
             "| --- | ---: | --- | ---: | ---: | ---: |"]
    for pair, shortest in tasks_of(episodes, scenario):
        label = f"{pair} {role(scenario, pair)}".strip()
        for p in planners:
            es = trials(episodes, scenario, pair, p)
            if not es:
                continue
            ok = [e["path_length_m"] for e in es if e["outcome"] == "success"]
            m, sd = mean_sd(ok)
            lines.append(f"| {label} | {shortest:.2f} | {p} | {len(ok)} / {len(es)} | "
                         f"{'-' if m is None else f'{m:.2f}'} | "
                         f"{'-' if sd is None else f'{sd:.2f}'} |")
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("reports", nargs="+")
    parser.add_argument("--out", default=".")
    parser.add_argument("--scenarios", default=None,
                        help="comma-separated (default: pathlength_*, else every one)")
    args = parser.parse_args()
    episodes, scenarios, planners, _ = load(args.reports)
    if args.scenarios:
        chosen = args.scenarios.split(",")
    else:
        chosen = [s for s in scenarios if s.startswith("pathlength_")] or scenarios
    style()
    for i, s in enumerate(chosen):
        figure(episodes, planners, s, args.out)
        print(("\n" if i else "") + table(episodes, planners, s), end="")


if __name__ == "__main__":
    main()
