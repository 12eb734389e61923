"""tools/bench: its argument checks (one line, exit 2, before any build) and one fast benchmark run
through it (bench_lipm, ~3 s; built by tools/bench if the build does not have it yet)."""
import glob
import os
import re
import subprocess

from conftest import BUILD, ROOT, assert_refused, run_tool

NAMES = sorted(re.sub(r"_bench\.(cpp|py)$", "", os.path.basename(path))
               for pattern in ("*_bench.cpp", "*_bench.py")
               for path in glob.glob(os.path.join(ROOT, "tests", "bench", pattern)))


def _labels(text):
    """The lines of a benchmark's output with every number blanked and spaces collapsed: numbers, and so
    the padding that aligns them in columns, vary run to run."""
    blanked = (re.sub(r"[-+]?\d+(\.\d+)?(e[-+]?\d+)?", "#", line) for line in text.strip().splitlines())
    return [" ".join(line.split()) for line in blanked]


def test_an_unknown_name_gives_one_line_naming_it_and_the_valid_names():
    assert "lipm" in NAMES and "sim" in NAMES and "ray" in NAMES
    result = run_tool("bench", "nosuch", timeout=60)
    assert_refused(result, "bench", "nosuch", *NAMES)
    assert_refused(run_tool("bench", "lipm", "nosuch", timeout=60), "bench", "nosuch")


def test_flags_go_after_dashdash_to_a_single_name():
    assert_refused(run_tool("bench", "--steps", "3", timeout=60), "bench", "--steps", "--")
    assert_refused(run_tool("bench", "lipm", "sim", "--", "--steps", "3", timeout=60), "bench", "single")
    assert_refused(run_tool("bench", "--", "--steps", "3", timeout=60), "bench", "single")


def test_lipm_runs_under_the_machine_line_and_its_header():
    result = run_tool("bench", "lipm", timeout=300)
    assert result.returncode == 0, (result.stdout, result.stderr)
    lines = result.stdout.splitlines()
    machine = lines[0]
    assert machine.startswith("machine: %d cores, " % len(os.sched_getaffinity(0))), machine
    assert re.search(r"load average \d+\.\d+ \d+\.\d+ \d+\.\d+$", machine), machine
    with open("/proc/cpuinfo") as stream:
        models = re.findall(r"^model name\s*: (.*)$", stream.read(), re.MULTILINE)
    if models:
        assert models[0] in machine, machine
    assert lines.count("=== bench_lipm ===") == 1 and sum(l.startswith("machine:") for l in lines) == 1
    body = "\n".join(lines[lines.index("=== bench_lipm ===") + 1:])
    direct = subprocess.run([os.path.join(BUILD, "tests", "bench", "bench_lipm")], capture_output=True,
                            text=True, timeout=120)
    assert direct.returncode == 0, direct.stdout
    assert _labels(body) == _labels(direct.stdout)
    assert "Sample, defaults" in body and re.search(r"\b0 allocations", body)
