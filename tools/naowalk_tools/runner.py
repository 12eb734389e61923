"""Runs `naowalk walk` several times in parallel, one folder per run, with a plain-text progress
bar on stderr, on an executor: the local process pool (LocalPool, the default) or a Ray cluster
(ray_walks.RayPool).

Each run gets RUN_DIR/walk.lcmlog (--log), RUN_DIR/summary.json (--out RUN_DIR), its stdout and
stderr in RUN_DIR/stdout.txt and stderr.txt, the exact command in RUN_DIR/command.txt and where and
when it ran in RUN_DIR/run.json (node, started, finished: epoch s)."""
import concurrent.futures
import json
import os
import shlex
import socket
import subprocess
import sys
import threading
import time

from . import walk_task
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
    """One walk to run: name (the run's folder name), its walk flags, config (the text of a TOML
    file passed with --config before the flags, or None) and keep_log (False: a Ray worker sends
    back no log, only the summary)."""

    def __init__(self, name, flags, config=None, keep_log=True):
        self.name = name
        self.flags = list(flags)
        self.config = config
        self.keep_log = keep_log


class RunResult:
    """A finished run: exit code (None if the walk never ended by itself), outcome ("walked",
    "fell", "diverged", "bad input", "crashed (exit N)", or failure's outcome: "hung", "lost"),
    summary (summary.json as a dict, or None), paths, the last stderr line (for a divergence, its
    reason; for a failure, what happened), wall time in s. failure: (outcome, error) of a walk that
    hung past its timeout or whose worker died."""

    def __init__(self, spec, run_dir, exit_code, wall_s, failure=None):
        self.spec = spec
        self.run_dir = run_dir
        self.exit_code = exit_code
        self.wall_s = wall_s
        self.log_path = os.path.join(run_dir, "walk.lcmlog")
        if failure is not None:
            self.outcome, self.error, self.summary = failure[0], failure[1], None
            return
        self.outcome = OUTCOMES.get(exit_code, "crashed (exit %d)" % exit_code)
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

    @property
    def failed(self):
        """True if the walk did not run to a walk or a fall: refused, crashed, hung or lost."""
        return self.exit_code not in (0, 1)


def write_run_record(run_dir, node, started, finished):
    """RUN_DIR/run.json: the host a run ran on and its start and end (epoch s)."""
    with open(os.path.join(run_dir, "run.json"), "w") as stream:
        json.dump({"node": node, "started": started, "finished": finished}, stream)
        stream.write("\n")


def read_run_record(run_dir):
    """RUN_DIR/run.json as a dict (node, started, finished)."""
    with open(os.path.join(run_dir, "run.json")) as stream:
        return json.load(stream)


def prepare_run_dir(out_dir, spec):
    """out_dir/spec.name, created, without a previous run's summary and log; returns its path."""
    run_dir = os.path.join(out_dir, spec.name)
    os.makedirs(run_dir, exist_ok=True)
    for stale in ("summary.json", "walk.lcmlog", "run.json"):
        if os.path.exists(os.path.join(run_dir, stale)):
            os.remove(os.path.join(run_dir, stale))
    return run_dir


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
    """Runs one walk into out_dir/spec.name as a local process; returns its RunResult."""
    run_dir = prepare_run_dir(out_dir, spec)
    command = walk_task.walk_command(naowalk, run_dir, spec.flags, spec.config)
    with open(os.path.join(run_dir, "command.txt"), "w") as stream:
        stream.write(shlex.join(command) + "\n")
    started, start = time.time(), time.monotonic()
    with open(os.path.join(run_dir, "stdout.txt"), "w") as out, \
            open(os.path.join(run_dir, "stderr.txt"), "w") as err:
        code = subprocess.run(command, stdout=out, stderr=err, stdin=subprocess.DEVNULL).returncode
    write_run_record(run_dir, socket.gethostname(), started, time.time())
    return RunResult(spec, run_dir, code, time.monotonic() - start)


class LocalPool:
    """The default executor: walks as processes of this machine, jobs at a time."""

    def __init__(self, jobs):
        self.jobs = max(1, jobs)

    def describe(self, alone):
        return "one at a time" if alone else "%d at a time" % self.jobs

    def run(self, naowalk, specs, out_dir, alone=False):
        """Yields the RunResult of every spec as it finishes; alone: one walk at a time."""
        with concurrent.futures.ThreadPoolExecutor(max_workers=1 if alone else self.jobs) as pool:
            futures = [pool.submit(run_one, naowalk, spec, out_dir) for spec in specs]
            for future in concurrent.futures.as_completed(futures):
                yield future.result()


def run_walks(naowalk, specs, out_dir, executor, label, alone=False):
    """Runs every spec on executor (LocalPool or ray_walks.RayPool) into out_dir/<name>/; alone:
    one walk at a time with nothing else of ours beside it (for timing). Returns the results in
    spec order."""
    names = [spec.name for spec in specs]
    if len(set(names)) != len(names):
        raise ValueError("run names must be unique: %s" % names)
    progress = Progress(label, len(specs))
    print("%s: %d runs, %s, into %s" % (label, len(specs), executor.describe(alone), out_dir), file=sys.stderr,
          flush=True)
    results = {}
    for result in executor.run(naowalk, specs, out_dir, alone):
        results[result.spec.name] = result
        progress.finished(result)
    return [results[name] for name in names]
