#!/usr/bin/python3
"""Log-log plots of the planner benchmark: match() time and peak RSS against source bars.

    /usr/bin/python3 bench/plot_scaling.py bench-out/planner.csv -o docs/planner-scaling.png
"""
import argparse
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend is chosen)


def read_series(path):
    """(family, matcher) -> sorted [(bars, match CPU seconds median, min, max, peak MiB)]."""
    series = {}
    with open(path, newline="") as f:
        for row in csv.DictReader(f):
            if row["case"].startswith("builtin") or not row["match_cpu_s_median"]:
                continue
            bars = int(row["bars"].split("->")[0])
            point = (bars, float(row["match_cpu_s_median"]), float(row["match_cpu_s_min"]),
                     float(row["match_cpu_s_max"]), float(row["peak_rss_mib"]))
            series.setdefault((row["case"].rsplit("-", 1)[0], row["matcher"]), []).append(point)
    return {key: sorted(points) for key, points in series.items()}


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("csv", help="planner.csv written by trussmorph-bench")
    parser.add_argument("-o", "--output", default="planner-scaling.png")
    args = parser.parse_args()
    series = read_series(args.csv)
    if not series:
        sys.exit(f"{args.csv}: no measured generated cases")
    fig, (time_ax, memory_ax) = plt.subplots(1, 2, figsize=(11, 4.5))
    for (family, matcher), points in sorted(series.items()):
        bars = [p[0] for p in points]
        style = "-" if matcher == "pruned" else "--"
        time_ax.errorbar(bars, [p[1] for p in points],
                         yerr=[[p[1] - p[2] for p in points], [p[3] - p[1] for p in points]],
                         fmt=style + "o", capsize=3, label=f"{family}, {matcher}")
        memory_ax.plot(bars, [p[4] for p in points], style + "o", label=f"{family}, {matcher}")
    for ax, label in ((time_ax, "match() CPU time [s], median [min, max]"), (memory_ax, "peak RSS of the child [MiB]")):
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("source bars")
        ax.set_ylabel(label)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.output, dpi=120)
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
