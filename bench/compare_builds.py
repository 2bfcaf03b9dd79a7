#!/usr/bin/python3
"""Times two builds of trussmorph side by side, in one run: before and after a change.

    bench/compare_builds.py OLD_BUILD NEW_BUILD [--runs 5] [--warmup 1] [--parts builtin,1k,10k,simulate,engine] [--out DIR]

OLD_BUILD and NEW_BUILD are Release build directories (each with experiments/trussmorph and
bench/trussmorph-bench). Every case runs --warmup times per build uncounted, then --runs times per build
in turn (old, new, old, new, ...), so drift in the machine's speed hits both alike. A case's figure
is the CPU seconds (user + system, from wait4) of its whole processes; the ratio new/old is taken
run by run and its median [min, max] printed. The engine case instead reads the engine part of
each build's own trussmorph-bench (CPU ns per event for a hold on queues of 10 .. 100,000 events).

Cases (the pairs of bench/pairs.cpp):
  builtin   `plan Gi Gj` for the 15 built-in pairs, one figure for all 15
  1k, 10k   `plan` of the box, tower and random pairs of ~1,000 and ~10,000 bars
  simulate  `simulate --robots 64 --policy parallel` of the 10k box pair's plan (each build's own)
  engine    trussmorph-bench --parts engine

Writes DIR/compare.csv (one row per case and run) and prints a Markdown table. Needs only python3.
"""
import argparse
import csv
import os
import statistics
import subprocess
import sys
import tempfile

PARTS = ("builtin", "1k", "10k", "simulate", "engine")
# bench/pairs.cpp: per size class (box from, box to, tower height, random cubes).
SIZE_CLASSES = {"1k": ((8, 8, 2), (8, 4, 4), 80, 110), "10k": ((24, 16, 4), (16, 16, 6), 768, 1150)}


def cpu_run(commands):
    """Runs the commands one after the other; returns (CPU seconds, largest peak RSS in MiB)."""
    cpu, peak = 0.0, 0.0
    for cmd in commands:
        child = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        err = child.stderr.read()
        _, status, usage = os.wait4(child.pid, 0)
        child.returncode = os.waitstatus_to_exitcode(status)
        if child.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd)}: exit {child.returncode}: {err.decode(errors='replace')[:300]}")
        cpu += usage.ru_utime + usage.ru_stime
        peak = max(peak, usage.ru_maxrss / 1024.0)
    return cpu, peak


def engine_run(bench, out):
    """The engine part of one build's bench: {pending: CPU ns per event} from its engine.csv."""
    subprocess.run([bench, "--parts", "engine", "--out", out], check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "engine.csv"), newline="") as f:
        return {row["pending"]: float(row["cpu_ns_per_event_median"]) for row in csv.DictReader(f)}


def spread(values):
    return f"{statistics.median(values):.3g} [{min(values):.3g}, {max(values):.3g}]"


def generated(binary, work, name, *args):
    path = os.path.join(work, name + ".json")
    if not os.path.exists(path):
        subprocess.run([binary, "generate", *args, "-o", path], check=True, stdout=subprocess.DEVNULL)
    return path


