"""A finished run's outcome as the tools report it (runner.RunResult, experiments.outcome): a run
whose physics diverged is "diverged" with its reason, not a fall or a walk, and ranks as a fall."""
import json
import types

from naowalk_tools import experiments, runner


def _result(tmp_path, exit_code, summary, stderr=""):
    (tmp_path / "stderr.txt").write_text(stderr)
    if summary is not None:
        (tmp_path / "summary.json").write_text(json.dumps(summary))
    return runner.RunResult(types.SimpleNamespace(name="run"), str(tmp_path), exit_code, 1.0)


def test_a_diverged_run_is_reported_with_its_reason(tmp_path):
    reason = "simulation diverged at t = 0.13 s: link l_ankle is 21 mm deep in the ground (limit 20 mm)"
    result = _result(tmp_path, 1, {"fell": False, "diverged": True, "divergence": reason},
                     "naowalk: " + reason + "\n")
    assert result.outcome == "diverged" and result.error == reason
    run = experiments.RunData("a", result, None)
    assert run.fell and run.diverged
    assert experiments.outcome(types.SimpleNamespace(log=object(), diverged=True, fell=True, result=result)) \
        == "diverged (%s)" % reason


def test_a_fall_and_a_walk_keep_their_outcomes(tmp_path):
    assert _result(tmp_path, 1, {"fell": True, "diverged": False, "divergence": ""}).outcome == "fell"
    assert _result(tmp_path, 0, {"fell": False, "diverged": False, "divergence": ""}).outcome == "walked"
    assert _result(tmp_path, 2, None, "naowalk: --sx must be ...\n").outcome == "bad input"
