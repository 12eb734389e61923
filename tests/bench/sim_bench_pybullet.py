#!/usr/bin/env python3
"""The peer of bench_sim: the same urdf/nao.urdf standing in pybullet (PyPI), same physics step,
solver iterations, residual threshold and friction, every joint under pybullet's position control
at the URDF effort limits, RHipYawPitch geared to LHipYawPitch. Prints median microseconds per
pybullet.stepSimulation() as "median_us <value>".

Run by bench_sim (tests/bench/sim_bench.cpp, which writes the standing pose); by hand:
  build/venv/bin/python tests/bench/sim_bench_pybullet.py --urdf urdf/nao.urdf \
      --pose build/sim_bench_pose.txt
"""
import argparse
import statistics
import time

import pybullet as p


def read_pose(path):
    """Torso pose (position, quaternion x y z w) and joint angles by name from bench_sim."""
    torso, joints = None, {}
    with open(path) as f:
        for line in f:
            fields = line.split()
            if fields[0] == "torso":
                values = [float(x) for x in fields[1:]]
                torso = (values[:3], values[3:])
            elif fields[0] == "joint":
                joints[fields[1]] = float(fields[2])
    return torso, joints


def main():
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--urdf", default="urdf/nao.urdf")
    parser.add_argument("--pose", required=True)
    parser.add_argument("--dt", type=float, default=1e-3)
    parser.add_argument("--iterations", type=int, default=20)
    parser.add_argument("--residual", type=float, default=1e-7)
    parser.add_argument("--friction", type=float, default=0.9)
    parser.add_argument("--steps", type=int, default=5000)
    parser.add_argument("--warmup", type=int, default=200)
    args = parser.parse_args()

    p.connect(p.DIRECT)
    p.setGravity(0, 0, -9.81)
    p.setPhysicsEngineParameter(fixedTimeStep=args.dt, numSubSteps=0,
                                numSolverIterations=args.iterations,
                                solverResidualThreshold=args.residual)
    ground_shape = p.createCollisionShape(p.GEOM_BOX, halfExtents=[50, 50, 0.5])
    ground = p.createMultiBody(0, ground_shape, basePosition=[0, 0, -0.5])
    p.changeDynamics(ground, -1, lateralFriction=args.friction)

    flags = p.URDF_USE_INERTIA_FROM_FILE
    if hasattr(p, "URDF_MERGE_FIXED_LINKS"):
        flags |= p.URDF_MERGE_FIXED_LINKS  # the sole, FSR and IMU frames, as naowalk does
    robot = p.loadURDF(args.urdf, flags=flags)

    (torso_pos, torso_orn), angles = read_pose(args.pose)
    # pybullet's base frame is the torso's inertial frame: place that.
    dynamics = p.getDynamicsInfo(robot, -1)
    base_pos, base_orn = p.multiplyTransforms(torso_pos, torso_orn, dynamics[3], dynamics[4])
    p.resetBasePositionAndOrientation(robot, base_pos, base_orn)

    index, efforts = {}, {}
    for j in range(p.getNumJoints(robot)):
        info = p.getJointInfo(robot, j)
        if info[2] != p.JOINT_REVOLUTE:
            continue
        name = info[1].decode()
        index[name] = j
        efforts[name] = info[10]
        p.resetJointState(robot, j, angles[name])
    for link in range(-1, p.getNumJoints(robot)):
        p.changeDynamics(robot, link, lateralFriction=1.0)  # combined with the ground: friction

    # No default velocity motors; RHipYawPitch follows LHipYawPitch through a gear.
    all_joints = list(index.values())
    p.setJointMotorControlArray(robot, all_joints, p.VELOCITY_CONTROL, forces=[0] * len(all_joints))
    gear = p.createConstraint(robot, index["LHipYawPitch"], robot, index["RHipYawPitch"],
                              p.JOINT_GEAR, [0, 0, 1], [0, 0, 0], [0, 0, 0])
    p.changeConstraint(gear, gearRatio=-1, maxForce=100)
    driven = [name for name in index if name != "RHipYawPitch"]
    p.setJointMotorControlArray(robot, [index[n] for n in driven], p.POSITION_CONTROL,
                                targetPositions=[angles[n] for n in driven],
                                forces=[efforts[n] for n in driven])

    for _ in range(args.warmup):
        p.stepSimulation()
    durations = []
    for _ in range(args.steps):
        t0 = time.perf_counter_ns()
        p.stepSimulation()
        durations.append((time.perf_counter_ns() - t0) / 1e3)
    torso_z = p.getBasePositionAndOrientation(robot)[0][2]
    mimic = (p.getJointState(robot, index["LHipYawPitch"])[0]
             - p.getJointState(robot, index["RHipYawPitch"])[0])
    print(f"pybullet {p.getAPIVersion()}: {p.getNumJoints(robot)} joints, "
          f"base height after {args.steps * args.dt:.1f} s {torso_z:.4f} m, "
          f"HipYawPitch difference {mimic:.2e} rad")
    print(f"median_us {statistics.median(durations):.3f}")


if __name__ == "__main__":
    main()
