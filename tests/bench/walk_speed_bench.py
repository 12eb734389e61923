#!/usr/bin/env python3
"""The walk's wall-clock speed: `naowalk walk --quiet --timing off` (the default 8-step paper walk)
on --robot nao and --robot ideal, without and with --video, N runs of each, interleaved. Prints
the median, fastest and slowest real-time factor (summary.json: simulated seconds of the walk per
wall second of its loop; with --video the frames still queued when the loop ends are drawn after
it) and the median whole-process wall time, which includes that tail, the two holds in pose B and
the start.

--compare EXE times a second naowalk (an older build) in the same rounds, for a before/after.

Run by tools/bench walk_speed (which builds naowalk); by hand:
  PYTHONPATH=tools build/venv/bin/python tests/bench/walk_speed_bench.py [--runs 5]
"""
import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tools"))

from naowalk_tools import runner  # noqa: E402  (needs the path above)

PROFILES = ("nao", "ideal")
VIDEO = (False, True)


def parse_args():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=5, help="runs of each walk (default %(default)s)")
    parser.add_argument("--steps", type=int, default=8, help="steps of the walk (default %(default)s)")
    parser.add_argument("--naowalk", default=runner.default_naowalk(), help="naowalk executable")
    parser.add_argument("--compare", help="a second naowalk executable timed in the same rounds")
    args = parser.parse_args()
    if args.runs < 1 or args.steps < 1:
        parser.error("--runs and --steps must be >= 1")
    return args


def walk(naowalk, robot, video, steps, out):
    """(real-time factor, whole-process wall s) of one walk, which must exit 0."""
    command = [naowalk, "walk", "--steps", str(steps), "--quiet", "--timing", "off", "--robot", robot,
               "--out", out, "--log", os.path.join(out, "walk.lcmlog")]
    if video:
        command += ["--video", os.path.join(out, "walk.mp4")]
    start = time.perf_counter()
    done = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    wall = time.perf_counter() - start
    if done.returncode != 0:
        raise SystemExit("bench_walk_speed: %s exited %d: %s"
                         % (" ".join(command), done.returncode, done.stderr.strip()))
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    return summary["real_time_factor"], wall, summary["duration_s"]


def main():
    args = parse_args()
    executables = {"naowalk": args.naowalk}
    if args.compare:
        executables["compared"] = args.compare
    results = {}  # (executable, robot, video) -> [(factor, wall, duration)]
    with tempfile.TemporaryDirectory(prefix="naowalk-walk-speed-bench-") as out:
        for _ in range(args.runs):  # rounds: every walk once, side by side in time
            for name, exe in executables.items():
                for robot in PROFILES:
                    for video in VIDEO:
                        results.setdefault((name, robot, video), []).append(
                            walk(exe, robot, video, args.steps, out))

    duration = results[("naowalk", "nao", False)][0][2]
    print("naowalk walk --steps %d --quiet --timing off (%.2f s of walk), %d runs each; real-time "
          "factor (summary.json) and whole process:" % (args.steps, duration, args.runs))
    for name, exe in executables.items():
        if len(executables) > 1:
            print("  %s: %s" % (name, exe))
        for robot in PROFILES:
            for video in VIDEO:
                runs = results[(name, robot, video)]
                factors = [r[0] for r in runs]
                walls = [r[1] for r in runs]
                print("  --robot %-5s %-8s median %5.1fx  fastest %5.1fx  slowest %5.1fx  "
                      "process %6.2f s" % (robot, "--video" if video else "", statistics.median(factors),
                                           max(factors), min(factors), statistics.median(walls)))
    if args.compare:
        print("speed-up, median real-time factor, naowalk / compared:")
        for robot in PROFILES:
            for video in VIDEO:
                ratio = (statistics.median(r[0] for r in results[("naowalk", robot, video)]) /
                         statistics.median(r[0] for r in results[("compared", robot, video)]))
                print("  --robot %-5s %-8s %.2fx" % (robot, "--video" if video else "", ratio))


if __name__ == "__main__":
    main()
