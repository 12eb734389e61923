"""The long-run soak (ctest label "soak", left out of the default run): the default walk for
--steps 1000 (the flag's upper bound), twice side by side with --timing off. It checks:
- resident memory: the walk's VmRSS at the end within 10 % (+ 2 MB) of its value a quarter in;
- the log grows linearly: the bytes per control cycle of the last tenth of the walk equal the first
  tenth's within 1 %;
- the standing pose at the end: all steps walked and the distance within 10 % of the plan's; the
  posture the walk ends in (torso over the feet, the feet's spacing, relative yaws, torso tilt)
  that of the same walk of 8 steps, within 5 mm and 1 degree: nothing accumulates over the steps.
  The robot's heading and sideways position in the world drift as open-loop steps slip; they are
  printed, not checked;
- the same result twice: the two logs and summaries byte for byte.
Usage: soak_test.py NAOWALK [STEPS]   (prints what it measured; exit 1 on a failed check)"""
import json
import math
import os
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def rss_kb(pid):
    """VmRSS of a running process, kB (None once it has exited)."""
    try:
        with open("/proc/%d/status" % pid) as stream:
            for line in stream:
                if line.startswith("VmRSS:"):
                    return int(line.split()[1])
    except OSError:
        return None
    return None


def run_walks(naowalk, steps, folder):
    """Starts two identical walks, samples their RSS until both end; returns [(dir, rss samples)]."""
    walks = []
    for k in range(2):
        out = os.path.join(folder, "walk%d" % k)
        os.makedirs(out)
        process = subprocess.Popen([naowalk, "walk", "--steps", str(steps), "--timing", "off", "--quiet",
                                    "--out", out, "--log", os.path.join(out, "walk.lcmlog")],
                                   cwd=ROOT, stderr=subprocess.PIPE, text=True)
        walks.append((out, process, []))
    start = time.monotonic()
    while any(p.poll() is None for _, p, _ in walks):
        for _, process, samples in walks:
            value = rss_kb(process.pid) if process.poll() is None else None
            if value is not None:
                samples.append((time.monotonic() - start, value))
        time.sleep(1.0)
    for out, process, _ in walks:
        if process.returncode != 0:
            sys.exit("soak: the walk in %s exited %d: %s" % (out, process.returncode, process.stderr.read()))
    return [(out, samples) for out, _, samples in walks]


def cycle_event_bytes(log_path):
    """Bytes of the log per NAOWALK_STATE event's cycle, in file order: every event's size added to
    the cycle of the last state event before it."""
    sizes = []
    with open(log_path, "rb") as stream:
        data = stream.read()
    offset = 0
    while offset < len(data):
        channel_length = int.from_bytes(data[offset + 20:offset + 24], "big")
        data_length = int.from_bytes(data[offset + 24:offset + 28], "big")
        channel = data[offset + 28:offset + 28 + channel_length].decode()
        size = 28 + channel_length + data_length
        if channel == "NAOWALK_STATE":
            sizes.append(0)
        if sizes:
            sizes[-1] += size
        offset += size
    return sizes


def end_posture(log):
    """The standing posture at a log's last truth message: the torso's offset from the soles'
    midpoint and the soles' spacing (m, left sole's frame), the soles' relative yaw, the torso's yaw
    against the left sole and its tilt (degrees)."""
    from naowalk_tools import analysis
    import numpy as np
    truth = log.truth.messages[-1]
    R_left, R_right = (np.array(analysis.quaternion_to_matrix(q)) for q in truth.q_W_sole)
    R_torso = np.array(analysis.quaternion_to_matrix(truth.q_W_torso))
    p_left, p_right = (np.array(p) for p in truth.p_W_sole)
    yaw = lambda R: math.degrees(math.atan2(R[1][0], R[0][0]))
    offset = R_left.T @ (np.array(truth.p_W_torso) - (p_left + p_right) / 2)
    spacing = R_left.T @ (p_left - p_right)
    return {"torso x": offset[0], "torso y": offset[1], "torso z": offset[2], "soles x": spacing[0],
            "soles y": spacing[1]}, {"soles yaw": yaw(R_left) - yaw(R_right),
                                     "torso yaw": yaw(R_torso) - yaw(R_left),
                                     "torso tilt": math.degrees(math.acos(min(1.0, R_torso[2][2])))}


