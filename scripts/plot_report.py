#!/usr/bin/env python3
"""The paper's figures from a povbench report (povbench.report/1).

Usage: scripts/plot_report.py REPORT.json [--out DIR] [--maps env3,env5]
                              [--tasks env3,env5] [--compute cpu|wall]

Writes PNG and SVG, sized for a paper's column (3.5 in wide):
  success_rate.{png,svg}     success rate per environment with Wilson 95 %
                             intervals (paper Fig. C2)
  path_length_<env>.{...}    path length per navigation task (pair) over the
                             pairs every planner completed (Figs. C3, C4)
  compute_time.{...}         compute time per action per environment, median
                             with the 5th-95th percentile of episodes (C1):
                             the planner call's thread CPU time (a busy
                             machine does not inflate it), wall time with
                             --compute wall
  distributions.{...}        box plots per planner and environment of the
                             time to the goal and the path length (episodes
                             that reached it) and of the least clearance
                             (every episode), as OMPL's Planner Arena shows
  trajectories_<env>.{...}   every planner's trajectories on the map (paper
                             Fig. env maps; needs a run with --trajectories)
Matplotlib comes from Debian's python3-matplotlib (scripts/plot installs it);
the palette, the scenario geometry's reader and the trajectory codec from
the povbench module in build/python (scripts/build makes it).
"""
import argparse
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle, Polygon  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "build", "python"))
try:
    from povbench.report import (palette, scenario_geometry,  # noqa: E402
                                 trajectory_samples)
except ImportError as error:
    sys.exit(f"plot_report.py needs the povbench module in build/python "
             f"(scripts/build makes it): {error}")

# The one palette of the renders, the page and these figures
# (common/palette.h): planners' tracks, start, goal, failed tracks.
COLOURS = palette()
PALETTE = COLOURS["tracks"]
GREY = (0.55, 0.55, 0.55)


def class_colour(report, name, ground=False):
    """A class's colour from the report's context.classes (the C++ table of
    semantic classes); ground classes are drawn lighter, as in the renders'
    maps. Reports older than context.classes get grey."""
    rgb = report.get("context", {}).get("classes", {}).get(name)
    colour = tuple(c / 255 for c in rgb) if rgb else GREY
    if ground:
        colour = tuple(0.35 * c + 0.65 for c in colour)
    return colour


def metric_label(report, key, fallback):
    """An axis label from the report's metric table: its doc's first words
    are too long, so the key's name with the unit, e.g. "path length (m)"."""
    for m in report.get("metrics", []):
        if m.get("key") == key:
            name = key.rsplit("_", 1)[0] if m.get("unit") else key
            name = name.replace("_", " ")
            return f"{name} ({m['unit']})" if m.get("unit") else name
    return fallback


def style():
    plt.rcParams.update({
        "font.size": 8, "axes.titlesize": 8, "axes.labelsize": 8,
        "legend.fontsize": 7, "xtick.labelsize": 7, "ytick.labelsize": 7,
        "figure.dpi": 200, "savefig.bbox": "tight", "axes.spines.top": False,
        "axes.spines.right": False,
    })


def save(fig, out, name):
    for ext in ("png", "svg"):
        fig.savefig(os.path.join(out, f"{name}.{ext}"))
    plt.close(fig)
    print(os.path.join(out, name + ".{png,svg}"))


def order(report, key):
    ctx = report.get("context", {}).get("order", {}).get(key)
    seen = []
    for name in ctx or []:
        if name not in seen:
            seen.append(name)
    for e in report["episodes"]:
        name = e["scenario" if key == "scenarios" else "planner"]
        if name not in seen:
            seen.append(name)
    return seen


def summary_rows(report):
    return {(r["scenario"], r["planner"]): r for r in report["summary"]}


def repeats(report):
    """K: the most trials a pair ran (1 in reports from before repeats)."""
    return max((r.get("repeats", 1) for r in report["summary"]), default=1)


