"""tools/fuzz: its argument checks (one line, exit 2, before any install or build). Fuzzing itself
needs clang and minutes; the suite replays every harness's corpus and crashes instead
(tests/fuzz, test_fuzz_NAME)."""
import glob
import os

from conftest import ROOT, assert_refused, run_tool

NAMES = sorted(os.path.basename(path)[:-len("_fuzz.cpp")]
               for path in glob.glob(os.path.join(ROOT, "tests", "fuzz", "*_fuzz.cpp")))


def test_every_harness_has_a_seed_corpus_and_a_crash_folder():
    assert {"urdf", "mesh", "lcm_log", "config"} <= set(NAMES)
    for name in NAMES:
        assert os.listdir(os.path.join(ROOT, "tests", "fuzz", "corpus", name)), name
        assert os.path.isdir(os.path.join(ROOT, "tests", "fuzz", "crashes", name)), name


def test_bad_arguments_give_one_line():
    assert_refused(run_tool("fuzz", timeout=60), "fuzz", "usage", *NAMES)
    assert_refused(run_tool("fuzz", "nosuch", timeout=60), "fuzz", "nosuch", *NAMES)
    assert_refused(run_tool("fuzz", "urdf", "ten", timeout=60), "fuzz", "SECONDS", "ten")
    assert_refused(run_tool("fuzz", "urdf", "10", "more", timeout=60), "fuzz", "usage")
