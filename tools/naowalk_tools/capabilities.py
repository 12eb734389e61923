"""tools/capabilities [--robot nao,ideal] [--out DIR] [--jobs N] [--naowalk PATH]
[--max-impulse NS] [walk flags...]: what the closed-loop balance walk (naowalk walk --controller
balance) can do on each robot profile, as one table on stdout and DIR/capabilities.json.

Scenarios, each a real walk (extra walk flags go to every one of them):
  forward   --vx 0.3 over 20 steps: speed = torso distance / time walking (target >= 0.25 m/s)
  sideways  --vy 0.15 over 16 steps: speed likewise (target >= 0.10 m/s)
  turning   --omega 0.8 over 12 steps: turn rate = torso heading turned / time walking
            (target >= 0.5 rad/s)
  path      forward 0.15 m/s, a 90 degree left turn, forward again, stop: the final torso against
            the commanded path's end (target <= 0.10 m)
  pushes    walking forward at 0.15 m/s, a push at the torso over 0.1 s in the middle of a single
            support: 1.0 N s forward and backward, 0.7 N s to each side must not topple the robot;
            and the largest impulse survived in each direction (0.25 N s steps)
  cycle     the controller's median cycle time in the forward walk (target <= 50 us)
Exit code: 0 when every walk ran (fallen or not), 1 when one was refused or crashed, 2 for bad
arguments."""
import argparse
import concurrent.futures
import json
import math
import os
import subprocess
import tempfile

import naowalk
import numpy as np

from . import logreader, runner
from .errors import ToolError, run_main

PROGRAM = "tools/capabilities"
PUSH_DURATION_S = 0.1
PUSH_STEP = 6  # the step whose single support is pushed
# Direction name -> unit force (world frame) and the impulse that must be survived (N s).
PUSHES = {"forward": ((1.0, 0.0), 1.0), "backward": ((-1.0, 0.0), 1.0),
          "left": ((0.0, 1.0), 0.7), "right": ((0.0, -1.0), 0.7)}
FORWARD = ["--vx", "0.3", "--steps", "20"]
SIDEWAYS = ["--vx", "0", "--vy", "0.15", "--steps", "16"]
TURNING = ["--vx", "0", "--omega", "0.8", "--steps", "12"]
# Forward 8 steps, a left turn of 90 degrees on the spot (12 steps at pi/6 rad/s: the planner's
# ramps included, the commanded heading ends at pi/2), forward 8 steps.
PATH = ["--command", "8:0.15,0,0", "--command", "12:0,0,0.5236", "--command", "8:0.15,0,0"]
PUSH_WALK = ["--vx", "0.15", "--steps", "14"]


class Walk:
    """One finished walk: exit code, summary (None if it has none) and its folder."""

    def __init__(self, code, summary, folder, stderr):
        self.code, self.summary, self.folder, self.stderr = code, summary, folder, stderr

    @property
    def ran(self):
        return self.code in (0, 1) and self.summary is not None

    @property
    def fell(self):
        return self.summary["fell"] or bool(self.summary["diverged"])


def run_walk(naowalk, folder, flags):
    """naowalk walk --controller balance FLAGS with its log and summary in folder."""
    os.makedirs(folder, exist_ok=True)
    command = [naowalk, "walk", "--controller", "balance", "--quiet", "--timing", "wall",
               "--log", os.path.join(folder, "walk.lcmlog"), "--out", folder] + flags
    done = subprocess.run(command, capture_output=True, text=True)
    summary_path = os.path.join(folder, "summary.json")
    summary = None
    if os.path.isfile(summary_path):
        with open(summary_path) as stream:
            summary = json.load(stream)
    return Walk(done.returncode, summary, folder, done.stderr.strip())


def turned(folder):
    """The torso's heading change over the walk, unwrapped (rad), from the truth channel."""
    truth = logreader.read_log(os.path.join(folder, "walk.lcmlog")).truth
    q = truth.array("q_W_torso")
    yaw = np.arctan2(2 * (q[:, 0] * q[:, 3] + q[:, 1] * q[:, 2]), 1 - 2 * (q[:, 2] ** 2 + q[:, 3] ** 2))
    return float(np.unwrap(yaw)[-1] - yaw[0])


def push_time(folder):
    """Walk time (s) at which a 0.1 s push is centred in step PUSH_STEP's single support."""
    state = logreader.read_log(os.path.join(folder, "walk.lcmlog")).state
    step, phase, t = state.array("step"), state.array("phase"), state.t
    single = (step == PUSH_STEP) & (phase == naowalk.walk_state_t.PHASE_SINGLE_SUPPORT)
    if not single.any():
        raise ToolError("the push walk in %s never reached the single support of step %d"
                        % (folder, PUSH_STEP))
    middle = 0.5 * (t[single][0] + t[single][-1])
    return middle - t[0] - PUSH_DURATION_S / 2


def push_flags(time_s, direction, impulse):
    (ux, uy), _ = PUSHES[direction]
    force = impulse / PUSH_DURATION_S
    return ["--push", "%.3f:%.3f,%.3f:%g" % (time_s, force * ux, force * uy, PUSH_DURATION_S)]


