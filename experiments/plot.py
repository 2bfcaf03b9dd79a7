#!/usr/bin/python3
"""Plots from a trussmorph runs.csv: makespan vs robots, speedup T(1)/T(K); Gantt chart from a trace.

    /usr/bin/python3 experiments/plot.py results/runs.csv --out results/plots
    /usr/bin/python3 experiments/plot.py results/runs.csv --trace traces/run-000003.csv --out plots

Writes makespan_vs_robots, speedup (and gantt with --trace) as PNG and SVG, each to a temporary
name renamed into place. Needs Debian's python3-matplotlib and python3-pandas (Agg backend).
"""

import argparse
import os
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.patches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import matplotlib.ticker  # noqa: E402
import pandas as pd  # noqa: E402

UMASK = os.umask(0)
os.umask(UMASK)

ACTION_COLOURS = {
    "start": "#bbbbbb", "rotate": "#1f77b4", "step": "#aec7e8", "grip": "#ff7f0e", "release": "#ffbb78",
    "translate": "#2ca02c", "detach": "#d62728", "attach": "#9467bd", "store": "#8c564b",
    "retrieve": "#e377c2", "wait": "#f0f0f0",
}


def save(fig, out_dir, stem, formats):
    """Saves `fig` as out_dir/stem.FORMAT for each format, atomically (temporary file, rename)."""
    written = []
    for fmt in formats:
        path = os.path.join(out_dir, f"{stem}.{fmt}")
        handle, temporary = tempfile.mkstemp(prefix=f".{stem}.", suffix=f".{fmt}", dir=out_dir)
        try:
            with os.fdopen(handle, "wb") as stream:
                fig.savefig(stream, format=fmt, dpi=120, bbox_inches="tight")
            os.chmod(temporary, 0o666 & ~UMASK)
            os.replace(temporary, path)
        except BaseException:
            os.unlink(temporary)
            raise
        written.append(path)
    plt.close(fig)
    return written


def completed(runs):
    ok = runs[runs["status"] == "ok"].copy()
    if ok.empty:
        sys.exit("plot.py: no run with status ok in the runs CSV: nothing to plot")
    return ok


def plot_makespan(runs, group, out_dir, formats):
    """Mean makespan over replicates vs robots, min-max band; one panel per policy (or pair)."""
    panel_key = "policy" if group == "pair" else "pair"
    panels = sorted(runs[panel_key].unique())
    fig, axes = plt.subplots(1, len(panels), figsize=(6 * len(panels), 4.5), squeeze=False, sharey=True)
    for ax, panel in zip(axes[0], panels):
        ax.set_prop_cycle(color=plt.get_cmap("tab20").colors)
        subset = runs[runs[panel_key] == panel]
        for name, lines in subset.groupby(group, sort=True):
            stats = lines.groupby("robots")["makespan_s"].agg(["mean", "min", "max"]).sort_index()
            ax.plot(stats.index, stats["mean"], marker="o", label=str(name))
            ax.fill_between(stats.index, stats["min"], stats["max"], alpha=0.2)
        ax.set_title(f"{panel_key} {panel}")
        ax.set_xlabel("robots K")
        ax.set_xscale("log", base=2)
        ax.set_xticks(sorted(runs["robots"].unique()))
        ax.get_xaxis().set_major_formatter(matplotlib.ticker.ScalarFormatter())
        ax.grid(True, alpha=0.3)
    axes[0][0].set_ylabel("makespan (s), mean and min-max over seeds")
    axes[0][-1].legend(title=group, fontsize="small", loc="upper left", bbox_to_anchor=(1.02, 1))
    fig.suptitle("Makespan vs number of robots")
    return save(fig, out_dir, "makespan_vs_robots", formats)


