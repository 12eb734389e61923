"""A synthetic naowalk log written with the generated Python LCM types: a walk-shaped 50 Hz
sequence (standing, STEPS steps with double and single support, standing) on all four channels,
with the world-frame ground truth the tools must recover kept beside it.

Seeded (numpy default_rng): the same call writes the same bytes."""
import math

import lcm
import naowalk
import numpy as np

CYCLE_US = 20000
STEPS, TS, TD = 4, 0.8, 0.4
STAND_S = 0.5
Z_EPS = 0.01
JOINTS = [side + joint for side in "LR" for joint in
          ("HipYawPitch", "HipRoll", "HipPitch", "KneePitch", "AnklePitch", "AnkleRoll")]
# FSR positions in the left sole frame (x forward, y left), m; the right foot mirrors y.
FSR_LEFT = np.array([[0.070, 0.030], [0.070, -0.023], [-0.030, 0.030], [-0.030, -0.019]])
FSR_RIGHT = FSR_LEFT * np.array([1.0, -1.0])
STEP_LENGTH, FOOT_Y, LIFT = 0.04, 0.05, 0.02
# The LCM constants the messages carry: the generated types' own (lcmtypes/naowalk/*.lcm).
STATE, STABILITY = naowalk.walk_state_t, naowalk.stability_t
LEFT, RIGHT = STATE.FOOT_LEFT, STATE.FOOT_RIGHT
# Index of each foot's first sensor in stability_t.fsr (LFsr* then RFsr*, four each).
FSR_FIRST = {LEFT: 0, RIGHT: 4}


def _other(foot):
    return RIGHT if foot == LEFT else LEFT


def _support(step):
    """The support foot of a step: the left one in the first step, then alternating."""
    return LEFT if step % 2 == 0 else RIGHT


def _yaw_quaternion(yaw):
    return np.array([math.cos(yaw / 2), 0.0, 0.0, math.sin(yaw / 2)])


def _rot(yaw):
    c, s = math.cos(yaw), math.sin(yaw)
    return np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def _quaternion_of(R):
    w = math.sqrt(max(0.0, 1.0 + R[0, 0] + R[1, 1] + R[2, 2])) / 2
    return np.array([w, (R[2, 1] - R[1, 2]) / (4 * w), (R[0, 2] - R[2, 0]) / (4 * w),
                     (R[1, 0] - R[0, 1]) / (4 * w)])


def _hull(points):
    """Convex hull, counter-clockwise (Andrew's monotone chain)."""
    pts = sorted(map(tuple, points))

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return np.array(lower[:-1] + upper[:-1])


def _margin(point, polygon):
    """Signed distance to the edges of a convex CCW polygon, > 0 inside (min over edge lines)."""
    best = math.inf
    for a, b in zip(polygon, np.roll(polygon, -1, axis=0)):
        edge = b - a
        best = min(best, (edge[0] * (point[1] - a[1]) - edge[1] * (point[0] - a[0])) / np.linalg.norm(edge))
    return best