def main():
    naowalk = sys.argv[1]
    steps = int(sys.argv[2]) if len(sys.argv) > 2 else 1000
    failures = []

    def check(ok, text):
        print(("ok    " if ok else "FAIL  ") + text)
        if not ok:
            failures.append(text)

    with tempfile.TemporaryDirectory(prefix="naowalk-soak-") as folder:
        started = time.monotonic()
        (out_a, rss_a), (out_b, rss_b) = run_walks(naowalk, steps, folder)
        print("soak: two walks of %d steps in %.0f s wall" % (steps, time.monotonic() - started))
        for name, samples in (("first", rss_a), ("second", rss_b)):
            settled = [kb for _, kb in samples[len(samples) // 4:]]  # past the start-up quarter
            check(len(settled) >= 2, "%s walk: RSS sampled %d times after its first quarter"
                  % (name, len(settled)))
            if len(settled) >= 2:
                check(settled[-1] <= 1.1 * settled[0] + 2048,
                      "%s walk: RSS %.1f MB a quarter in, %.1f MB at the end, %.1f MB at most"
                      % (name, settled[0] / 1024, settled[-1] / 1024, max(settled) / 1024))
        sizes = cycle_event_bytes(os.path.join(out_a, "walk.lcmlog"))
        tenth = max(1, len(sizes) // 10)
        first, last = sum(sizes[1:tenth + 1]) / tenth, sum(sizes[-tenth - 1:-1]) / tenth
        check(abs(last - first) <= 0.01 * first,
              "log: %d cycles, %.0f bytes per cycle in the first tenth, %.0f in the last"
              % (len(sizes), first, last))
        with open(os.path.join(out_a, "summary.json")) as stream:
            summary = json.load(stream)
        check(not summary["fell"] and not summary.get("diverged", False)
              and summary["steps_completed"] == steps,
              "walked %d of %d steps, fell %s" % (summary["steps_completed"], steps, summary["fell"]))
        planned = summary["distance_planned_m"]
        check(abs(summary["distance_m"] - planned) <= 0.1 * planned,
              "distance %.2f m of %.2f m planned" % (summary["distance_m"], planned))
        # The tools and the LCM types generated next to the executable (build/python).
        sys.path[:0] = [os.path.join(ROOT, "tools"),
                        os.path.join(os.path.dirname(os.path.abspath(naowalk)), "python")]
        from naowalk_tools import analysis, logreader
        log = logreader.read_log(os.path.join(out_a, "walk.lcmlog"))
        short_dir = os.path.join(folder, "short")
        subprocess.run([naowalk, "walk", "--steps", "8", "--timing", "off", "--quiet", "--out", short_dir,
                        "--log", os.path.join(short_dir, "walk.lcmlog")], cwd=ROOT, check=True)
        lengths, angles = end_posture(log)
        short_lengths, short_angles = end_posture(logreader.read_log(os.path.join(short_dir, "walk.lcmlog")))
        for key in lengths:
            check(abs(lengths[key] - short_lengths[key]) <= 0.005,
                  "end posture %s: %.1f mm after %d steps, %.1f mm after 8" % (
                      key, 1e3 * lengths[key], steps, 1e3 * short_lengths[key]))
        for key in angles:
            check(abs(angles[key] - short_angles[key]) <= 1.0,
                  "end posture %s: %.2f deg after %d steps, %.2f deg after 8" % (
                      key, angles[key], steps, short_angles[key]))
        last_truth = log.truth.messages[-1]
        R = analysis.quaternion_to_matrix(last_truth.q_W_torso)
        print("info  world drift at the end: heading %.1f degrees, sideways %.2f m (open loop, not checked)"
              % (math.degrees(math.atan2(R[1][0], R[0][0])), last_truth.p_W_torso[1]))
        same = all(open(os.path.join(out_a, f), "rb").read() == open(os.path.join(out_b, f), "rb").read()
                   for f in ("walk.lcmlog",))
        check(same, "the two walks' logs are byte-identical")
        drop = lambda s: {k: v for k, v in json.loads(s).items() if k != "real_time_factor"}
        check(drop(open(os.path.join(out_a, "summary.json")).read())
              == drop(open(os.path.join(out_b, "summary.json")).read()),
              "the two summaries agree (but for the real-time factor)")
    if failures:
        sys.exit("soak: %d check(s) failed" % len(failures))


if __name__ == "__main__":
    main()