def plot_speedup(runs, out_dir, formats):
    """T(1)/T(K) per pair (thin) and mean over pairs (bold), per policy; ideal linear speedup dashed."""
    mean = runs.groupby(["policy", "pair", "timing", "robots"])["makespan_s"].mean().reset_index()
    base = mean[mean["robots"] == 1].set_index(["policy", "pair", "timing"])["makespan_s"]
    mean = mean.join(base.rename("t1"), on=["policy", "pair", "timing"]).dropna(subset=["t1"])
    mean["speedup"] = mean["t1"] / mean["makespan_s"]
    fig, ax = plt.subplots(figsize=(6.5, 4.5))
    robots = sorted(runs["robots"].unique())
    for index, (policy, lines) in enumerate(mean.groupby("policy", sort=True)):
        colour = f"C{index}"
        for _, pair in lines.groupby(["pair", "timing"]):
            pair = pair.sort_values("robots")
            ax.plot(pair["robots"], pair["speedup"], color=colour, alpha=0.25, linewidth=0.8)
        overall = lines.groupby("robots")["speedup"].mean()
        ax.plot(overall.index, overall.values, color=colour, marker="o", linewidth=2.5, label=f"{policy} (mean)")
    ax.plot(robots, robots, "k--", linewidth=1, label="ideal T(1)/T(K) = K")
    ax.set_xscale("log", base=2)
    ax.set_xticks(robots)
    ax.get_xaxis().set_major_formatter(matplotlib.ticker.ScalarFormatter())
    ax.set_xlabel("robots K")
    ax.set_ylabel("speedup T(1)/T(K) (makespan ratio, 1)")
    ax.set_title("Speedup over one robot")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize="small")
    return save(fig, out_dir, "speedup", formats)


def plot_gantt(trace_path, out_dir, formats):
    """Robot activity over time from a simulator trace CSV, coloured by action."""
    trace = pd.read_csv(trace_path)
    fig, ax = plt.subplots(figsize=(10, 0.6 * trace["robot"].nunique() + 1.5))
    for action, rows in trace.groupby("action"):
        spans = list(zip(rows["t_start_s"], rows["t_end_s"] - rows["t_start_s"]))
        for robot, span in zip(rows["robot"], spans):
            ax.broken_barh([span], (robot - 0.4, 0.8), color=ACTION_COLOURS.get(action, "#333333"))
    handles = [matplotlib.patches.Patch(color=ACTION_COLOURS.get(a, "#333333"), label=a)
               for a in sorted(trace["action"].unique())]
    ax.legend(handles=handles, fontsize="small", loc="upper left", bbox_to_anchor=(1.01, 1))
    ax.set_yticks(sorted(trace["robot"].unique()))
    ax.set_yticklabels([f"robot {r}" for r in sorted(trace["robot"].unique())])
    ax.invert_yaxis()
    ax.set_xlabel("time (s)")
    ax.set_ylabel("robot")
    ax.set_title(f"Robot activity: {os.path.basename(trace_path)}")
    ax.grid(True, axis="x", alpha=0.3)
    return save(fig, out_dir, "gantt", formats)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("runs", help="runs.csv written by trussmorph sweep, demo or merge")
    parser.add_argument("--out", default=None, help="output directory (default: plots/ beside the runs CSV)")
    parser.add_argument("--trace", help="a trace CSV (sweep --traces DIR) for the Gantt chart")
    parser.add_argument("--group", choices=["pair", "policy"], default="pair",
                        help="one line per pair (panels by policy) or per policy (panels by pair)")
    parser.add_argument("--formats", default="png,svg", help="comma-separated: png, svg, pdf")
    args = parser.parse_args()
    out_dir = args.out or os.path.join(os.path.dirname(os.path.abspath(args.runs)), "plots")
    os.makedirs(out_dir, exist_ok=True)
    formats = [f for f in args.formats.split(",") if f]
    runs = completed(pd.read_csv(args.runs, keep_default_na=False, na_values=[""]))
    written = plot_makespan(runs, args.group, out_dir, formats) + plot_speedup(runs, out_dir, formats)
    if args.trace:
        written += plot_gantt(args.trace, out_dir, formats)
    for path in written:
        print(path)


if __name__ == "__main__":
    main()