def interval_name(report):
    return ("pair-bootstrap 95% intervals" if repeats(report) > 1
            else "Wilson 95% intervals")


def sensitivity(report, out):
    """With repeats: per environment and planner, the share of pairs whose
    trials did not all end alike."""
    scenarios = order(report, "scenarios")
    planners = order(report, "planners")
    rows = summary_rows(report)
    fig, ax = plt.subplots(figsize=(3.5, 2.2))
    width = 0.8 / max(1, len(planners))
    for i, p in enumerate(planners):
        xs = [k + (i - (len(planners) - 1) / 2) * width
              for k, s in enumerate(scenarios) if (s, p) in rows]
        ys = [rows[(s, p)].get("sensitivity", 0.0) for s in scenarios if (s, p) in rows]
        ax.bar(xs, ys, width * 0.9, color=PALETTE[i % len(PALETTE)], label=p)
    ax.set_xticks(range(len(scenarios)))
    ax.set_xticklabels(scenarios)
    ax.set_ylim(0, 1.0)
    ax.set_ylabel("share of pairs")
    ax.set_xlabel("environment")
    ax.set_title(f"Pairs whose {repeats(report)} trials ended differently")
    ax.legend(ncol=min(len(planners), 3), loc="lower left", frameon=False,
              bbox_to_anchor=(0, 1.08))
    save(fig, out, "sensitivity")


def success_by_variant(report, out, planners, rows):
    """Many variants (an ablation, a sweep): one row each, pooled over the
    environments, with its interval; bars per environment would be a wall."""
    fig, ax = plt.subplots(figsize=(3.5, 0.5 + 0.2 * len(planners)))
    ys = list(range(len(planners)))[::-1]
    n = set()
    for y, p in zip(ys, planners):
        r = rows.get(("all", p)) or next(
            (v for (s, q), v in rows.items() if q == p), None)
        if r is None:
            continue
        n.add(r["n"])
        lo, hi = r["success_ci95"]
        ax.errorbar([r["success_rate"]], [y], xerr=[[r["success_rate"] - lo], [hi - r["success_rate"]]],
                    fmt="o", color=PALETTE[0], markersize=3, capsize=2, elinewidth=0.8)
        ax.annotate(f"{r['success_rate']:.2f}", (r["success_rate"], y), xytext=(0, 4),
                    textcoords="offset points", ha="center", fontsize=6)
    ax.set_yticks(ys)
    ax.set_yticklabels(planners)
    ax.set_xlim(-0.02, 1.05)
    ax.set_xlabel("success rate (all environments)")
    ax.grid(axis="x", linewidth=0.3, alpha=0.5)
    ax.set_title(f"Success rate, {interval_name(report)} (n = {'/'.join(map(str, sorted(n)))} per variant)")
    save(fig, out, "success_rate")


def success_rate(report, out):
    scenarios = [s for s in order(report, "scenarios")]
    planners = order(report, "planners")
    rows = summary_rows(report)
    if len(planners) > 4:
        success_by_variant(report, out, planners, rows)
        return
    fig, ax = plt.subplots(figsize=(3.5, 2.2))
    width = 0.8 / max(1, len(planners))
    for i, p in enumerate(planners):
        xs, ys, lo, hi = [], [], [], []
        for k, s in enumerate(scenarios):
            r = rows.get((s, p))
            if r is None:
                continue
            xs.append(k + (i - (len(planners) - 1) / 2) * width)
            ys.append(r["success_rate"])
            lo.append(r["success_rate"] - r["success_ci95"][0])
            hi.append(r["success_ci95"][1] - r["success_rate"])
        ax.bar(xs, ys, width * 0.9, color=PALETTE[i % len(PALETTE)], label=p)
        ax.errorbar(xs, ys, yerr=[lo, hi], fmt="none", ecolor="black",
                    elinewidth=0.7, capsize=1.5)
    ax.set_xticks(range(len(scenarios)))
    ax.set_xticklabels(scenarios)
    ax.set_ylim(0, 1.05)
    ax.set_ylabel("success rate")
    ax.set_xlabel("environment")
    # The bars are per environment: the "all" rows are not plotted.
    ns = sorted({r["n"] for r in report["summary"] if r["scenario"] in scenarios})
    n = "/".join(str(k) for k in ns) if ns else "0"
    ax.set_title(f"Success rate, {interval_name(report)} (n = {n} per bar)")
    ax.legend(ncol=len(planners), loc="lower left", frameon=False,
              bbox_to_anchor=(0, 1.08))
    save(fig, out, "success_rate")


