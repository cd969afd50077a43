"""The robot seam: one Robot interface, made by name from a config; the franky backend streams the checked
trajectory (tested against a stand-in of franky's Python API: Robot, Gripper, JointWaypointMotion,
JointWaypoint, JointState), and the simulated robot executes a checked plan."""
from __future__ import annotations

import sys
import types

import numpy as np
import pytest

from anypart.robot.motion import plan
from anypart.robot.panda import Q_READY
from anypart.robot.robot import FrankyRobot, FrankyRobotConfig, SimRobot, SimRobotConfig, make_robot


@pytest.fixture
def fake_franky(monkeypatch):
    calls = []

    class JointState:
        def __init__(self, position, velocity=None):
            self.position, self.velocity = list(position), list(velocity or [0.0] * 7)

    class JointWaypoint:
        def __init__(self, target):
            self.target = target

    class JointWaypointMotion:
        def __init__(self, waypoints):
            self.waypoints = waypoints

    class Robot:
        def __init__(self, host):
            self.host, self.relative_dynamics_factor = host, 1.0
            self.current_joint_state = JointState(Q_READY.tolist())

        def move(self, motion):
            calls.append(("move", motion))
            self.current_joint_state = motion.waypoints[-1].target

    class Gripper:
        def __init__(self, host):
            pass

        def move(self, width, speed):
            calls.append(("open", width, speed))

        def grasp(self, width, speed, force, epsilon_outer):
            calls.append(("grasp", width, speed, force, epsilon_outer))

    mod = types.SimpleNamespace(JointState=JointState, JointWaypoint=JointWaypoint,
                                JointWaypointMotion=JointWaypointMotion, Robot=Robot, Gripper=Gripper)
    monkeypatch.setitem(sys.modules, "franky", mod)
    return calls


def test_franky_streams_the_checked_trajectory(fake_franky):
    robot = make_robot(FrankyRobotConfig(host="192.0.2.1", dynamics_factor=0.2, waypoint_dt_s=0.05))
    assert isinstance(robot, FrankyRobot) and robot.arm.relative_dynamics_factor == 0.2
    goal = Q_READY + np.array([0.4, -0.2, 0.1, 0.3, 0.0, 0.2, -0.3])
    traj = plan(Q_READY, goal, 0.2)
    robot.execute(traj)
    (_, motion), = [c for c in fake_franky if c[0] == "move"]
    pts = np.array([w.target.position for w in motion.waypoints])
    vel = np.array([w.target.velocity for w in motion.waypoints])
    assert len(pts) >= int(traj.duration / 0.05) - 1, "not a jump to the last point"
    # every waypoint is a sample of the checked trajectory, with its velocity; the last is the goal, at rest
    for p, v in zip(pts[:-1], vel[:-1]):
        k = int(np.argmin(np.linalg.norm(traj.q - p, axis=1)))
        assert np.allclose(traj.q[k], p) and np.allclose(traj.qd[k], v)
    assert np.allclose(pts[-1], goal, atol=1e-6) and np.allclose(vel[-1], 0)
    gaps = np.diff(np.concatenate([[Q_READY], pts]), axis=0)
    assert np.abs(gaps).max() < 0.06, "waypoints too far apart to keep the checked path"
    robot.open_gripper()
    robot.close_gripper(70.0)
    assert ("open", 0.08, 0.05) in fake_franky and any(c[0] == "grasp" and c[3] == 70.0 for c in fake_franky)


def test_franky_refuses_a_trajectory_from_elsewhere(fake_franky):
    robot = make_robot(FrankyRobotConfig(host="192.0.2.1"))
    traj = plan(Q_READY + 0.1, Q_READY + 0.2, 0.2)
    with pytest.raises(RuntimeError, match="current joint positions"):
        robot.execute(traj)
    assert not [c for c in fake_franky if c[0] == "move"]


def test_franky_reads_the_cells_wrist_sensor_or_says_it_has_none(fake_franky):
    """The wrench comes from the cell's own sensor callable, validated; without one the robot has no reading (the
    probe then decides by its camera alone), never libfranka's joint-torque estimate."""
    assert make_robot(FrankyRobotConfig(host="192.0.2.1")).wrench() is None
    robot = make_robot(FrankyRobotConfig(host="192.0.2.1", wrench=lambda: [0.1, 0.0, -2.5, 0.01, 0.12, 0.0]))
    np.testing.assert_allclose(robot.wrench(), [0.1, 0.0, -2.5, 0.01, 0.12, 0.0])
    broken = make_robot(FrankyRobotConfig(host="192.0.2.1", wrench=lambda: [0.0, np.nan]))
    with pytest.raises(RuntimeError, match="6 finite"):
        broken.wrench()


def test_make_robot_by_name(fake_franky):
    with pytest.raises(ValueError, match="unknown robot type"):
        make_robot(SimRobotConfig(type="ur5"))
    with pytest.raises(ValueError, match="host"):
        make_robot(FrankyRobotConfig())


def test_the_simulated_robot_executes_a_checked_trajectory():
    robot = make_robot(SimRobotConfig())
    assert isinstance(robot, SimRobot)
    try:
        robot.world.reset_arm(Q_READY)
        goal = Q_READY + np.array([0.2, 0.1, 0.0, 0.2, 0.0, -0.1, 0.2])
        robot.execute(plan(robot.q(), goal, 0.2))
        assert np.abs(robot.q() - goal).max() < 0.02
        robot.open_gripper()
        robot.hold(0.5)
        assert abs(robot.world.finger_opening() - 0.08) < 0.005
    finally:
        robot.world.close()
