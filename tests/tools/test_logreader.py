"""naowalk_tools.logreader on the synthetic log, and on files that are not complete LCM logs."""
import lcm
import naowalk
import numpy as np
import pytest

from naowalk_tools import logreader
from naowalk_tools.errors import ToolError

import synthetic_walk


def test_every_channel_with_its_count(synthetic_log):
    path, truth = synthetic_log
    log = logreader.read_log(path)
    assert log.counts() == truth["counts"]
    assert log.other_channels == {}
    assert log.params.steps == synthetic_walk.STEPS and log.params.ik_method == "lm"


def test_fifty_hertz_utimes_shared_by_the_cycle_channels(synthetic_log):
    path, truth = synthetic_log
    log = logreader.read_log(path)
    want = np.arange(truth["cycles"]) * synthetic_walk.CYCLE_US
    for channel in (log.state, log.stability, log.timing):
        assert np.array_equal(channel.utime, want)
        assert np.allclose(np.diff(channel.t), 0.02)


def test_arrays_have_the_lcm_shapes_and_values(synthetic_log):
    path, truth = synthetic_log
    log = logreader.read_log(path)
    n = truth["cycles"]
    assert log.state.array("q_measured").shape == (n, 12)
    assert log.state.array("q_W_torso").shape == (n, 4)
    assert log.stability.array("fsr_S").shape == (n, 8, 3)
    assert log.stability.array("margin").shape == (n,)
    assert list(log.state.array("joint_names")[0]) == synthetic_walk.JOINTS
    assert np.array_equal(log.stability.array("margin"), truth["margin"])
    assert np.array_equal(log.state.array("q_commanded"), truth["q_commanded"])
    aos = log.stability.column("aos_S")
    assert [len(p) for p in aos] == list(log.stability.array("num_aos_points"))
    assert max(len(p) for p in aos) == truth["max_aos"]
    with pytest.raises(ValueError):
        log.stability.array("aos_S")  # the polygon size changes between cycles
    with pytest.raises(KeyError):
        log.stability.array("no_such_field")


def _bytes(path):
    with open(path, "rb") as stream:
        return stream.read()


@pytest.mark.parametrize("cut", [1, 27, 100])
def test_a_log_cut_inside_an_event_is_truncated(synthetic_log, tmp_path, cut):
    path, _ = synthetic_log
    data = _bytes(path)
    broken = tmp_path / "cut.lcmlog"
    broken.write_bytes(data[:len(data) - cut])
    with pytest.raises(ToolError, match="truncated or damaged"):
        logreader.read_log(str(broken))


def test_garbage_after_the_events_is_found(synthetic_log, tmp_path):
    path, _ = synthetic_log
    broken = tmp_path / "tail.lcmlog"
    broken.write_bytes(_bytes(path) + b"\x00" * 40)
    with pytest.raises(ToolError, match="truncated or damaged"):
        logreader.read_log(str(broken))


def test_files_that_are_not_lcm_logs(tmp_path):
    text = tmp_path / "notes.txt"
    text.write_text("this is not an LCM log\n" * 50)
    with pytest.raises(ToolError, match="is not an LCM log"):
        logreader.read_log(str(text))
    empty = tmp_path / "empty.lcmlog"
    empty.write_bytes(b"")
    with pytest.raises(ToolError, match="is empty"):
        logreader.read_log(str(empty))
    with pytest.raises(ToolError, match="does not exist"):
        logreader.read_log(str(tmp_path / "missing.lcmlog"))


def test_an_lcm_log_of_other_channels_or_types(tmp_path):
    other = tmp_path / "other.lcmlog"
    log = lcm.EventLog(str(other), "w", overwrite=True)
    log.write_event(0, "SOMETHING_ELSE", b"\x01\x02\x03")
    log.close()
    with pytest.raises(ToolError, match="without naowalk channels.*SOMETHING_ELSE"):
        logreader.read_log(str(other))

    wrong = tmp_path / "wrong.lcmlog"
    log = lcm.EventLog(str(wrong), "w", overwrite=True)
    log.write_event(0, "NAOWALK_STATE", naowalk.controller_timing_t().encode())
    log.close()
    with pytest.raises(ToolError, match="does not decode as naowalk.walk_state_t"):
        logreader.read_log(str(wrong))