def path_length(report, out, scenario):
    planners = order(report, "planners")
    by = {}
    for e in report["episodes"]:
        if e["scenario"] == scenario:
            by.setdefault(e["pair"], {})[e["planner"]] = e
    tasks = sorted(p for p, es in by.items()
                   if all(es.get(pl, {}).get("outcome") == "success" for pl in planners))
    if not tasks:
        print(f"no pair of {scenario} completed by every planner", file=sys.stderr)
        return
    fig, ax = plt.subplots(figsize=(3.5, 0.35 + 0.18 * len(tasks)))
    height = 0.8 / len(planners)
    for i, p in enumerate(planners):
        ys = [k + (i - (len(planners) - 1) / 2) * height for k in range(len(tasks))]
        ax.barh(ys, [by[t][p]["path_length_m"] for t in tasks], height * 0.9,
                color=PALETTE[i % len(PALETTE)], label=p)
    ax.scatter([by[t][planners[0]]["optimal_length_m"] for t in tasks], range(len(tasks)),
               marker="|", color="black", s=60, label="shortest path", zorder=3)
    ax.set_yticks(range(len(tasks)))
    ax.set_yticklabels([f"task {t}" for t in tasks])
    ax.invert_yaxis()
    ax.set_xlabel(metric_label(report, "path_length_m", "path length (m)"))
    ax.set_title(f"Path length per navigation task, {scenario} (pairs all completed)")
    ax.legend(loc="lower left", bbox_to_anchor=(0, 1.02 + 0.6 / len(tasks)),
              ncol=min(len(planners) + 1, 4), frameon=False)
    save(fig, out, f"path_length_{scenario}")


def compute_clock(report, wanted):
    """The episodes' key of the compute clock to plot, and its name: CPU
    time unless wall time is asked for or the report has no CPU times
    (reports of before they were recorded)."""
    has_cpu = any("compute_cpu_ms" in e for e in report["episodes"])
    if wanted == "cpu" and has_cpu:
        return "compute_cpu_ms", "thread CPU time"
    if wanted == "cpu":
        print("the report has no CPU times: plotting wall time", file=sys.stderr)
    return "compute_ms", "wall time"


def compute_time(report, out, wanted="cpu"):
    scenarios = order(report, "scenarios")
    planners = order(report, "planners")
    key, clock = compute_clock(report, wanted)
    fig, ax = plt.subplots(figsize=(3.5, 2.2))
    width = 0.8 / max(1, len(planners))
    for i, p in enumerate(planners):
        for k, s in enumerate(scenarios):
            means = sorted(e[key]["mean"] for e in report["episodes"]
                           if e["scenario"] == s and e["planner"] == p
                           and e["actions"] > 0 and key in e)
            if not means:
                continue
            q = lambda f: means[min(len(means) - 1, int(round(f * (len(means) - 1))))]
            x = k + (i - (len(planners) - 1) / 2) * width
            ax.vlines(x, q(0.05), q(0.95), color=PALETTE[i % len(PALETTE)], lw=1)
            ax.plot(x, q(0.5), "o", ms=3.5, color=PALETTE[i % len(PALETTE)],
                    label=p if k == 0 else None)
    ax.set_yscale("log")
    ax.set_xticks(range(len(scenarios)))
    ax.set_xticklabels(scenarios)
    ax.set_xlabel("environment")
    ax.set_ylabel("compute per action (ms)")
    cpu = report.get("context", {}).get("cpu", "")
    ax.set_title(f"Compute per action ({clock}): episode means,\n"
                 f"median and 5-95 % ({cpu[:40]})")
    ax.legend(ncol=min(len(planners), 4), frameon=False, loc="upper left",
              bbox_to_anchor=(0, -0.22))
    save(fig, out, "compute_time")


