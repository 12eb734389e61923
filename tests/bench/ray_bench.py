#!/usr/bin/env python3
"""Benchmark of the walk executors (tools/naowalk_tools: runner.LocalPool, ray_walks.RayPool):
walks per second of the same batch of `naowalk walk --steps 4` on the local process pool with 1
and 2 processes and on a Ray started on this machine with 1 and 2 workers, in rounds (each round
runs every executor once), medians over the rounds. Then the scaling from 1 to 2 Ray workers and
Ray's overhead per walk as a share of a walk's own time (targets: scaling >= 1.8x, overhead < 5 %),
two ways: the time per walk on 1 Ray worker less that on 1 local process (everything Ray costs,
its daemons' CPU included, but on a shared machine as noisy as the machine), and the time per walk
on 1 Ray worker less the walks' own time measured inside the tasks (the dispatch, the results'
way back and the files written: what Ray adds between two walks).

Run by tools/bench ray (which builds naowalk and prepares build/venv); by hand:
  PYTHONPATH=tools:build/python build/venv/bin/python tests/bench/ray_bench.py [--walks 16] [--rounds 3]
"""
import argparse
import os
import statistics
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tools"))

from naowalk_tools import ray_walks, runner  # noqa: E402  (needs the path above)

SCALING_TARGET = 1.8
OVERHEAD_TARGET = 0.05


def parse_args():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--walks", type=int, default=16, help="walks per batch (default %(default)s)")
    parser.add_argument("--rounds", type=int, default=3, help="rounds of every executor (default %(default)s)")
    parser.add_argument("--steps", type=int, default=4, help="steps per walk (default %(default)s)")
    parser.add_argument("--naowalk", default=runner.default_naowalk(), help="naowalk executable")
    return parser.parse_args()


def run_batch(executor, naowalk, specs):
    """(seconds for the whole batch, the walks' own wall times) on executor; every walk must walk."""
    with tempfile.TemporaryDirectory(prefix="naowalk-ray-bench-") as out:
        start = time.monotonic()
        results = list(executor.run(naowalk, specs, out))
        elapsed = time.monotonic() - start
    bad = [r for r in results if r.outcome != "walked"]
    if bad:
        raise SystemExit("bench_ray: a walk did not walk: %s: %s %s" % (bad[0].spec.name, bad[0].outcome, bad[0].error))
    return elapsed, [r.wall_s for r in results]


def main():
    args = parse_args()
    import ray
    specs = [runner.RunSpec("walk%02d" % i, ["--steps", str(args.steps), "--seed", str(i)], keep_log=False)
             for i in range(args.walks)]
    executors = [("local process pool, 1 process", lambda: runner.LocalPool(1)),
                 ("local process pool, 2 processes", lambda: runner.LocalPool(2)),
                 ("Ray on this machine, 1 worker", lambda: ray_walks.RayPool(None, 1)),
                 ("Ray on this machine, 2 workers", lambda: ray_walks.RayPool(None, 2))]
    rates = {name: [] for name, _ in executors}
    gaps = {name: [] for name, _ in executors}
    walk_times = []
    for _ in range(args.rounds):
        for name, make in executors:
            executor = make()
            if isinstance(executor, ray_walks.RayPool):
                run_batch(executor, args.naowalk, specs[:2])  # the workers' first start is not a walk's cost
            elapsed, walls = run_batch(executor, args.naowalk, specs)
            if isinstance(executor, ray_walks.RayPool):
                ray.shutdown()
            rates[name].append(args.walks / elapsed)
            gaps[name].append((elapsed - sum(walls)) / args.walks)
            walk_times += walls if name.endswith("1 process") else []
    print("%d walks of naowalk walk --steps %d per batch, %d rounds; medians over the rounds"
          % (args.walks, args.steps, args.rounds))
    median = {name: statistics.median(values) for name, values in rates.items()}
    for name, _ in executors:
        print("%-32s %6.2f walks/s  (rounds: %s)" % (name + ":", median[name],
                                                     ", ".join("%.2f" % v for v in rates[name])))
    walk_s = statistics.median(walk_times)
    scaling = median["Ray on this machine, 2 workers"] / median["Ray on this machine, 1 worker"]
    overhead_s = 1 / median["Ray on this machine, 1 worker"] - 1 / median["local process pool, 1 process"]
    local_scaling = median["local process pool, 2 processes"] / median["local process pool, 1 process"]
    print("a %d-step walk's own time: median %.3f s" % (args.steps, walk_s))
    print("scaling from 1 to 2 Ray workers: %.2fx (target >= %.1fx: %s); local pool 1 to 2 processes: %.2fx"
          % (scaling, SCALING_TARGET, "met" if scaling >= SCALING_TARGET else "NOT met", local_scaling))
    print("Ray overhead per walk (1 worker against 1 local process): %.1f ms, %.1f %% of the walk's time "
          "(target < %.0f %%: %s)" % (overhead_s * 1e3, 100 * overhead_s / walk_s, 100 * OVERHEAD_TARGET,
                                      "met" if overhead_s / walk_s < OVERHEAD_TARGET else "NOT met"))
    for name in ("Ray on this machine, 1 worker", "local process pool, 1 process"):
        gap = statistics.median(gaps[name])
        print("time between walks, %s: %.1f ms per walk, %.1f %% of the walk's time%s"
              % (name, gap * 1e3, 100 * gap / walk_s, " (target < %.0f %%: %s)" % (
                  100 * OVERHEAD_TARGET, "met" if gap / walk_s < OVERHEAD_TARGET else "NOT met")
                  if name.startswith("Ray") else ""))


if __name__ == "__main__":
    main()
