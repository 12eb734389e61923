"""tools/capabilities with real balance walks of build/naowalk on the ideal robot (pushes tried up
to 0.5 N s to keep it short): the table and capabilities.json hold what the walks' own summaries
and logs say, the push lands in the middle of a single support, and bad flags are refused with one
line."""
import json
import os

import naowalk
import pytest

from conftest import assert_refused, run_tool
from naowalk_tools import capabilities, logreader


@pytest.mark.parametrize("flags, words", [
    (["--robot", "real"], ["--robot must be nao, ideal or both", "real"]),
    (["--jobs", "0"], ["--jobs must be >= 1"]),
    (["--max-impulse", "0.1"], ["--max-impulse must be in [0.25, 10] N s"]),
])
def test_bad_flags_are_refused(flags, words):
    assert_refused(run_tool("capabilities", *flags), "capabilities", *words)


def _summary(folder):
    with open(os.path.join(folder, "summary.json")) as stream:
        return json.load(stream)


def test_the_table_holds_what_the_walks_measured(naowalk_walk, tmp_path):
    out = tmp_path / "capabilities"
    done = run_tool("capabilities", "--robot", "ideal", "--max-impulse", "0.5", "--out", out)
    assert done.returncode == 0, done.stderr
    assert "| forward, 20 steps | >= 0.25 m/s |" in done.stdout
    with open(out / "capabilities.json") as stream:
        (row,) = json.load(stream)
    assert row["robot"] == "ideal"
    walks = out / "ideal"
    forward = _summary(walks / "forward")
    assert forward["controller"] == "balance"
    assert row["forward"]["speed_mps"] == forward["speed_mps"]
    assert row["forward"]["fell"] == forward["fell"]
    assert "%.3f m/s" % forward["speed_mps"] in done.stdout
    assert row["cycle_us_median"] == forward["cycle_us_median"] > 0
    assert row["path"]["error_m"] == _summary(walks / "path")["path_error_m"]
    assert abs(_summary(walks / "path")["path_end_yaw_rad"] - 1.5708) < 0.01  # a 90 degree turn
    turning = _summary(walks / "turning")
    assert row["turning"]["rate_radps"] == pytest.approx(
        abs(capabilities.turned(str(walks / "turning"))) / turning["walk_time_s"])

    # The push is centred in the single support of step PUSH_STEP of the unpushed walk.
    state = logreader.read_log(str(walks / "push_base" / "walk.lcmlog")).state
    t = state.t - state.t[0]
    single = ((state.array("step") == capabilities.PUSH_STEP)
              & (state.array("phase") == naowalk.walk_state_t.PHASE_SINGLE_SUPPORT))
    middle = row["push_time_s"] + capabilities.PUSH_DURATION_S / 2
    assert t[single][0] <= row["push_time_s"] and middle + capabilities.PUSH_DURATION_S / 2 <= t[single][-1] + 0.02
    for direction, result in row["pushes"].items():
        required = capabilities.PUSHES[direction][1]
        pushed = _summary(walks / ("push_%s_%.2f" % (direction, required)))
        assert result["survived_required"] == (not pushed["fell"])
        truth = logreader.read_log(str(walks / ("push_%s_%.2f" % (direction, required)) / "walk.lcmlog")).truth
        force = truth.array("push_force_W")
        assert abs(force[:, :2]).max() == pytest.approx(required / capabilities.PUSH_DURATION_S, rel=1e-3)
        # The largest: the last impulse survived before the first fall, in increasing order.
        tried = sorted({0.25, 0.5, required})
        fell = [_summary(walks / ("push_%s_%.2f" % (direction, j)))["fell"] for j in tried]
        expected = 0.0
        for j, down in zip(tried, fell):
            if down:
                break
            expected = j
        assert result["largest_ns"] == expected
