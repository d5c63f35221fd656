"""A report analysed with pandas: success rate and median time per planner
and scenario as a table, and a plot of path length against the optimal one.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/analyse_report.py \\
        reports/paper.json --plot /tmp/paper-paths.png
"""

import argparse

import povbench


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("report")
    parser.add_argument("--plot", help="PNG of path length vs optimal length")
    args = parser.parse_args()

    report = povbench.load_report(args.report)
    episodes = report.episodes_frame()
    episodes["success"] = episodes["outcome"] == "success"
    table = (episodes.groupby(["scenario", "planner"], sort=False)
             .agg(episodes=("pair", "size"),
                  success_rate=("success", "mean"),
                  median_time_s=("time_s", "median"),
                  compute_p50_ms=("compute_ms.p50", "median"))
             .round(3))
    print(table.to_string())
    print()
    outcomes = episodes.pivot_table(index="planner", columns="outcome",
                                    values="pair", aggfunc="size",
                                    fill_value=0)
    print(outcomes.to_string())

    if args.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        done = episodes[episodes["success"]]
        fig, ax = plt.subplots(figsize=(6, 5))
        for planner, rows in done.groupby("planner", sort=False):
            ax.scatter(rows["optimal_length_m"], rows["path_length_m"], s=12,
                       label=planner)
        top = done[["optimal_length_m", "path_length_m"]].max().max()
        ax.plot([0, top], [0, top], color="grey", lw=0.8, ls="--")
        ax.set_xlabel("optimal length (m)")
        ax.set_ylabel("path length driven (m)")
        ax.set_title("Successful episodes")
        ax.legend()
        fig.tight_layout()
        fig.savefig(args.plot, dpi=120)
        print(f"\nwrote {args.plot}")


if __name__ == "__main__":
    main()
