"""Shared fixtures of the tools' tests: paths of the checkout and build, a synthetic walk log
written with the generated Python types, a helper to run the tools/ scripts as a user would, the
real `naowalk walk` (tests that need it skip, saying why, while build/naowalk has no walk) and a
real Ray cluster of two one-CPU nodes on this machine (ray_cluster.py)."""
import json
import os
import subprocess
import sys

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BUILD = os.environ.get("NAOWALK_BUILD") or os.path.join(ROOT, "build")
for path in (os.path.join(ROOT, "tools"), os.path.join(BUILD, "python"), os.path.dirname(__file__)):
    if path not in sys.path:
        sys.path.insert(0, path)

import synthetic_walk  # noqa: E402  (needs the paths above)
from ray_cluster import RayCluster  # noqa: E402

NAOWALK = os.path.join(BUILD, "naowalk")


def run_tool(name, *args, timeout=1800):
    """Runs tools/<name> ARGS as a subprocess; returns the CompletedProcess (text output)."""
    env = dict(os.environ, NAOWALK_BUILD=BUILD)
    env.pop("NAOWALK_BIN", None)
    return subprocess.run([os.path.join(ROOT, "tools", name), *map(str, args)], cwd=ROOT, env=env,
                          capture_output=True, text=True, timeout=timeout)


def assert_refused(result, tool, *words):
    """A tools/<tool> run that refused its arguments: exit 2, nothing on stdout, no traceback, one
    stderr line "tools/<tool>: ..." holding every one of words."""
    assert result.returncode == 2, (result.returncode, result.stdout, result.stderr)
    assert result.stdout == ""
    assert "Traceback" not in result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("tools/%s: " % tool), result.stderr
    for word in words:
        assert word in lines[0], lines[0]


@pytest.fixture(scope="session")
def synthetic_log(tmp_path_factory):
    """(path, truth) of the synthetic walk log (tests/tools/synthetic_walk.py)."""
    path = str(tmp_path_factory.mktemp("synthetic") / "walk.lcmlog")
    return path, synthetic_walk.write(path)


def walk_unavailable_reason():
    """None if build/naowalk has a walk subcommand, else why not. CLI11 answers `naowalk walk
    --help` with the top-level help and exit code 0 when there is no walk subcommand, so the help
    must also show the walk's --steps and --log."""
    if not os.access(NAOWALK, os.X_OK):
        return "%s is not built" % NAOWALK
    probe = subprocess.run([NAOWALK, "walk", "--help"], capture_output=True, text=True, timeout=60)
    if probe.returncode != 0 or "--steps" not in probe.stdout or "--log" not in probe.stdout:
        return ("build/naowalk has no walk subcommand yet (`naowalk walk --help` exits %d without the walk's "
                "--steps and --log)" % probe.returncode)
    return None


@pytest.fixture(scope="session")
def naowalk_walk():
    """The path of build/naowalk; skips the test while it has no `walk` subcommand."""
    reason = walk_unavailable_reason()
    if reason:
        pytest.skip(reason)
    return NAOWALK


@pytest.fixture(scope="session")
def short_walk(naowalk_walk, tmp_path_factory):
    """A real 2-step walk of the ideal robot (exact, current sensors, so the tools' estimates can
    be checked against the truth exactly): (log path, summary dict, exit code)."""
    out = tmp_path_factory.mktemp("short_walk")
    log = out / "walk.lcmlog"
    walk = subprocess.run([naowalk_walk, "walk", "--steps", "2", "--seed", "1", "--robot", "ideal",
                           "--log", str(log), "--out", str(out), "--quiet"], capture_output=True, text=True, timeout=900)
    assert walk.returncode in (0, 1), walk.stderr
    with open(out / "summary.json") as stream:
        return str(log), json.load(stream), walk.returncode


@pytest.fixture(scope="session")
def ray_cluster(naowalk_walk, tmp_path_factory):
    """A Ray head and one worker node (one CPU each) on 127.0.0.1, stopped after the tests."""
    cluster = RayCluster(BUILD, str(tmp_path_factory.mktemp("ray_cluster"))).start()
    yield cluster
    cluster.stop()