def write(path, seed=3):
    """Writes the synthetic log to path; returns the truth: counts, per-cycle arrays (world CoP,
    margins, support foot, joint angles) and the largest AoS vertex count."""
    rng = np.random.default_rng(seed)
    log = lcm.EventLog(path, "w", overwrite=True)

    params = naowalk.walk_params_t()
    params.sx, params.sy, params.ts, params.td = STEP_LENGTH / 2, FOOT_Y, TS, TD
    params.zc, params.zm, params.y_off, params.g, params.steps = 0.30, LIFT, 0.016, 9.81, STEPS
    params.control_period, params.dt, params.ik_method = 0.02, 0.001, "lm"
    params.ik_joint_limits, params.speed_fraction, params.measure = True, 0.5, True
    params.z_eps, params.angles_source, params.fsr_filter = Z_EPS, "reference", True
    params.fsr_noise, params.fsr_range, params.seed = 0.0, 0.0, seed
    params.fsr_nonlinearity, params.fsr_hysteresis = 0.0, 0.0
    params.encoders = "exact"
    params.solver, params.solver_iterations, params.friction = "naowalk", 20, 0.9
    params.self_collision = True
    params.urdf, params.version = "urdf/nao.urdf", "synthetic"
    log.write_event(0, "NAOWALK_PARAMS", params.encode())

    step_s = TS + TD
    walk_s = STEPS * step_s
    cycles = int(round((2 * STAND_S + walk_s) / 0.02))
    feet = {LEFT: np.array([0.0, FOOT_Y]), RIGHT: np.array([0.0, -FOOT_Y])}  # foot -> world x y
    truth = {name: [] for name in ("cop_W", "cop_gt_W", "margin", "margin_gt", "support_foot",
                                   "q_commanded", "q_reference", "q_measured", "walking")}
    max_aos = 0
    last_step = -1
    for k in range(cycles):
        utime = k * CYCLE_US
        t = k * 0.02
        tw = t - STAND_S
        step = -1 if tw < 0 else min(int(tw // step_s), STEPS)
        tau = tw - step * step_s if 0 <= step < STEPS else 0.0
        support = _support(step) if 0 <= step < STEPS else LEFT
        swing = _other(support)
        if step != last_step and 0 <= step < STEPS and last_step >= 0:
            moved = _other(_support(last_step))
            feet[moved] = feet[moved] + np.array([STEP_LENGTH * 2, 0.0])
        last_step = step
        single = 0 <= step < STEPS and TD / 2 <= tau < TD / 2 + TS
        s = (tau - TD / 2) / TS if single else 0.0
        swing_xy = feet[swing] + np.array([2 * STEP_LENGTH * s, 0.0]) if single else feet[swing]
        swing_z = LIFT * math.sin(math.pi * s) if single else 0.0

        # Support-sole frame in the world (small yaw drift), the torso above it.
        yaw_S = 0.02 * math.sin(0.7 * t)
        R_WS, p_WS = _rot(yaw_S), np.array([feet[support][0], feet[support][1], 0.0])
        p_WT = np.array([0.5 * (feet[0][0] + feet[1][0]) + 0.01 * math.sin(t),
                         0.02 * math.sin(math.pi * tw / step_s) if step >= 0 else 0.0, 0.30])
        R_WT = _rot(0.01 * math.cos(t))
        R_ST, p_ST = R_WS.T @ R_WT, R_WS.T @ (p_WT - p_WS)

        def to_S(xy_W):
            return (R_WS.T @ (np.array([xy_W[0], xy_W[1], 0.0]) - p_WS))[:2]
        support_fsr = FSR_LEFT if support == LEFT else FSR_RIGHT
        swing_fsr = FSR_LEFT if swing == LEFT else FSR_RIGHT
        fsr_S = np.zeros((8, 3))
        fsr_W_support = np.array([feet[support] + p for p in support_fsr])
        fsr_W_swing = np.array([swing_xy + p for p in swing_fsr])
        for i in range(4):
            fsr_S[FSR_FIRST[support] + i, :2] = to_S(fsr_W_support[i])
            fsr_S[FSR_FIRST[swing] + i, :2] = to_S(fsr_W_swing[i])
            fsr_S[FSR_FIRST[swing] + i, 2] = swing_z
        on_support = [FSR_FIRST[support] <= i < FSR_FIRST[support] + 4 for i in range(8)]
        on_ground = np.array([1 if (on_support[i] or fsr_S[i, 2] < Z_EPS) else 0 for i in range(8)],
                             dtype=np.int8)
        aos = _hull(fsr_S[on_ground == 1, :2])
        max_aos = max(max_aos, len(aos))

        # CoP: over the support foot in single support, moving between the feet otherwise.
        centre_support = feet[support] + np.array([0.02, 0.0])
        centre_swing = swing_xy + np.array([0.02, 0.0])
        if not 0 <= step < STEPS:
            weight = 0.5
        elif tau < TD / 2:
            weight = 0.5 + 0.5 * math.sin(math.pi * tau / TD)
        elif single:
            weight = 1.0
        else:
            weight = 0.5 + 0.5 * math.cos(math.pi * (tau - TD / 2 - TS) / TD)
        cop_gt_W = weight * centre_support + (1 - weight) * centre_swing
        cop_W = cop_gt_W + rng.normal(0.0, 0.002, 2)
        cop_S, cop_gt_S = to_S(cop_W), to_S(cop_gt_W)
        margin, margin_gt = _margin(cop_S, aos), _margin(cop_gt_S, aos)

        forces = np.where(on_ground == 1, 10.0, 0.3) + rng.normal(0.0, 0.05, 8)
        phase = (STATE.PHASE_SINGLE_SUPPORT if single else
                 STATE.PHASE_DOUBLE_SUPPORT if 0 <= step < STEPS else STATE.PHASE_STAND)
        step_kind = (STATE.STEP_INITIAL if step <= 0 else
                     STATE.STEP_FINAL if step >= STEPS - 1 else STATE.STEP_NORMAL)
        q_commanded = np.array([0.3 * math.sin(2 * math.pi * t / step_s + j) for j in range(12)])
        q_reference = np.array([0.3 * math.sin(2 * math.pi * (t - 0.02) / step_s + j) for j in range(12)])
        q_measured = np.array([0.3 * math.sin(2 * math.pi * (t - 0.04) / step_s + j) for j in range(12)])

        state = naowalk.walk_state_t()
        state.utime, state.step, state.step_kind = utime, step, step_kind
        state.phase, state.t_step, state.support_foot = phase, tau, support
        state.num_joints, state.joint_names = 12, list(JOINTS)
        state.q_reference, state.q_commanded, state.q_measured = list(q_reference), list(q_commanded), list(q_measured)
        state.p_S_torso_ref, state.q_S_torso_ref = list(p_ST), [1.0, 0.0, 0.0, 0.0]
        state.p_S_torso, state.q_S_torso = list(p_ST), list(_quaternion_of(R_ST))
        swing_S = R_WS.T @ (np.array([swing_xy[0], swing_xy[1], swing_z]) - p_WS)
        state.p_S_swing_ref, state.q_S_swing_ref = list(swing_S), [1.0, 0.0, 0.0, 0.0]
        state.p_S_swing, state.q_S_swing = list(swing_S), [1.0, 0.0, 0.0, 0.0]
        state.p_W_torso, state.q_W_torso = list(p_WT), list(_quaternion_of(R_WT))
        state.ik_failures = 0

        stability = naowalk.stability_t()
        stability.utime, stability.support_foot = utime, support
        stability.status = STABILITY.STATUS_STABLE if margin > 0 else STABILITY.STATUS_UNSTABLE
        stability.fsr, stability.fsr_on_ground = list(forces), list(int(v) for v in on_ground)
        stability.fsr_S = [list(row) for row in fsr_S]
        stability.cop_S, stability.cop_gt_S, stability.zmp_S = list(cop_S), list(cop_gt_S), list(cop_gt_S)
        stability.num_aos_points, stability.aos_S = len(aos), [list(p) for p in aos]
        stability.margin, stability.margin_gt = margin, margin_gt

        timing = naowalk.controller_timing_t()
        timing.utime = utime
        timing.lipm_us, timing.ik_us = 0.5 + 0.1 * rng.random(), 12.0 + 4.0 * rng.random()
        timing.measure_us = 2.0 + 0.5 * rng.random()
        timing.cycle_us = timing.lipm_us + timing.ik_us + timing.measure_us + 0.3
        timing.ik_method, timing.ik_converged, timing.ik_status = "lm", True, "converged"
        timing.ik_iterations, timing.ik_residual = int(rng.integers(2, 6)), 1e-7 * rng.random()

        for channel, message in (("NAOWALK_STATE", state), ("NAOWALK_STABILITY", stability),
                                 ("NAOWALK_TIMING", timing)):
            log.write_event(utime, channel, message.encode())
        for name, value in (("cop_W", cop_W), ("cop_gt_W", cop_gt_W), ("margin", margin),
                            ("margin_gt", margin_gt), ("support_foot", support),
                            ("q_commanded", q_commanded), ("q_reference", q_reference),
                            ("q_measured", q_measured), ("walking", 0 <= step < STEPS)):
            truth[name].append(value)
    log.close()
    result = {name: np.array(values) for name, values in truth.items()}
    result.update(cycles=cycles, max_aos=max_aos,
                  counts={"NAOWALK_PARAMS": 1, "NAOWALK_STATE": cycles, "NAOWALK_STABILITY": cycles,
                          "NAOWALK_TIMING": cycles,
                          "NAOWALK_TRUTH": 0,  # no ground truth: a log like a real robot's
                          "NAOWALK_BALANCE": 0})  # the paper's walk
    return result
