#!/usr/bin/env python3
"""Whole-process time of a short walk: `naowalk walk --steps 2 --quiet --timing off` (log and
summary in a temporary folder) on --robot nao and --robot ideal, N runs each, interleaved;
median, fastest and slowest wall time and the median CPU time. Then where the median walk's time
goes, from cheaper commands timed the same way:
  process start      `naowalk --help` (loading the program and its libraries, the flags)
  URDF read          `naowalk info` less the process start
  simulation built   `naowalk stand --duration 0.2` less `info` and its 0.2 s of standing
                     (at stand's rate per simulated second: `stand --duration 1.2` less
                     `stand --duration 0.2`; stand reads the sensors every step, so it is slower)
  walk loop          the walk's own wall time inside its loop (summary.json: duration_s over
                     real_time_factor): physics, controller, log
  holds (1 s)        the walk's two 0.5 s holds in pose B, estimated at the walk loop's rate per
                     simulated second (an upper bound: the holds run no controller)
  rest               the walk less all of the above (plan, log and summary files, exit)

Run by tools/bench startup (which builds naowalk); by hand:
  PYTHONPATH=tools build/venv/bin/python tests/bench/startup_bench.py [--runs 15]
"""
import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tools"))

from naowalk_tools import runner  # noqa: E402  (needs the path above)

PROFILES = ("nao", "ideal")
SHORT_STAND_S, LONG_STAND_S, HOLDS_S = 0.2, 1.2, 1.0


def parse_args():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=15, help="runs of each command (default %(default)s)")
    parser.add_argument("--steps", type=int, default=2, help="steps of the walk (default %(default)s)")
    parser.add_argument("--naowalk", default=runner.default_naowalk(), help="naowalk executable")
    return parser.parse_args()


def children_cpu_s():
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def timed(command):
    """(wall s, CPU s) of one run of command, which must exit 0."""
    cpu0 = children_cpu_s()
    start = time.perf_counter()
    done = subprocess.run(command, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    wall = time.perf_counter() - start
    if done.returncode != 0:
        raise SystemExit("bench_startup: %s exited %d: %s"
                         % (" ".join(command), done.returncode, done.stderr.strip()))
    return wall, children_cpu_s() - cpu0


def commands(naowalk, robot, steps, out):
    """The timed commands of one profile, by name."""
    stand = [naowalk, "stand", "--robot", robot, "--out", out, "--duration"]
    return {
        "help": [naowalk, "--help"],
        "info": [naowalk, "info"],
        "stand_short": stand + [str(SHORT_STAND_S)],
        "stand_long": stand + [str(LONG_STAND_S)],
        "walk": [naowalk, "walk", "--steps", str(steps), "--quiet", "--timing", "off", "--robot", robot,
                 "--log", os.path.join(out, "walk.lcmlog"), "--out", out],
    }


def walk_loop(out):
    """(wall s of the walk's loop, wall s per simulated second in it) from summary.json."""
    with open(os.path.join(out, "summary.json")) as f:
        summary = json.load(f)
    return summary["duration_s"] / summary["real_time_factor"], 1.0 / summary["real_time_factor"]


def main():
    args = parse_args()
    walls = {robot: {} for robot in PROFILES}
    cpus = {robot: [] for robot in PROFILES}
    loops = {robot: [] for robot in PROFILES}
    with tempfile.TemporaryDirectory(prefix="naowalk-startup-bench-") as out:
        for _ in range(args.runs):  # rounds: each command of each profile once, side by side in time
            for robot in PROFILES:
                for name, command in commands(args.naowalk, robot, args.steps, out).items():
                    wall, cpu = timed(command)
                    walls[robot].setdefault(name, []).append(wall)
                    if name == "walk":
                        cpus[robot].append(cpu)
                        loops[robot].append(walk_loop(out))

    print("naowalk walk --steps %d --quiet --timing off, whole process, %d runs per profile (ms):"
          % (args.steps, args.runs))
    for robot in PROFILES:
        w = walls[robot]["walk"]
        print("  --robot %-5s  median %6.1f  fastest %6.1f  slowest %6.1f  median CPU %6.1f"
              % (robot, 1e3 * statistics.median(w), 1e3 * min(w), 1e3 * max(w),
                 1e3 * statistics.median(cpus[robot])))
    print("ratio --robot nao / --robot ideal, median wall: %.2f"
          % (statistics.median(walls["nao"]["walk"]) / statistics.median(walls["ideal"]["walk"])))

    print("where the median walk's time goes (ms, medians of each part's runs):")
    print("  %-40s %8s %8s" % ("", "nao", "ideal"))
    rows = {}
    for robot in PROFILES:
        m = {name: statistics.median(values) for name, values in walls[robot].items()}
        standing_rate = (m["stand_long"] - m["stand_short"]) / (LONG_STAND_S - SHORT_STAND_S)
        loop_s, loop_rate = zip(*loops[robot])
        parts = {
            "process start (naowalk --help)": m["help"],
            "URDF read (info less start)": m["info"] - m["help"],
            "simulation built (stand less info)": m["stand_short"] - m["info"] - SHORT_STAND_S * standing_rate,
            "walk loop (summary.json)": statistics.median(loop_s),
            "holds in pose B (1 s at the loop's rate)": HOLDS_S * statistics.median(loop_rate),
        }
        parts["rest (plan, files, exit)"] = m["walk"] - sum(parts.values())
        parts["whole walk"] = m["walk"]
        for name, value in parts.items():
            rows.setdefault(name, {})[robot] = value
    for name, values in rows.items():
        print("  %-40s %8.1f %8.1f" % (name, 1e3 * values["nao"], 1e3 * values["ideal"]))


if __name__ == "__main__":
    main()
