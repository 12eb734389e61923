"""One `naowalk walk` as a Ray worker runs it, on whatever machine the task lands.

The walk runs in a temporary folder of the worker; what the driver needs comes back as values
(exit code, stdout, stderr, summary.json, the log's bytes if asked for), so the driver's output
folder does not have to be shared with the workers. This module imports only the standard library:
ray_walks ships it to the workers by value, so they need no copy of the tools."""
import os
import socket
import subprocess
import tempfile
import time

# Where a worker finds naowalk: its own $NAOWALK_BIN if set, else the driver's path.
WORKER_NAOWALK_VARIABLE = "NAOWALK_BIN"


def worker_naowalk(driver_naowalk):
    """The naowalk executable this worker runs."""
    return os.environ.get(WORKER_NAOWALK_VARIABLE) or driver_naowalk


def walk_command(naowalk, folder, flags, config_text):
    """The `naowalk walk` command of one run whose files go into folder: FOLDER/walk.toml (written
    here from config_text, if any) as --config before the flags, then FOLDER/walk.lcmlog and
    FOLDER/summary.json. The local process pool (runner.run_one) builds its runs with it too."""
    command = [naowalk, "walk"]
    if config_text is not None:
        config_path = os.path.join(folder, "walk.toml")
        with open(config_path, "w") as stream:
            stream.write(config_text)
        command += ["--config", config_path]
    return command + list(flags) + ["--log", os.path.join(folder, "walk.lcmlog"), "--out", folder, "--quiet"]


def run_walk(driver_naowalk, flags, config_text, keep_log, timeout_s):
    """Runs `naowalk walk FLAGS` (with --config holding config_text, if any) and returns a dict:
    exit_code (None if it was killed after timeout_s), hung, stdout, stderr, summary (the text of
    summary.json or None), log (bytes or None), command (as run, with the worker's paths), node
    (host name), started and finished (epoch s), wall_s."""
    naowalk = worker_naowalk(driver_naowalk)
    with tempfile.TemporaryDirectory(prefix="naowalk-walk-") as folder:
        log_path = os.path.join(folder, "walk.lcmlog")
        command = walk_command(naowalk, folder, flags, config_text)
        result = {"command": command, "node": socket.gethostname(), "hung": False, "summary": None, "log": None}
        result["started"], start = time.time(), time.monotonic()
        try:
            finished = subprocess.run(command, capture_output=True, stdin=subprocess.DEVNULL, timeout=timeout_s)
            result["exit_code"] = finished.returncode
            stdout, stderr = finished.stdout, finished.stderr
        except subprocess.TimeoutExpired as expired:
            result["exit_code"], result["hung"] = None, True
            stdout, stderr = expired.stdout or b"", expired.stderr or b""
        except OSError as error:
            result["exit_code"] = None
            stdout, stderr = b"", ("cannot run %s on %s: %s\n" % (naowalk, result["node"], error)).encode()
        result["finished"], result["wall_s"] = time.time(), time.monotonic() - start
        result["stdout"] = stdout.decode(errors="replace")
        result["stderr"] = stderr.decode(errors="replace")
        summary_path = os.path.join(folder, "summary.json")
        if result["exit_code"] in (0, 1) and os.path.isfile(summary_path):
            with open(summary_path) as stream:
                result["summary"] = stream.read()
        if keep_log and result["exit_code"] in (0, 1) and os.path.isfile(log_path):
            with open(log_path, "rb") as stream:
                result["log"] = stream.read()
        return result