def measure(robot, naowalk, out, jobs, extra, max_impulse):
    """The capability row of one robot: a dict of measured values and walks' outcomes."""
    base = ["--robot", robot] + extra
    folder = lambda name: os.path.join(out, robot, name)
    pool = concurrent.futures.ThreadPoolExecutor(max_workers=jobs)
    first = {name: pool.submit(run_walk, naowalk, folder(name), base + flags)
             for name, flags in (("forward", FORWARD), ("sideways", SIDEWAYS),
                                 ("turning", TURNING), ("path", PATH), ("push_base", PUSH_WALK))}
    walks = {name: future.result() for name, future in first.items()}
    for name, walk in walks.items():
        if not walk.ran:
            raise ToolError("%s walk on %s did not run (exit %d): %s"
                            % (name, robot, walk.code, walk.stderr or "no summary"))
    row = {"robot": robot}
    for name in ("forward", "sideways"):
        s = walks[name].summary
        row[name] = {"speed_mps": s["speed_mps"], "fell": walks[name].fell,
                     "steps": s["steps_completed"]}
    s = walks["turning"].summary
    rate = abs(turned(walks["turning"].folder)) / s["walk_time_s"] if s["walk_time_s"] > 0 else 0.0
    row["turning"] = {"rate_radps": rate, "fell": walks["turning"].fell}
    s = walks["path"].summary
    row["path"] = {"error_m": s["path_error_m"], "heading_error_rad": s["heading_error_rad"],
                   "fell": walks["path"].fell}
    row["cycle_us_median"] = walks["forward"].summary["cycle_us_median"]

    if walks["push_base"].fell:
        raise ToolError("the unpushed walk (%s) fell on %s" % (" ".join(PUSH_WALK), robot))
    t_push = push_time(walks["push_base"].folder)
    row["push_time_s"] = t_push
    impulses = [0.25 * k for k in range(1, int(round(max_impulse / 0.25)) + 1)]
    futures = {(d, j): pool.submit(run_walk, naowalk, folder("push_%s_%.2f" % (d, j)),
                                   base + PUSH_WALK + push_flags(t_push, d, j))
               for d in PUSHES for j in sorted(set(impulses + [PUSHES[d][1]]))}
    row["pushes"] = {}
    for direction, (_, required) in PUSHES.items():
        survived = {j: not futures[(direction, j)].result().fell for (d, j) in futures if d == direction}
        largest = 0.0
        for j in sorted(survived):
            if not survived[j]:
                break
            largest = j
        row["pushes"][direction] = {"required_ns": required, "survived_required": survived[required],
                                    "largest_ns": largest}
    pool.shutdown()
    return row


def verdict(ok):
    return "yes" if ok else "NO"


def table(rows):
    """The capability table as Markdown lines."""
    lines = ["| | target | " + " | ".join("`--robot %s`" % r["robot"] for r in rows) + " |",
             "|---|---|" + "---|" * len(rows)]

    def line(label, target, cell):
        lines.append("| %s | %s | %s |" % (label, target, " | ".join(cell(r) for r in rows)))

    def moved(r, name):
        m = r[name]
        return "%.3f m/s%s" % (m["speed_mps"], ", fell" if m["fell"] else "")

    line("forward, 20 steps", ">= 0.25 m/s", lambda r: moved(r, "forward"))
    line("sideways, 16 steps", ">= 0.10 m/s", lambda r: moved(r, "sideways"))
    line("turning, 12 steps", ">= 0.5 rad/s", lambda r: "%.2f rad/s%s" % (
        r["turning"]["rate_radps"], ", fell" if r["turning"]["fell"] else ""))
    line("path: forward, 90 deg left, forward, stop", "end <= 0.10 m", lambda r: "%.3f m, %.2f rad%s" % (
        r["path"]["error_m"], r["path"]["heading_error_rad"], ", fell" if r["path"]["fell"] else ""))
    for direction, (_, required) in PUSHES.items():
        line("push %s %.1f N s at 0.15 m/s" % (direction, required), "no fall",
             lambda r, d=direction: verdict(r["pushes"][d]["survived_required"]))
    for direction in PUSHES:
        line("largest push %s" % direction, "", lambda r, d=direction: "%.2f N s" % r["pushes"][d]["largest_ns"])
    line("controller cycle (median)", "<= 50 us", lambda r: "%.0f us" % r["cycle_us_median"])
    return lines


def main(argv):
    parser = argparse.ArgumentParser(prog=PROGRAM, description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--robot", default="nao,ideal", help="robot profiles, comma-separated")
    parser.add_argument("--out", default=None, help="folder of the walks and capabilities.json")
    parser.add_argument("--jobs", type=int, default=os.cpu_count() or 1)
    parser.add_argument("--naowalk", default=None, help="the naowalk executable")
    parser.add_argument("--max-impulse", type=float, default=3.0,
                        help="largest push impulse tried per direction, N s")
    args, extra = parser.parse_known_args(argv)
    robots = [r.strip() for r in args.robot.split(",") if r.strip()]
    if not robots or any(r not in ("nao", "ideal") for r in robots):
        raise ToolError("--robot must be nao, ideal or both (comma-separated), got '%s'" % args.robot)
    if args.jobs < 1:
        raise ToolError("--jobs must be >= 1, got %d" % args.jobs)
    if not (0.25 <= args.max_impulse <= 10.0):
        raise ToolError("--max-impulse must be in [0.25, 10] N s, got %g" % args.max_impulse)
    naowalk = args.naowalk or runner.default_naowalk()
    runner.require_walk(naowalk)
    out = args.out or tempfile.mkdtemp(prefix="naowalk-capabilities-")
    rows = [measure(robot, naowalk, out, args.jobs, extra, args.max_impulse) for robot in robots]
    with open(os.path.join(out, "capabilities.json"), "w") as stream:
        json.dump(rows, stream, indent=2)
    print("\n".join(table(rows)))
    print("walks and capabilities.json in %s" % out)
    return 0


if __name__ == "__main__":
    run_main(PROGRAM, main)
