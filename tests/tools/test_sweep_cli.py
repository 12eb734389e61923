"""tools/sweep's argument checks (no walk needed: they come before any walk runs)."""
import pytest

from conftest import assert_refused, run_tool
from naowalk_tools import sweep
from naowalk_tools.errors import ToolError


def test_param_parsing():
    assert sweep.parse_param("y_off=0.014,0.016") == ("y-off", ["0.014", "0.016"])
    assert sweep.parse_param("--ik=lm,nr") == ("ik", ["lm", "nr"])
    assert sweep.value_flags("measure", "off") == ["--no-measure"]
    assert sweep.value_flags("sx", "-0.01") == ["--sx", "-0.01"]
    for bad in ("sx", "sx=", "sx=1,,2", "sx=1,1", "log=a,b", "Sx!=1"):
        with pytest.raises(ToolError):
            sweep.parse_param(bad)


def test_bad_arguments_give_one_clear_line(tmp_path):
    assert_refused(run_tool("sweep", "--param", "sx", "--out", tmp_path), "sweep", "NAME=v1,v2")
    assert_refused(run_tool("sweep", "--param", "sx=0.03,0.04", "--log", "x.lcmlog", "--out", tmp_path), "sweep", "--log")
    assert_refused(run_tool("sweep", "--param", "sx=0.03,0.04", "--sx", "0.02", "--out", tmp_path), "sweep", "--sx")


def test_an_executable_without_walk_gives_one_clear_line(tmp_path):
    assert_refused(run_tool("sweep", "--param", "sx=0.03,0.04", "--naowalk", "/bin/false", "--out", tmp_path), "sweep",
                     "/bin/false", "walk")
