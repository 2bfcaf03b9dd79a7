#!/usr/bin/python3
"""Diffs the plans and traces of two trussmorph binaries (before/after a change) on the bench's pairs.

    bench/diff_outputs.py OLD_TRUSSMORPH NEW_TRUSSMORPH [--sizes builtin,random,1k,10k] [--pairs NAME,...] [--robots 1,4,16,64]
                          [--policies sequential,window,critical-path] [-j 2] [--work DIR] [--reuse-old]

Pairs: the 15 built-in pairs Gi->Gj (i<j), 32 random polycube pairs (6..21 cubes, seeds 2k+1 ->
2k+2), and bench/pairs.cpp's box, tower and random pairs of ~1,000 and ~10,000 bars. Each binary
plans each pair (its own plan file); then simulates its plan with K in {1, 4, 16, 64} (--robots) robots under
each dispatch policy both binaries know (--policies; a binary from before #10 knows `window` as `parallel`
and has no `critical-path`), writing the trace and the JSON summary.

Verdict per case: "same" when the plan files, traces and summaries (less wall_time_s) are
byte-identical; "equal" when the bytes differ but placement, matching cost, plan cost and makespan
agree (the documented tie rule of docs/decisions.md "#9 graph layer"); "DIFFERENT" otherwise.
Every case's verdict is printed, then the counts. Exit status 1 when any case is DIFFERENT or a run fails, 0 otherwise. Needs nothing but python3.
"""
import argparse
import concurrent.futures
import json
import os
import re
import subprocess
import sys
import tempfile

ROBOTS = (1, 4, 16, 64)
# The policy names a binary from before #10 knew by another name.
OLD_NAMES = {"window": "parallel"}
# bench/pairs.cpp: per size class (box from, box to, tower height, random cubes).
SIZE_CLASSES = {"1k": ((8, 8, 2), (8, 4, 4), 80, 110), "10k": ((24, 16, 4), (16, 16, 6), 768, 1150)}


def run(cmd):
    done = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if done.returncode != 0:
        raise RuntimeError(f"{' '.join(cmd)}: exit {done.returncode}: {done.stderr.strip()[:300]}")
    return done.stdout