def plan_cases(binary, parts, work):
    """(part, label, [(source, target)]) for the plan cases; structures made by `binary`."""
    cases = []
    if "builtin" in parts:
        names = [f"G{i}" for i in range(1, 7)]
        cases.append(("builtin", "15 built-in pairs", [(a, b) for i, a in enumerate(names) for b in names[i + 1:]]))
    for size, (box_from, box_to, tower, cubes) in SIZE_CLASSES.items():
        if size not in parts and not (size == "10k" and "simulate" in parts):
            continue
        box = lambda d: generated(binary, work, "box-" + "x".join(map(str, d)), "box", "x".join(map(str, d)))
        pairs = {
            "box": (box(box_from), box(box_to)),
            "tower": (generated(binary, work, f"tower-{tower}", "tower", str(tower)), box((2, 2, tower // 4))),
            "random": (generated(binary, work, f"random-{cubes}-s1", "random", "--cubes", str(cubes), "--seed", "1"),
                       generated(binary, work, f"random-{cubes}-s2", "random", "--cubes", str(cubes), "--seed", "2")),
        }
        if size in parts:
            cases += [(size, f"{size} {kind}", [pair]) for kind, pair in pairs.items()]
        else:
            cases.append((None, "10k box", [pairs["box"]]))
    return cases


def summary_line(rows, case):
    """The Markdown table row of one case."""
    old = [r for r in rows if r["case"] == case and r["build"] == "old"]
    new = [r for r in rows if r["case"] == case and r["build"] == "new"]
    ratios = [n["cpu_s"] / o["cpu_s"] for o, n in zip(old, new)]
    peaks = ""
    if old[0]["peak_mib"] != "":
        peaks = f"{max(r['peak_mib'] for r in old):.1f} / {max(r['peak_mib'] for r in new):.1f}"
    return (f"| {case} | {spread([r['cpu_s'] for r in old])} | {spread([r['cpu_s'] for r in new])} | "
            f"{spread(ratios)} | {peaks} |")


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("old_build")
    parser.add_argument("new_build")
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--warmup", type=int, default=1, help="uncounted runs per build first (default 1)")
    parser.add_argument("--parts", default=",".join(PARTS))
    parser.add_argument("--out", default="compare-out")
    args = parser.parse_args()
    parts = args.parts.split(",")
    unknown = [p for p in parts if p not in PARTS]
    if unknown or args.runs < 1 or args.warmup < 0:
        parser.error(f"unknown part {unknown[0]!r}" if unknown else "--runs must be at least 1, --warmup at least 0")
    builds = {name: os.path.abspath(path) for name, path in (("old", args.old_build), ("new", args.new_build))}
    binary = {name: os.path.join(path, "experiments", "trussmorph") for name, path in builds.items()}
    bench = {name: os.path.join(path, "bench", "trussmorph-bench") for name, path in builds.items()}
    os.makedirs(args.out, exist_ok=True)
    rows = []
    with tempfile.TemporaryDirectory() as work:
        cases = []
        for part, label, pairs in plan_cases(binary["new"], parts, work):
            plan = lambda who, a, b: [binary[who], "plan", a, b, "-o", os.path.join(work, f"plan-{who}.json")]
            if part is not None:
                cases.append((label, "plan", {who: [plan(who, a, b) for a, b in pairs] for who in builds}))
            if label == "10k box" and "simulate" in parts:
                plans = {}
                for who in builds:
                    plans[who] = os.path.join(work, f"plan-10k-box-{who}.json")
                    (a, b), = pairs
                    subprocess.run([binary[who], "plan", a, b, "-o", plans[who]], check=True, stdout=subprocess.DEVNULL)
                sim = {who: [[binary[who], "simulate", plans[who], "--robots", "64", "--policy", "parallel"]]
                       for who in builds}
                cases.append(("10k box, K = 64", "simulate", sim))
        for label, kind, commands in cases:
            print(f"{label} ({kind}) ...", file=sys.stderr, flush=True)
            for _ in range(args.warmup):
                for who in builds:
                    cpu_run(commands[who])
            for run in range(args.runs):
                for who in builds:
                    cpu, peak = cpu_run(commands[who])
                    rows.append({"case": f"{label} ({kind})", "run": run, "build": who, "cpu_s": cpu, "peak_mib": peak})
            print(summary_line(rows, f"{label} ({kind})"), file=sys.stderr, flush=True)
        if "engine" in parts:
            print("engine hold ...", file=sys.stderr, flush=True)
            for run in range(-args.warmup, args.runs):
                for who in builds:
                    figures = engine_run(bench[who], os.path.join(work, f"engine-{who}"))
                    if run < 0:
                        continue
                    for pending, ns in figures.items():
                        rows.append({"case": f"engine hold, {pending} pending (CPU ns/event)", "run": run,
                                     "build": who, "cpu_s": ns, "peak_mib": ""})
    with open(os.path.join(args.out, "compare.csv"), "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=["case", "run", "build", "cpu_s", "peak_mib"])
        writer.writeheader()
        writer.writerows(rows)
    print(f"old: {builds['old']}\nnew: {builds['new']}\n{args.runs} runs per build, in turn, after "
          f"{args.warmup} uncounted; CPU seconds (engine: CPU ns per event), median [min, max]\n")
    print("| case | old | new | new/old per run, median [min, max] | peak MiB old / new |")
    print("| --- | --- | --- | --- | --- |")
    for case in dict.fromkeys(r["case"] for r in rows):
        print(summary_line(rows, case))

if __name__ == "__main__":
    main()
