"""The tools on real walks of build/naowalk (skipped, with the reason, while it has no walk):
a short walk read and plotted, a sweep over two values, and reproduce --quick (both robots side by side,
and one robot)."""
import csv
import json
import os
import re

import numpy as np

from conftest import run_tool
from lcm_fields import expected_columns
from naowalk_tools import analysis, logreader
from png_check import assert_plot_png

CHANNEL_TYPES = {"NAOWALK_PARAMS": "walk_params_t", "NAOWALK_STATE": "walk_state_t",
                 "NAOWALK_STABILITY": "stability_t", "NAOWALK_TIMING": "controller_timing_t",
                 "NAOWALK_TRUTH": "sim_truth_t"}


def test_reader_finds_every_channel_of_a_short_walk(short_walk):
    path, summary, _ = short_walk
    log = logreader.read_log(path)
    counts = log.counts()
    assert counts["NAOWALK_PARAMS"] == 1 and log.params.steps == 2 == summary["steps_planned"]
    utime = log.state.utime
    duration_s = (utime[-1] - utime[0]) / 1e6
    for name in ("NAOWALK_STATE", "NAOWALK_STABILITY", "NAOWALK_TIMING", "NAOWALK_TRUTH"):
        assert np.array_equal(log.channels[name].utime, utime), name
        assert abs(counts[name] - duration_s * 50) <= 1, (name, counts[name], duration_s)
    assert np.all(np.diff(utime) == 20000)
    assert log.state.array("q_measured").shape == (len(log.state), 12)


def test_pose_tracking_puts_the_truth_in_the_support_frame(short_walk):
    log = logreader.read_log(short_walk[0])
    pose = analysis.pose_tracking(log)
    assert len(pose["t"]) == len(log.state) > 50
    for part in (0, 1):
        # Exact encoders: forward kinematics of the measured angles is where the simulation has them.
        assert np.abs(pose["truth"][part] - pose["estimated"][part]).max() < 1e-6
        # The plan is followed to millimetres, not exactly.
        error = np.abs(pose["truth"][part] - pose["planned"][part])
        assert 1e-5 < error.max() < 0.02


def test_plots_and_csv_of_a_short_walk(short_walk, tmp_path):
    path, _, _ = short_walk
    result = run_tool("plot", path, "--out", tmp_path, "--csv")
    assert result.returncode == 0, result.stderr
    for name in ("margin.png", "cop.png", "tracking.png", "pose.png", "timing.png"):
        assert_plot_png(os.path.join(tmp_path, name))
    log = logreader.read_log(path)
    counts = {"num_joints": 12, "num_aos_points": max(log.stability.array("num_aos_points"))}
    for channel, type_name in CHANNEL_TYPES.items():
        with open(os.path.join(tmp_path, channel + ".csv"), newline="") as stream:
            rows = list(csv.reader(stream))
        assert rows[0] == expected_columns(type_name, counts), channel
        assert len(rows) - 1 == len(log.channels[channel])


def test_sweep_over_two_values(naowalk_walk, tmp_path):
    result = run_tool("sweep", "--param", "sx=0.03,0.035", "--steps", "2", "--out", tmp_path)
    assert result.returncode == 0, result.stderr
    assert "2/2" in result.stderr  # the progress bar reached the end
    runs = sorted(os.listdir(tmp_path / "runs"))
    assert runs == ["sx=0.03", "sx=0.035"]
    for run in runs:
        assert os.path.getsize(tmp_path / "runs" / run / "walk.lcmlog") > 0
        assert os.path.isfile(tmp_path / "runs" / run / "summary.json")
        assert logreader.read_log(str(tmp_path / "runs" / run / "walk.lcmlog")).params.sx in (0.03, 0.035)
    with open(tmp_path / "sweep.csv", newline="") as stream:
        rows = list(csv.DictReader(stream))
    assert [row["value"] for row in rows] == ["0.03", "0.035"]
    assert all(row["steps_planned"] == "2" and row["outcome"] in ("walked", "fell") for row in rows)
    assert_plot_png(str(tmp_path / "margin.png"))


ROBOTS = ("nao", "ideal")
VERDICTS = ("**yes**", "**no**", "**n/a**", "—")


def _findings_rows(report):
    """The cells of the findings table's rows."""
    return [[cell.strip() for cell in line.strip().strip("|").split("|")]
            for line in report.splitlines() if re.match(r"^\| \d\d \|", line)]


