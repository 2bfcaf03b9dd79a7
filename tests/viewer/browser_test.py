#!/usr/bin/python3
"""Browser tests of the replay page (`trussmorph view`), run from CTest with headless Chromium.

Each case writes its inputs with the trussmorph binary, writes the page, opens it from file:// in
headless Chromium (no network: every host name resolves to nothing) and checks what the page wrote
into <pre id="selftest"> (?selftest) or the screenshot it gave, against this file's own replay of
the trace or plan (it shares no code with the page).

  browser_test.py --trussmorph BIN --chromium chromium --work DIR CASE
  CASE: builtin-trace | random-trace | plan-mode | screenshots
"""
import argparse
import csv
import html
import json
import os
import random
import re
import struct
import subprocess
import sys
import tempfile
import time
import zlib

CHROMIUM_FLAGS = [
    "--headless", "--no-sandbox", "--use-gl=swiftshader", "--enable-unsafe-swiftshader", "--disable-gpu",
    "--disable-quic", "--no-first-run", "--disable-background-networking", "--disable-component-update",
    "--disable-sync", "--host-resolver-rules=MAP * ~NOTFOUND", "--enable-logging=stderr", "--v=0",
]
# Chromium's own note when it reads a software-drawn WebGL canvas back for headless compositing;
# a message of the GPU driver, not of the page.
DRIVER_NOTE = re.compile(r'"\[\.WebGL-0x[0-9a-f]+\]GL Driver Message \(OpenGL, Performance, GL_CLOSE_PATH_NV, High\): '
                         r'GPU stall due to ReadPixels"')
LOAD_LIMIT_MS = 5000  # the 1k-bar trace (random 100-cube pair, K = 4) must be ready within this
SAMPLES = 24          # sampled times per trace (>= 20), half at event boundaries


class Failure(Exception):
    pass


def check(condition, what):
    if not condition:
        raise Failure(what)


def run(args, **kw):
    done = subprocess.run(args, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, **kw)
    if done.returncode != 0:
        raise Failure("%s exited %d: %s" % (" ".join(args), done.returncode, done.stderr.strip()[-2000:]))
    return done.stdout


class Chromium:
    def __init__(self, binary):
        self.binary = binary

    def _run(self, extra, url, timeout=120):
        env = dict(os.environ, DBUS_SESSION_BUS_ADDRESS="disabled:")
        with tempfile.TemporaryDirectory() as profile:
            started = time.monotonic()
            done = subprocess.run([self.binary] + CHROMIUM_FLAGS + ["--user-data-dir=" + profile] + extra + [url],
                                  stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, timeout=timeout, env=env)
            wall = time.monotonic() - started
        check(done.returncode == 0, "chromium exited %d: %s" % (done.returncode, done.stderr[-2000:]))
        console = [line for line in done.stderr.splitlines() if ":CONSOLE" in line and not DRIVER_NOTE.search(line)]
        check(not console, "console messages from the page:\n" + "\n".join(console))
        return done.stdout, wall

    def selftest(self, page, times):
        url = "file://" + os.path.abspath(page) + "?selftest&times=" + ",".join(repr(t) for t in times)
        dom, wall = self._run(["--dump-dom"], url)
        found = re.search(r'<pre id="selftest"[^>]*>(.*?)</pre>', dom, re.S)
        check(found and found.group(1).strip(), "the page wrote no self-test (did its script fail?)")
        report = json.loads(html.unescape(found.group(1)))
        check(report["errors"] == [], "errors on the page: %s" % report["errors"])
        bad = [r for r in report["resources"] if not (r.startswith("file:") or r.startswith("data:"))]
        check(not bad, "the page requested resources other than file: and data: ones: %s" % bad)
        check(report["webgl"], "the page could not create a WebGL renderer")
        check(report["frames"] > 0, "the page drew no frame")
        return report, wall

    def screenshot(self, page, query, png):
        url = "file://" + os.path.abspath(page) + "?" + query
        self._run(["--screenshot=" + png, "--window-size=1280,800", "--virtual-time-budget=3000"], url)
        check(os.path.exists(png), "chromium wrote no screenshot to " + png)


