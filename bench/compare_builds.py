#!/usr/bin/python3
"""Times two builds of trussmorph side by side, in one run: before and after a change.

    bench/compare_builds.py OLD_BUILD NEW_BUILD [--runs 5] [--warmup 1] [--parts builtin,1k,10k,simulate,mechanics,engine] [--out DIR]

OLD_BUILD and NEW_BUILD are Release build directories (each with experiments/trussmorph and
bench/trussmorph-bench). Every case runs --warmup times per build uncounted, then --runs times per build
in turn (old, new, old, new, ...), so drift in the machine's speed hits both alike. A case's figure
is the CPU seconds (user + system, from wait4) of its whole processes; the ratio new/old is taken
run by run and its median [min, max] printed. The engine case instead reads the engine part of
each build's own trussmorph-bench (CPU ns per event for a hold on queues of 10 .. 100,000 events).

Cases (the pairs of bench/pairs.cpp):
  builtin   `plan Gi Gj` for the 15 built-in pairs, one figure for all 15
  1k, 10k   `plan` of the box, tower and random pairs of ~1,000 and ~10,000 bars
  simulate  `simulate --robots 64 --policy window` (`parallel` in builds before #10) of the 10k box pair's plan (each build's own)
  mechanics `analyse box:24x16x4` (frame), and `check --structural` (frame) of one plan file of
            box:8x8x2 -> box:8x4x4 made by the new build, so both builds solve the same steps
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

from diff_outputs import generated_pairs, known_policies

PARTS = ("builtin", "1k", "10k", "simulate", "mechanics", "engine")


def cpu_run(commands):
    """Runs the commands one after the other; returns (CPU seconds, largest peak RSS in MiB)."""
    cpu, peak = 0.0, 0.0
    for cmd in commands:
        child = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        err = child.stderr.read()
        _, status, usage = os.wait4(child.pid, 0)
        child.returncode = os.waitstatus_to_exitcode(status)
        # check --structural exits 1 when a step is unsound: its answer, not a failure.
        answered = child.returncode == 1 and "--structural" in cmd and cmd[1] == "check"
        if child.returncode != 0 and not answered:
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


def plan_cases(binary, parts, work):
    """(part, label, [(source, target)]) for the plan cases, on diff_outputs.py's pairs; the 10k box
    pair is also listed (part None) when only its simulation is asked for."""
    sizes = [p for p in ("builtin", "1k", "10k") if p in parts or (p == "10k" and "simulate" in parts)]
    pairs = generated_pairs(binary, sizes, work)
    cases = []
    builtin = [(a, b) for name, a, b in pairs if name.startswith("G")]
    if builtin:
        cases.append(("builtin", "15 built-in pairs", builtin))
    for name, a, b in pairs:
        if name.startswith("G"):
            continue
        kind, size = name.split("-")
        if size in parts or name == "box-10k":
            cases.append((size if size in parts else None, f"{size} {kind}", [(a, b)]))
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
                sim = {who: [[binary[who], "simulate", plans[who], "--robots", "64", "--policy", known_policies(binary[who])["window"]]]
                       for who in builds}
                cases.append(("10k box, K = 64", "simulate", sim))
        if "mechanics" in parts:
            cases.append(("box:24x16x4, frame", "analyse", {who: [[binary[who], "analyse", "box:24x16x4"]] for who in builds}))
            plan = os.path.join(work, "plan-mechanics.json")
            subprocess.run([binary["new"], "plan", "box:8x8x2", "box:8x4x4", "-o", plan], check=True, stdout=subprocess.DEVNULL)
            steps = os.path.join(work, "steps.csv")
            cases.append(("box:8x8x2 -> box:8x4x4, frame", "check --structural",
                          {who: [[binary[who], "check", plan, "--structural", "--steps", steps]] for who in builds}))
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
