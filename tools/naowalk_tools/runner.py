"""Runs `naowalk walk` several times in parallel, one folder per run, with a plain-text progress
bar on stderr.

Each run gets RUN_DIR/walk.lcmlog (--log), RUN_DIR/summary.json (--out RUN_DIR), its stdout and
stderr in RUN_DIR/stdout.txt and stderr.txt, and the exact command in RUN_DIR/command.txt."""
import concurrent.futures
import json
import os
import shlex
import subprocess
import sys
import threading
import time

from .errors import ToolError

# naowalk walk's exit codes.
OUTCOMES = {0: "walked", 1: "fell", 2: "bad input"}
# Flags a runner sets itself for every run.
RUNNER_FLAGS = ("--log", "--out", "--quiet")


def default_naowalk():
    """The naowalk executable: $NAOWALK_BIN, else $NAOWALK_BUILD/naowalk, else build/naowalk of
    this checkout."""
    if os.environ.get("NAOWALK_BIN"):
        return os.environ["NAOWALK_BIN"]
    root = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
    return os.path.join(os.environ.get("NAOWALK_BUILD") or os.path.join(root, "build"), "naowalk")


def walk_available(naowalk):
    """(True, "") if `naowalk walk --help` exits 0 and shows the walk's flags --steps and --log
    (CLI11 also exits 0 with the top-level help when there is no walk subcommand), else
    (False, reason)."""
    if not os.path.isfile(naowalk) or not os.access(naowalk, os.X_OK):
        return False, "%s is not an executable file" % naowalk
    try:
        probe = subprocess.run([naowalk, "walk", "--help"], capture_output=True, text=True, timeout=60)
    except (OSError, subprocess.TimeoutExpired) as error:
        return False, "%s walk --help failed: %s" % (naowalk, error)
    if probe.returncode != 0:
        last = (probe.stderr.strip().splitlines() or ["exit code %d" % probe.returncode])[-1]
        return False, "%s has no usable walk subcommand (%s)" % (naowalk, last)
    if "--steps" not in probe.stdout or "--log" not in probe.stdout:
        return False, "%s has no walk subcommand (its walk --help shows no --steps and --log)" % naowalk
    return True, ""


def require_walk(naowalk):
    """Raises ToolError unless naowalk has a walk subcommand."""
    ok, reason = walk_available(naowalk)
    if not ok:
        raise ToolError(reason)


def check_walk_flags(flags):
    """Raises ToolError if flags contain one the runner sets itself."""
    for flag in flags:
        name = flag.split("=", 1)[0]
        if name in RUNNER_FLAGS:
            raise ToolError("%s is set per run by the tool; leave it out of the walk flags" % name)


class RunSpec:
    """One walk to run: name (the run's folder name) and its walk flags."""

    def __init__(self, name, flags):
        self.name = name
        self.flags = list(flags)


class RunResult:
    """A finished run: exit code, outcome ("walked", "fell", "diverged", "bad input" or
    "crashed (exit N)"), summary (summary.json as a dict, or None), paths, the last stderr line
    (for a divergence, its reason), wall time in s."""

    def __init__(self, spec, run_dir, exit_code, wall_s):
        self.spec = spec
        self.run_dir = run_dir
        self.exit_code = exit_code
        self.wall_s = wall_s
        self.outcome = OUTCOMES.get(exit_code, "crashed (exit %d)" % exit_code)
        self.log_path = os.path.join(run_dir, "walk.lcmlog")
        summary_path = os.path.join(run_dir, "summary.json")
        self.summary = None
        if exit_code in (0, 1) and os.path.isfile(summary_path):
            with open(summary_path) as stream:
                self.summary = json.load(stream)
        with open(os.path.join(run_dir, "stderr.txt")) as stream:
            lines = [line.strip() for line in stream if line.strip()]
        self.error = lines[-1] if lines and exit_code not in (0, 1) else ""
        if self.summary is not None and self.summary.get("diverged"):
            self.outcome, self.error = "diverged", self.summary.get("divergence", "")

    @property
    def has_log(self):
        """True if the run walked or fell and left its log."""
        return self.exit_code in (0, 1) and os.path.isfile(self.log_path)


class Progress:
    """A text progress bar on stderr, one line per finished run."""

    def __init__(self, label, total, width=24, stream=None):
        self.label, self.total, self.width = label, total, width
        self.done = 0
        self.start = time.monotonic()
        self.stream = stream or sys.stderr
        self.lock = threading.Lock()

    def finished(self, result):
        with self.lock:
            self.done += 1
            filled = int(round(self.width * self.done / max(self.total, 1)))
            bar = "#" * filled + "-" * (self.width - filled)
            detail = result.outcome + (": " + result.error if result.error else "")
            print("%s [%s] %d/%d  %s: %s (%.1f s, %.0f s total)"
                  % (self.label, bar, self.done, self.total, result.spec.name, detail, result.wall_s,
                     time.monotonic() - self.start), file=self.stream, flush=True)


def run_one(naowalk, spec, out_dir):
    """Runs one walk into out_dir/spec.name; returns its RunResult."""
    run_dir = os.path.join(out_dir, spec.name)
    os.makedirs(run_dir, exist_ok=True)
    for stale in ("summary.json", "walk.lcmlog"):
        if os.path.exists(os.path.join(run_dir, stale)):
            os.remove(os.path.join(run_dir, stale))
    command = [naowalk, "walk", *spec.flags, "--log", os.path.join(run_dir, "walk.lcmlog"),
               "--out", run_dir, "--quiet"]
    with open(os.path.join(run_dir, "command.txt"), "w") as stream:
        stream.write(shlex.join(command) + "\n")
    start = time.monotonic()
    with open(os.path.join(run_dir, "stdout.txt"), "w") as out, \
            open(os.path.join(run_dir, "stderr.txt"), "w") as err:
        code = subprocess.run(command, stdout=out, stderr=err, stdin=subprocess.DEVNULL).returncode
    return RunResult(spec, run_dir, code, time.monotonic() - start)


def run_walks(naowalk, specs, out_dir, jobs, label):
    """Runs every spec (jobs at a time) into out_dir/<name>/; returns the results in spec order."""
    names = [spec.name for spec in specs]
    if len(set(names)) != len(names):
        raise ValueError("run names must be unique: %s" % names)
    progress = Progress(label, len(specs))
    print("%s: %d runs, %d at a time, into %s" % (label, len(specs), jobs, out_dir), file=sys.stderr,
          flush=True)
    results = {}
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, jobs)) as pool:
        futures = {pool.submit(run_one, naowalk, spec, out_dir): spec.name for spec in specs}
        for future in concurrent.futures.as_completed(futures):
            result = future.result()
            results[futures[future]] = result
            progress.finished(result)
    return [results[name] for name in names]