# ------------------------------------------------------------------ the independent replays
def node(text_fields):
    return tuple(int(v) for v in text_fields)


def bar_name(p, q):
    lo, hi = min(p, q), max(p, q)
    return "%d,%d,%d-%d,%d,%d" % (lo + hi)


def read_trace(path):
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        rows = []
        for r in reader:
            a = node([r["ax"], r["ay"], r["az"]]) if r["ax"] != "" else None
            b = node([r["bx"], r["by"], r["bz"]]) if r["bx"] != "" else None
            rows.append({"robot": int(r["robot"]), "action": r["action"], "start": float(r["t_start_s"]),
                         "end": float(r["t_end_s"]), "element": int(r["element"]) if r["element"] != "" else None,
                         "a": a, "b": b, "bar": bar_name(a, b) if a and b else None})
    return rows


def plan_source_bars(plan):
    return [bar_name(tuple(p), tuple(q)) for p, q in plan["source"]["bars"]]


class TraceReplay:
    """The state after every row beginning and end at or before t (the trace format's rules:
    a robot grips a bar from the start of its grip or start to the end of its release; a detached
    element leaves at the end of the detach, an attached one joins at the end of the attach)."""

    def __init__(self, plan, rows):
        self.rows = rows
        self.source = plan_source_bars(plan)
        self.robots = 1 + max(r["robot"] for r in rows)
        self.events = []  # (time, phase, row): phase 0 end, 1 instant, 2 begin
        for i, r in enumerate(rows):
            if r["end"] > r["start"]:
                self.events += [(r["start"], 2, i), (r["end"], 0, i)]
            else:
                self.events.append((r["start"], 1, i))
        self.events.sort()

    def state(self, t):
        present = set(self.source)
        stored = 0
        done = 0
        robots = [{"on": False, "node": None, "grips": [], "carrying": None} for _ in range(self.robots)]
        for time_, phase, i in self.events:
            if time_ > t:
                break
            r = self.rows[i]
            s = robots[r["robot"]]
            act = r["action"]
            if phase != 0:  # begins
                if act == "start" and r["bar"]:
                    s.update(on=True, node=r["a"], grips=[r["bar"]])
                elif act == "grip":
                    if not s["on"]:
                        s.update(on=True, node=r["a"])
                    s["grips"].append(r["bar"])
            if phase != 2:  # ends
                if act == "release":
                    s["grips"].remove(r["bar"])
                    if not s["grips"]:
                        s.update(on=False, node=None)
                elif act == "translate":
                    s["node"] = r["b"]
                elif act == "detach":
                    present.remove(r["bar"])
                    if r["bar"] in s["grips"]:
                        s["grips"].remove(r["bar"])
                    s["carrying"] = r["element"]
                elif act == "attach":
                    present.add(r["bar"])
                    s["carrying"] = None
                    done += 1
                elif act == "store":
                    stored += 1
                    s["carrying"] = None
                    done += 1
                elif act == "retrieve":
                    stored -= 1
                    s["carrying"] = r["element"]
        out = []
        for k, s in enumerate(robots):
            out.append({"id": k, "node": "%d,%d,%d" % s["node"] if s["on"] else None,
                        "bar": s["grips"][-1] if s["on"] and s["grips"] else None,
                        "grips": sorted(s["grips"]), "carrying": s["carrying"]})
        return {"present_bars": len(present), "stored": stored, "moves_done": done, "robots": out}

    def sample_times(self, count, seed):
        rng = random.Random(seed)
        makespan = max(r["end"] for r in self.rows)
        boundaries = sorted({e[0] for e in self.events})
        times = sorted(rng.uniform(0, makespan) for _ in range(count - count // 2))
        times += rng.sample(boundaries, min(count // 2, len(boundaries)))
        return sorted(times)


def compare_states(replay, report, times, label):
    check(len(report["states"]) == len(times), "%s: %d states for %d times" % (label, len(report["states"]), len(times)))
    for t, page in zip(times, report["states"]):
        mine = replay.state(t)
        for key in ("present_bars", "stored", "moves_done", "robots"):
            check(page[key] == mine[key], "%s: at t = %r, %s: the page says %s, the trace says %s" %
                  (label, t, key, json.dumps(page[key])[:600], json.dumps(mine[key])[:600]))


# ------------------------------------------------------------------ PNG
def png_pixels(path):
    """(width, height, rows of RGB tuples) of an 8-bit RGB or RGBA, non-interlaced PNG."""
    with open(path, "rb") as f:
        data = f.read()
    check(data[:8] == b"\x89PNG\r\n\x1a\n", path + " is not a PNG")
    pos, chunks, header = 8, [], None
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif kind == b"IDAT":
            chunks.append(body)
        pos += 12 + length
    width, height, depth, colour, _, _, interlace = header
    check(depth == 8 and colour in (2, 6) and interlace == 0, "unsupported PNG layout %s" % (header,))
    channels = 3 if colour == 2 else 4
    raw = zlib.decompress(b"".join(chunks))
    stride = width * channels
    previous = bytearray(stride)
    pixels = []
    for y in range(height):
        kind = raw[y * (stride + 1)]
        line = bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for x in range(stride):
            left = line[x - channels] if x >= channels else 0
            up = previous[x]
            corner = previous[x - channels] if x >= channels else 0
            if kind == 1:
                line[x] = (line[x] + left) & 255
            elif kind == 2:
                line[x] = (line[x] + up) & 255
            elif kind == 3:
                line[x] = (line[x] + (left + up) // 2) & 255
            elif kind == 4:
                p = left + up - corner
                pa, pb, pc = abs(p - left), abs(p - up), abs(p - corner)
                line[x] = (line[x] + (left if pa <= pb and pa <= pc else up if pb <= pc else corner)) & 255
        pixels.append(line)
        previous = line
    return width, height, channels, pixels


def screenshot_stats(path):
    """Variance of the grey level and the number of distinct colours in the picture."""
    width, height, channels, pixels = png_pixels(path)
    total = total2 = 0
    colours = set()
    for line in pixels:
        for x in range(0, width * channels, channels):
            r, g, b = line[x], line[x + 1], line[x + 2]
            grey = (r + g + b) / 3
            total += grey
            total2 += grey * grey
            colours.add((r >> 3, g >> 3, b >> 3))
    n = width * height
    return total2 / n - (total / n) ** 2, len(colours)


# ------------------------------------------------------------------ cases
class Case:
    def __init__(self, args):
        self.bin = args.trussmorph
        self.work = args.work
        os.makedirs(self.work, exist_ok=True)
        self.chromium = Chromium(args.chromium)

    def path(self, name):
        return os.path.join(self.work, name)

    def trace_page(self, source, target, robots, name):
        plan, trace, page = self.path(name + ".plan.json"), self.path(name + ".trace.csv"), self.path(name + ".html")
        run([self.bin, "plan", source, target, "-o", plan])
        run([self.bin, "simulate", plan, "--robots", str(robots), "--policy", "window", "--trace", trace])
        printed = run([self.bin, "view", plan, "--trace", trace, "-o", page])
        check(printed.strip() == page, "view printed %r, not the page's path" % printed)
        with open(plan) as f:
            return json.load(f), read_trace(trace), page

    def agree(self, source, target, robots, name, seed):
        plan, rows, page = self.trace_page(source, target, robots, name)
        replay = TraceReplay(plan, rows)
        times = replay.sample_times(SAMPLES, seed)
        report, wall = self.chromium.selftest(page, times)
        check(report["mode"] == "trace" and report["rows"] == len(rows), "the page is not the trace's replay")
        check(report["duration"] == max(r["end"] for r in rows), "duration() is not the last row's end")
        compare_states(replay, report, times, name)
        print("%s: %d rows, %d robots, %d sampled times agree; page ready after %.0f ms, browser %.1f s" %
              (name, len(rows), replay.robots, len(times), report["loadMs"], wall))
        return report

    def builtin_trace(self):
        self.agree("G1", "G3", 4, "G1-G3-K4", seed=1)

    def random_trace(self):
        a, b = self.path("random-a.json"), self.path("random-b.json")
        run([self.bin, "generate", "random", "--cubes", "100", "--seed", "1", "-o", a])
        run([self.bin, "generate", "random", "--cubes", "100", "--seed", "2", "-o", b])
        report = self.agree(a, b, 4, "random-100-K4", seed=2)
        check(report["bars"] >= 1000, "the random pair has only %d bar locations" % report["bars"])
        check(report["loadMs"] < LOAD_LIMIT_MS, "the 1k-bar trace took %.0f ms to load, the limit is %d ms" %
              (report["loadMs"], LOAD_LIMIT_MS))

    def plan_mode(self):
        plan_path, page = self.path("G2-G5.plan.json"), self.path("G2-G5-plan.html")
        run([self.bin, "plan", "G2", "G5", "-o", plan_path])
        run([self.bin, "view", plan_path, "-o", page])
        with open(plan_path) as f:
            plan = json.load(f)
        moves = plan["moves"]
        times = [0, 0.5, len(moves) / 2 + 0.25, len(moves) - 0.5, len(moves), len(moves) + 3]
        times += [random.Random(3).uniform(0, len(moves)) for _ in range(20)]
        report, _ = self.chromium.selftest(page, times)
        check(report["mode"] == "plan" and report["duration"] == len(moves), "plan mode: duration() is not the move count")

        def where(loc):
            return ("bar", bar_name(tuple(loc["bar"][0]), tuple(loc["bar"][1]))) if "bar" in loc else ("node", tuple(loc["node"]))

        for t, page_state in zip(times, report["states"]):
            present, stored = set(plan_source_bars(plan)), 0
            done = max(0, min(len(moves), int(t)))
            under = done if done < len(moves) and t > done else None
            def take(loc):
                kind, what = where(loc)
                if kind == "bar":
                    present.remove(what)
                return -1 if kind == "node" else 0

            def put(loc):
                kind, what = where(loc)
                if kind == "bar":
                    present.add(what)
                return 1 if kind == "node" else 0

            for k in range(done):
                stored += take(moves[k]["from"]) + put(moves[k]["to"])
            if under is not None:
                stored += take(moves[under]["from"])
            mine = {"present_bars": len(present), "stored": stored, "moves_done": done,
                    "moving": None if under is None else {"move": under, "element": moves[under]["element"]}}
            for key, value in mine.items():
                check(page_state[key] == value, "plan mode at t = %r, %s: the page says %s, the plan says %s" %
                      (t, key, page_state[key], value))
        print("plan mode: G2 -> G5, %d moves, %d sampled times agree" % (len(moves), len(times)))

    def screenshots(self):
        plan, rows, page = self.trace_page("G1", "G3", 4, "G1-G3-K4-shot")
        makespan = max(r["end"] for r in rows)
        plan_page = self.path("G1-G3-plan-shot.html")
        run([self.bin, "view", self.path("G1-G3-K4-shot.plan.json"), "-o", plan_page])
        for name, target, query in (("trace", page, "t=%r" % (makespan / 3)),
                                    ("plan", plan_page, "t=%r" % (len(plan["moves"]) / 2 + 0.4))):
            png = self.path("screenshot-%s.png" % name)
            if os.path.exists(png):
                os.remove(png)
            self.chromium.screenshot(target, query, png)
            variance, colours = screenshot_stats(png)
            # A blank or single-colour page has variance ~0 and a handful of colours.
            check(variance > 100 and colours > 50, "%s looks blank: grey variance %.1f, %d colours" % (png, variance, colours))
            print("%s mode screenshot: %s (grey variance %.0f, %d colours)" % (name, png, variance, colours))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--trussmorph", required=True)
    parser.add_argument("--chromium", default="chromium")
    parser.add_argument("--work", required=True)
    parser.add_argument("case", choices=["builtin-trace", "random-trace", "plan-mode", "screenshots"])
    args = parser.parse_args()
    case = Case(args)
    try:
        getattr(case, args.case.replace("-", "_"))()
    except (Failure, subprocess.TimeoutExpired) as e:
        print("FAILED: %s" % e, file=sys.stderr)
        return 1
    except FileNotFoundError as e:
        print("FAILED: cannot run %s (./setup.sh installs Debian's chromium)" % e.filename, file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
