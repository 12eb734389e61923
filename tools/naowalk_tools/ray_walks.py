"""The Ray executor: each walk a Ray task (walk_task.run_walk) on an existing Ray cluster or on a
Ray started on this machine for the run.

The worker runs `naowalk walk` in a temporary folder of its own and sends back the summary, the
output and, if the run keeps it, the log; the driver writes them into the run's folder, so a run
looks the same as one of the local process pool (runner.LocalPool). A walk that hangs past the
timeout is killed by its worker and counted as "hung"; a task whose worker or node dies is not
retried and counts as "lost"; a worker without the naowalk executable gives "not run"."""
import logging
import os
import re
import shlex
import socket

from . import runner, walk_task
from .errors import ToolError


def _ray():
    import ray  # imported on demand: the local process pool needs no Ray
    return ray


def check_address(address):
    """ToolError unless address is "auto" or HOST:PORT with something listening there (Ray itself
    would retry a dead address for minutes)."""
    if address == "auto":
        return
    match = re.fullmatch(r"\[?([^\[\]]+?)\]?:(\d{1,5})", address)
    if not match:
        raise ToolError("the Ray address must be HOST:PORT of a Ray head or auto, got '%s'" % address)
    try:
        socket.create_connection((match.group(1), int(match.group(2))), timeout=5).close()
    except OSError as error:
        raise ToolError("cannot reach a Ray head at %s (%s); start one with `ray start --head --port %s`"
                        % (address, error.strerror or error, match.group(2)))


def start_or_join(address, local_cpus):
    """Joins the Ray cluster at address (HOST:PORT or "auto"), or with address None starts a Ray on
    this machine with local_cpus CPUs. A cluster that cannot be joined is a ToolError."""
    if address is not None:
        check_address(address)
    ray = _ray()
    ray.cloudpickle.register_pickle_by_value(walk_task)
    quiet = {"log_to_driver": False, "logging_level": logging.WARNING}
    try:
        if address is None:
            ray.init(num_cpus=local_cpus, include_dashboard=False, **quiet)
        else:
            ray.init(address=address, **quiet)
    except (ConnectionError, ValueError, RuntimeError) as error:
        detail = (str(error).strip().splitlines() or [type(error).__name__])[0]
        raise ToolError("cannot join the Ray cluster at %s (expected HOST:PORT of a running Ray head, or auto): %s"
                        % (address, detail))


def _largest_node_cpus(ray):
    """The CPUs of the cluster's largest alive node: a task asking for them has a node to itself."""
    return max(int(node["Resources"].get("CPU", 0)) for node in ray.nodes() if node["Alive"])


class RayPool:
    """Runs runner.RunSpecs as Ray tasks of one CPU each; timeout_s: a walk still running after it
    is killed and counted as hung (None: no limit)."""

    def __init__(self, address=None, local_cpus=1, timeout_s=None):
        start_or_join(address, local_cpus)
        self.task = _ray().remote(walk_task.run_walk)
        self.address = address
        self.timeout_s = timeout_s

    def cpus(self):
        return int(_ray().cluster_resources().get("CPU", 0))

    def describe(self, alone):
        where = "Ray cluster %s" % self.address if self.address else "a local Ray"
        if alone:
            return "one at a time, each alone on a node of %s" % where
        return "as Ray tasks on %s (%d CPUs)" % (where, self.cpus())

    def _submit(self, naowalk, spec, cpus):
        task = self.task.options(num_cpus=cpus, max_retries=0)
        return task.remote(naowalk, spec.flags, spec.config, spec.keep_log, self.timeout_s)

    def run(self, naowalk, specs, out_dir, alone=False):
        """Yields the RunResult of every spec as it finishes. alone: one walk at a time, each asking
        for every CPU of the largest node, so no other task of the cluster runs beside it."""
        ray = _ray()
        if alone:
            cpus = _largest_node_cpus(ray)
            for spec in specs:
                reference = self._submit(naowalk, spec, cpus)
                yield self._collect(ray, reference, spec, out_dir)
            return
        pending = {self._submit(naowalk, spec, 1): spec for spec in specs}
        try:
            while pending:
                done, _ = ray.wait(list(pending), num_returns=1)
                yield self._collect(ray, done[0], pending.pop(done[0]), out_dir)
        finally:
            for reference in pending:
                ray.cancel(reference, force=True)

    def _collect(self, ray, reference, spec, out_dir):
        """The RunResult of a finished task, its files written into out_dir/spec.name."""
        run_dir = runner.prepare_run_dir(out_dir, spec)
        try:
            walk = ray.get(reference)
        except ray.exceptions.RayError as error:
            detail = (str(error).strip().splitlines() or [""])[0]
            _write(run_dir, "stderr.txt", "%s: %s\n" % (type(error).__name__, detail))
            return runner.RunResult(spec, run_dir, None, 0.0,
                                    failure=("lost", "its Ray task failed (%s): %s" % (type(error).__name__, detail)))
        _write(run_dir, "command.txt", shlex.join(walk["command"]) + "  # on %s\n" % walk["node"])
        _write(run_dir, "stdout.txt", walk["stdout"])
        _write(run_dir, "stderr.txt", walk["stderr"])
        if spec.config is not None:
            _write(run_dir, "walk.toml", spec.config)
        if walk["summary"] is not None:
            _write(run_dir, "summary.json", walk["summary"])
        if walk["log"] is not None:
            with open(os.path.join(run_dir, "walk.lcmlog"), "wb") as stream:
                stream.write(walk["log"])
        runner.write_run_record(run_dir, walk["node"], walk["started"], walk["finished"])
        failure = None
        if walk["hung"]:
            failure = ("hung", "killed after %g s, the per-walk timeout, on %s" % (self.timeout_s, walk["node"]))
        elif walk["exit_code"] is None:
            failure = ("not run", (walk["stderr"].strip().splitlines() or ["did not start"])[-1])
        return runner.RunResult(spec, run_dir, walk["exit_code"], walk["wall_s"], failure=failure)


def pool_for(address, jobs):
    """The executor of a tool's --ray ADDRESS and --jobs N: a RayPool on the cluster at address, or
    without one the local process pool running jobs walks at a time."""
    return runner.LocalPool(jobs) if address is None else RayPool(address)


def check_ray_flags(address, jobs):
    """A tool's --ray ADDRESS and --jobs N (None where not given) checked: ToolError if both are
    given (a Ray cluster has its own CPUs) or N < 1. Returns the local pool's walks at a time, N or
    the number of cores."""
    if address is not None and jobs is not None:
        raise ToolError("--jobs sets the local process pool; with --ray the cluster's CPUs decide (leave out --jobs)")
    if jobs is not None and jobs < 1:
        raise ToolError("--jobs must be >= 1, got %d" % jobs)
    return jobs or os.cpu_count() or 1


def _write(run_dir, name, text):
    with open(os.path.join(run_dir, name), "w") as stream:
        stream.write(text)
