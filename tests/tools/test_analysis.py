"""naowalk_tools.analysis against the ground truth the synthetic walk was built from."""
import math

import numpy as np

from naowalk_tools import analysis, logreader

import synthetic_walk


def test_quaternions_give_rotations():
    yaw = 0.3
    R = analysis.quaternion_to_matrix([math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)])
    assert np.allclose(R, [[math.cos(yaw), -math.sin(yaw), 0], [math.sin(yaw), math.cos(yaw), 0], [0, 0, 1]])
    q = np.random.default_rng(5).normal(size=(20, 4))
    R = analysis.quaternion_to_matrix(q)
    assert np.allclose(R @ np.swapaxes(R, -1, -2), np.eye(3), atol=1e-12)
    assert np.allclose(np.linalg.det(R), 1.0)


def test_world_cop_recovered_through_the_support_frame(synthetic_log):
    path, truth = synthetic_log
    _, cop, cop_gt, polygons = analysis.cop_world(logreader.read_log(path))
    assert np.allclose(cop, truth["cop_W"], atol=1e-9)
    assert np.allclose(cop_gt, truth["cop_gt_W"], atol=1e-9)
    assert len(polygons) == truth["cycles"]


def test_walking_cycles_are_the_planned_steps(synthetic_log):
    path, truth = synthetic_log
    log = logreader.read_log(path)
    assert np.array_equal(analysis.walking_mask(log), truth["walking"])
    stats = analysis.margin_stats(log)
    walking_margin = truth["margin"][truth["walking"]]
    assert stats["measured"]["n"] == truth["walking"].sum()
    assert stats["measured"]["min"] == walking_margin.min()
    assert np.isclose(stats["measured"]["p5"], np.percentile(walking_margin, 5))
    error = walking_margin - truth["margin_gt"][truth["walking"]]
    assert np.isclose(stats["error"]["rms"], np.sqrt(np.mean(error ** 2)))
    assert np.isclose(stats["error"]["max_over"], error.max())


def test_swing_joint_follows_the_leg_that_is_not_supporting(synthetic_log):
    path, truth = synthetic_log
    log = logreader.read_log(path)
    _, commanded_error, reference_error = analysis.tracking_errors(log, "swing:AnklePitch")
    left, right = synthetic_walk.JOINTS.index("LAnklePitch"), synthetic_walk.JOINTS.index("RAnklePitch")
    column = np.where(truth["support_foot"] == 0, right, left)
    rows = np.arange(truth["cycles"])
    assert np.allclose(commanded_error, truth["q_commanded"][rows, column] - truth["q_measured"][rows, column])
    assert np.allclose(reference_error, truth["q_reference"][rows, column] - truth["q_measured"][rows, column])
    assert len(set(column)) == 2  # both legs swing in the walk
    _, hip_error, _ = analysis.tracking_errors(log, "LHipRoll")
    hip = synthetic_walk.JOINTS.index("LHipRoll")
    assert np.allclose(hip_error, truth["q_commanded"][:, hip] - truth["q_measured"][:, hip])


def test_single_support_spans(synthetic_log):
    path, _ = synthetic_log
    spans = analysis.single_support_spans(logreader.read_log(path))
    assert len(spans) == synthetic_walk.STEPS
    for start, end in spans:
        assert abs((end - start) - synthetic_walk.TS) <= 0.02 + 1e-9