# The distributions' rows: the episodes' key, its axis label's fallback, and
# whether only episodes that reached the goal count (a time or a path of a
# failed episode says how it failed, not how well it went).
DISTRIBUTIONS = [("time_s", "time (s)", True),
                 ("path_length_m", "path length (m)", True),
                 ("min_clearance_m", "least clearance (m)", False)]


def distributions(report, out):
    """Box plots (median, quartiles, whiskers at 1.5 IQR, outliers) per
    environment and planner, one row per DISTRIBUTIONS entry; a box that
    has no episode is left out."""
    scenarios = order(report, "scenarios")
    planners = order(report, "planners")
    fig, axes = plt.subplots(len(DISTRIBUTIONS), 1, squeeze=False,
                             figsize=(max(3.5, 0.9 + 0.32 * len(scenarios) * len(planners)),
                                      1.7 * len(DISTRIBUTIONS)))
    width = 0.8 / max(1, len(planners))
    for row, (key, fallback, reached_only) in enumerate(DISTRIBUTIONS):
        ax = axes[row][0]
        for i, p in enumerate(planners):
            for k, s in enumerate(scenarios):
                values = [e[key] for e in report["episodes"]
                          if e["scenario"] == s and e["planner"] == p and key in e
                          and e[key] is not None and math.isfinite(e[key])
                          and (e["outcome"] == "success" or not reached_only)]
                if not values:
                    continue
                x = k + (i - (len(planners) - 1) / 2) * width
                box = ax.boxplot([values], positions=[x], widths=width * 0.8,
                                 patch_artist=True, manage_ticks=False,
                                 flierprops={"markersize": 2},
                                 medianprops={"color": "black", "lw": 0.8})
                box["boxes"][0].set_facecolor(PALETTE[i % len(PALETTE)])
        ax.set_xticks(range(len(scenarios)))
        ax.set_xticklabels(scenarios if row == len(DISTRIBUTIONS) - 1 else [])
        ax.set_xlim(-0.5, len(scenarios) - 0.5)
        label = metric_label(report, key, fallback)
        ax.set_ylabel(label + ("\n(reached)" if reached_only else ""))
    axes[-1][0].set_xlabel("environment")
    handles = [plt.Rectangle((0, 0), 1, 1, color=PALETTE[i % len(PALETTE)])
               for i in range(len(planners))]
    axes[0][0].legend(handles, planners, ncol=min(len(planners), 6),
                      frameon=False, loc="lower left", bbox_to_anchor=(0, 1.02))
    save(fig, out, "distributions")


def draw_obstacle(ax, obstacle, colour):
    """An obstacle from its drawing, whatever its kind: discs [x, y, r] and
    polygons filled in its colour."""
    for x, y, r in obstacle["draw"]["discs"]:
        ax.add_patch(Circle((x, y), r, color=colour, lw=0, zorder=1))
    for points in obstacle["draw"]["polygons"]:
        ax.add_patch(Polygon(points, color=colour, lw=0, zorder=1))