def test_reproduce_quick_writes_a_report_with_its_figures(naowalk_walk, tmp_path):
    result = run_tool("reproduce", "--quick", "--out", tmp_path)
    assert result.returncode == 0, result.stderr
    with open(tmp_path / "REPORT.md") as stream:
        report = stream.read()
    images = re.findall(r"!\[[^\]]*\]\(([^)]+)\)", report)
    for number in range(10, 25):
        assert "## Figure %d:" % number in report
    for robot in ROBOTS:
        assert ({"fig%d_%s.png" % (n, robot) for n in range(10, 25)} | {"fig_ground_truth_%s.png" % robot}
                <= set(images))
    for image in images:
        assert_plot_png(str(tmp_path / image))
    rows = _findings_rows(report)
    assert len(rows) >= 20
    for cells in rows:
        # Figure, finding, rule, what each robot's runs found, then each robot's two verdicts.
        assert len(cells) == 3 + 3 * len(ROBOTS), cells
        assert all(cell in VERDICTS for cell in cells[-4:]), cells


def test_reproduce_puts_the_robots_side_by_side(naowalk_walk, tmp_path):
    result = run_tool("reproduce", "--quick", "--figures", "10,22", "--out", tmp_path)
    assert result.returncode == 0, result.stderr
    with open(tmp_path / "REPORT.md") as stream:
        report = stream.read()
    header = next(line for line in report.splitlines() if line.startswith("| Figure |"))
    assert [cell.strip() for cell in header.strip("|").split("|")][3:] == [
        "nao: simulation found", "ideal: simulation found", "nao: measured", "nao: ground truth",
        "ideal: measured", "ideal: ground truth"]
    rows = _findings_rows(report)
    assert [cells[0] for cells in rows] == ["10", "10", "22"]
    tallies = {}
    for robot, first in zip(ROBOTS, (5, 7)):
        match = re.search(r"^- %s: (\d+) yes, (\d+) no, (\d+) n/a\.$" % robot, report, re.M)
        assert match, robot
        tallies[robot] = [int(n) for n in match.groups()]
        # The counts are those of the robot's own verdict columns.
        words = [cells[first] if cells[first] != "—" else cells[first + 1] for cells in rows]
        assert tallies[robot] == [words.count("**%s**" % word) for word in ("yes", "no", "n/a")], robot
        assert "### %s" % robot in report and "fig10_%s.png" % robot in report
    # Each robot's runs ran that robot, in its own folder.
    for robot in ROBOTS:
        runs = sorted(os.listdir(tmp_path / "runs" / robot))
        assert runs == ["baseline", "fsr-filter=off_fsr-noise=0.5", "fsr-noise=0.5"]
        for run in runs:
            with open(tmp_path / "runs" / robot / run / "command.txt") as stream:
                command = stream.read().split()
            assert [command[i + 1] for i, flag in enumerate(command) if flag == "--robot"] == [robot], command
            assert logreader.read_log(str(tmp_path / "runs" / robot / run / "walk.lcmlog")).params.robot == robot
    # The FSR CoP table has a row per robot with the standard walk's summary values.
    section = report.split("## FSR CoP against the contact CoP", 1)[1].split("\n## ", 1)[0]
    with open(tmp_path / "runs.csv", newline="") as stream:
        rows = list(csv.DictReader(stream))
    assert sorted((row["robot"], row["run"]) for row in rows) == sorted(
        (robot, run) for robot in ROBOTS for run in ("baseline", "fsr-filter=off_fsr-noise=0.5", "fsr-noise=0.5"))
    for robot in ROBOTS:
        baseline = next(row for row in rows if row["robot"] == robot and row["run"] == "baseline")
        with open(tmp_path / "runs" / robot / "baseline" / "summary.json") as stream:
            summary = json.load(stream)
        values = ["%.1f mm" % (round(summary[key] * 1e3, 1) + 0.0) for key in (
            "cop_error_mean_m", "cop_error_single_support_mean_m", "cop_error_double_support_mean_m")]
        assert "| %s | %s |" % (robot, " | ".join(values)) in section, (robot, section)
        assert float(baseline["cop_error_mean_m"]) == summary["cop_error_mean_m"]


def test_reproduce_with_one_robot(naowalk_walk, tmp_path):
    result = run_tool("reproduce", "--quick", "--figures", "22", "--robots", "ideal", "--out", tmp_path)
    assert result.returncode == 0, result.stderr
    with open(tmp_path / "REPORT.md") as stream:
        report = stream.read()
    assert "ideal: measured | ideal: ground truth |" in report and "nao:" not in report
    assert re.search(r"^- ideal: \d+ yes, \d+ no, \d+ n/a\.$", report, re.M)
    assert os.listdir(tmp_path / "runs") == ["ideal"]
