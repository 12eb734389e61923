"""tools/fuzz: its argument checks (one line, exit 2, before any install or build). Fuzzing itself
needs clang and minutes; the suite replays every harness's corpus and crashes instead
(tests/fuzz, test_fuzz_NAME)."""
import glob
import os

from conftest import ROOT, run_tool

NAMES = sorted(os.path.basename(path)[:-len("_fuzz.cpp")]
               for path in glob.glob(os.path.join(ROOT, "tests", "fuzz", "*_fuzz.cpp")))


def _assert_one_line(result, *words):
    assert result.returncode == 2, (result.returncode, result.stdout, result.stderr)
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("tools/fuzz: "), result.stderr
    for word in words:
        assert word in lines[0], lines[0]


def test_every_harness_has_a_seed_corpus_and_a_crash_folder():
    assert {"urdf", "mesh", "lcm_log", "config"} <= set(NAMES)
    for name in NAMES:
        assert os.listdir(os.path.join(ROOT, "tests", "fuzz", "corpus", name)), name
        assert os.path.isdir(os.path.join(ROOT, "tests", "fuzz", "crashes", name)), name


def test_bad_arguments_give_one_line():
    _assert_one_line(run_tool("fuzz", timeout=60), "usage", *NAMES)
    _assert_one_line(run_tool("fuzz", "nosuch", timeout=60), "nosuch", *NAMES)
    _assert_one_line(run_tool("fuzz", "urdf", "ten", timeout=60), "SECONDS", "ten")
    _assert_one_line(run_tool("fuzz", "urdf", "10", "more", timeout=60), "usage")