def trajectories(report, out, scenario):
    geometry = report.get("context", {}).get("scenarios", {}).get(scenario)
    if geometry is None:
        print(f"the report has no geometry of {scenario}", file=sys.stderr)
        return
    geometry = scenario_geometry(geometry)  # Typed, with its defaults.
    planners = order(report, "planners")
    episodes = [e for e in report["episodes"] if e["scenario"] == scenario]
    if not any("trajectory" in e for e in episodes):
        print(f"no trajectories of {scenario} (run with --trajectories)", file=sys.stderr)
        return
    sx, sy = geometry["arena"]
    fig, axes = plt.subplots(1, len(planners), figsize=(2.0 * len(planners), 2.2),
                             squeeze=False)
    fig.subplots_adjust(wspace=0.35)
    for i, p in enumerate(planners):
        ax = axes[0][i]
        ax.add_patch(plt.Rectangle((0, 0), sx, sy, color=class_colour(
            report, geometry["ground"], ground=True), zorder=0))
        for r in geometry["regions"]:
            ax.add_patch(Polygon(r["polygon"], color=class_colour(report, r["class"], ground=True),
                                 zorder=0.5))
        for o in geometry["obstacles"]:
            draw_obstacle(ax, o, class_colour(report, o["class"]))
        for e in episodes:
            if e["planner"] != p or "trajectory" not in e:
                continue
            xs = [t[1] for t in e["trajectory"]]
            ys = [t[2] for t in e["trajectory"]]
            ok = e["outcome"] == "success"
            ax.plot(xs, ys, color=PALETTE[i % len(PALETTE)] if ok else COLOURS["failed_track"],
                    lw=0.7, alpha=0.9 if ok else 0.7, zorder=2)
            if not ok:
                ax.plot(xs[-1], ys[-1], "x", color="black", ms=3, mew=0.8, zorder=3)
        for pair in geometry["pairs"]:
            ax.plot(*pair["start"][:2], "o", color=COLOURS["start"], ms=2, zorder=3)
            ax.plot(*pair["goal"], "s", color=COLOURS["goal"], ms=2, zorder=3)
        ax.set_xlim(0, sx)
        ax.set_ylim(0, sy)
        ax.set_aspect("equal")
        ax.set_xticks([0, sx / 2, sx])
        ax.set_yticks([0, sy / 2, sy])
        ax.set_xlabel("x (m)")
        if i == 0:
            ax.set_ylabel("y (m)")
        done = sum(1 for e in episodes if e["planner"] == p and e["outcome"] == "success")
        total = sum(1 for e in episodes if e["planner"] == p)
        ax.set_title(f"{p}: {done}/{total} reached")
    fig.suptitle(f"Trajectories on {scenario}: starts green, goals red, "
                 "failures grey ending in x", y=1.03)
    save(fig, out, f"trajectories_{scenario}")


def expand_trajectories(report):
    """Turns each episode's trajectory_d2 (docs/formats.md) into the list
    [[t, x, y, yaw, v, omega], ...] that older reports hold, so the plots
    read either; decoded by the reports' own C++ (povbench.report)."""
    for e in report.get("episodes", []):
        if "trajectory_d2" in e:
            e["trajectory"] = trajectory_samples(e)
            del e["trajectory_d2"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("report")
    parser.add_argument("--out", default=None, help="directory (default: beside the report)")
    parser.add_argument("--tasks", default="env3,env5",
                        help="environments for the path-length figures")
    parser.add_argument("--maps", default="env3,env5",
                        help="environments for the trajectory maps ('all': every one)")
    parser.add_argument("--compute", choices=("cpu", "wall"), default="cpu",
                        help="the compute figure's clock (default: the planner "
                             "call's thread CPU time)")
    args = parser.parse_args()
    with open(args.report) as f:
        report = json.load(f)
    if report.get("schema") != "povbench.report/1":
        sys.exit(f"{args.report}: schema: expected povbench.report/1")
    expand_trajectories(report)
    out = args.out or os.path.join(os.path.dirname(os.path.abspath(args.report)), "figures")
    os.makedirs(out, exist_ok=True)
    style()
    success_rate(report, out)
    if repeats(report) > 1:
        sensitivity(report, out)
    compute_time(report, out, args.compute)
    distributions(report, out)
    scenarios = order(report, "scenarios")
    for s in args.tasks.split(","):
        if s in scenarios:
            path_length(report, out, s)
    maps = scenarios if args.maps == "all" else args.maps.split(",")
    for s in maps:
        if s in scenarios:
            trajectories(report, out, s)


if __name__ == "__main__":
    main()