def generated_pairs(binary, sizes, work):
    """(name, source ref, target ref) per pair; generated structures are written under work/."""
    pairs = []
    if "builtin" in sizes:
        names = [f"G{i}" for i in range(1, 7)]
        pairs += [(f"{a}-{b}", a, b) for i, a in enumerate(names) for b in names[i + 1:]]

    def generate(name, *args):
        path = os.path.join(work, name + ".json")
        if not os.path.exists(path):
            run([binary, "generate", *args, "-o", path])
        return path

    if "random" in sizes:
        for k in range(32):
            cubes = 6 + k % 16
            a = generate(f"random-{cubes}-s{2 * k + 1}", "random", "--cubes", str(cubes), "--seed", str(2 * k + 1))
            b = generate(f"random-{cubes}-s{2 * k + 2}", "random", "--cubes", str(cubes), "--seed", str(2 * k + 2))
            pairs.append((f"random{k}", a, b))
    for size, (box_from, box_to, tower, cubes) in SIZE_CLASSES.items():
        if size not in sizes:
            continue
        box = lambda d: generate("box-" + "x".join(map(str, d)), "box", "x".join(map(str, d)))
        pairs.append((f"box-{size}", box(box_from), box(box_to)))
        pairs.append((f"tower-{size}", generate(f"tower-{tower}", "tower", str(tower)),
                      box((2, 2, tower // 4))))
        pairs.append((f"random-{size}", generate(f"random-{cubes}-s1", "random", "--cubes", str(cubes), "--seed", "1"),
                      generate(f"random-{cubes}-s2", "random", "--cubes", str(cubes), "--seed", "2")))
    return pairs


def read(path):
    with open(path, "rb") as f:
        return f.read()


def plan_key(path):
    plan = json.loads(read(path))
    s = plan["summary"]
    return (plan["placement"]["rotation_deg"], tuple(plan["placement"]["translation"]), s["matching_cost"], s["cost"])


def plan_case(binaries, work, name, source, target, reuse_old=False):
    """A refused pair (both binaries exit non-zero with the same message) is "same" and not simulated."""
    paths, refusals = [], []
    for tag, binary in binaries.items():
        path = os.path.join(work, f"{name}.{tag}.plan.json")
        if reuse_old and tag == "old" and os.path.exists(path):
            paths.append(path)
            refusals.append(None)
            continue
        done = subprocess.run([binary, "plan", source, target, "-o", path], stdout=subprocess.DEVNULL,
                              stderr=subprocess.PIPE, text=True)
        paths.append(path)
        refusals.append((done.returncode, done.stderr) if done.returncode != 0 else None)
    if refusals[0] or refusals[1]:
        if refusals[0] == refusals[1]:
            return "same", "", False
        return "DIFFERENT", f"plan exit/stderr old {refusals[0]} new {refusals[1]}", False
    if read(paths[0]) == read(paths[1]):
        return "same", "", True
    a, b = plan_key(paths[0]), plan_key(paths[1])
    if a == b:
        return "equal", "plans differ in bytes; placement, matching cost and plan cost agree", True
    return "DIFFERENT", f"(rotation, translation, matching cost, cost) old {a} new {b}", True


def known_policies(binary):
    """The dispatch policies `binary` knows, by today's names (its usage line's --policy a|b|c)."""
    usage = subprocess.run([binary, "simulate", "--help"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True).stdout
    found = re.search(r"--policy ([\w|-]+)\]", usage)
    if not found:
        raise RuntimeError(f"{binary} simulate --help: no --policy list in its usage line")
    renamed = {old: new for new, old in OLD_NAMES.items()}
    return {renamed.get(name, name): name for name in found.group(1).split("|")}


def simulate_case(binaries, work, name, robots, policy, names):
    outputs = []
    for tag, binary in binaries.items():
        plan = os.path.join(work, f"{name}.{tag}.plan.json")
        trace = os.path.join(work, f"{name}.{tag}.k{robots}.{policy}.csv")
        summary = json.loads(run([binary, "simulate", plan, "--robots", str(robots), "--policy", names[tag][policy],
                                  "--trace", trace, "--json"]))
        summary.pop("wall_time_s", None)
        outputs.append((read(trace), summary))
        os.remove(trace)
    (trace_a, sum_a), (trace_b, sum_b) = outputs
    if trace_a == trace_b and sum_a == sum_b:
        return "same", "", True
    if sum_a.get("status") == sum_b.get("status") and sum_a.get("makespan_s") == sum_b.get("makespan_s"):
        return "equal", "traces differ in bytes; status and makespan agree", True
    return "DIFFERENT", f"status/makespan old {sum_a.get('status')}/{sum_a.get('makespan_s')} " \
                        f"new {sum_b.get('status')}/{sum_b.get('makespan_s')}", True


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("old")
    parser.add_argument("new")
    parser.add_argument("--sizes", default="builtin,random,1k,10k", help="comma list of builtin, random, 1k, 10k")
    parser.add_argument("--pairs", help="comma list of pair names to keep (G1-G2, random0, box-10k, tower-1k...; default: all)")
    parser.add_argument("--robots", default=",".join(map(str, ROBOTS)),
                        help="comma list of robot counts to simulate (default: 1,4,16,64)")
    parser.add_argument("--policies", help="comma list of dispatch policies to simulate (default: every one both binaries know)")
    parser.add_argument("-j", "--jobs", type=int, default=2)
    parser.add_argument("--work", help="directory for the plans and structures (default: a temporary one)")
    parser.add_argument("--reuse-old", action="store_true",
                        help="reuse the OLD binary's plan files already in --work (from an earlier run with the same OLD)")
    args = parser.parse_args()
    sizes = set(args.sizes.split(","))
    unknown = sizes - {"builtin", "random", "1k", "10k"}
    if unknown:
        parser.error(f"--sizes: unknown {', '.join(sorted(unknown))}")
    binaries = {"old": os.path.abspath(args.old), "new": os.path.abspath(args.new)}
    work = args.work or tempfile.mkdtemp(prefix="trussmorph-diff-")
    os.makedirs(work, exist_ok=True)
    pairs = generated_pairs(binaries["old"], sizes, work)
    if args.pairs:
        keep = set(args.pairs.split(","))
        unknown = keep - {name for name, _, _ in pairs}
        if unknown:
            parser.error(f"--pairs: no pair {', '.join(sorted(unknown))} in --sizes {args.sizes}")
        pairs = [p for p in pairs if p[0] in keep]

    robots = [int(k) for k in args.robots.split(",")]
    names = {tag: known_policies(binary) for tag, binary in binaries.items()}
    common = [policy for policy in names["new"] if policy in names["old"]]
    policies = args.policies.split(",") if args.policies else common
    unknown = set(policies) - set(common)
    if unknown:
        parser.error(f"--policies: {', '.join(sorted(unknown))} not known to both binaries (both know {', '.join(common)})")
    counts = {"same": 0, "equal": 0, "DIFFERENT": 0, "failed": 0}

    def report(label, future):
        try:
            verdict, detail, planned = future.result()
        except RuntimeError as e:
            verdict, detail, planned = "failed", str(e), False
        counts[verdict] += 1
        print(f"{verdict:9} {label}  {detail}".rstrip(), flush=True)
        return planned

    with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
        plans = {name: pool.submit(plan_case, binaries, work, name, s, t, args.reuse_old) for name, s, t in pairs}
        planned = []
        for name, future in plans.items():
            if report(f"plan {name}", future):
                planned.append(name)
        sims = [(f"simulate {name} K={k} {policy}", pool.submit(simulate_case, binaries, work, name, k, policy, names))
                for name in planned for k in robots for policy in policies]
        for label, future in sims:
            report(label, future)
    total = sum(counts.values())
    print(f"{total} cases over {len(pairs)} pairs: {counts['same']} byte-identical, {counts['equal']} equal "
          f"(documented tie rule), {counts['DIFFERENT']} different, {counts['failed']} failed")
    return 1 if counts["DIFFERENT"] or counts["failed"] else 0


if __name__ == "__main__":
    sys.exit(main())
