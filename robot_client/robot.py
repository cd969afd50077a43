"""The robot seam: one interface for the simulated Panda and a real one, chosen by name through a small factory.

Trials, the demo and open-loop benchmarks execute through :class:`Robot`; nothing above it knows which
robot it drives. Every trajectory handed to :meth:`Robot.execute` has already passed the executor's IK,
limit and collision checks (``anypart.robot.executor``); a robot executes that geometry and nothing else.

    robot = make_robot(SimRobotConfig())                        # pybullet, for tests and trials
    robot = make_robot(FrankyRobotConfig(host="172.16.0.2", capture=my_camera))   # a real Panda (franky)

Like lerobot's ``make_robot_from_config``: a config dataclass per robot (one comment per field) and a factory
that imports each robot's library only when that robot is made.
"""
from __future__ import annotations

import time
from dataclasses import dataclass
from typing import Any, Callable, Protocol

import numpy as np

from anypart.robot.motion import Trajectory
from anypart.hand import MAX_OPENING_M


class Robot(Protocol):
    def q(self) -> np.ndarray: ...  # the arm's joint positions, rad (7,)

    def capture(self) -> dict: ...  # rgb (H x W x 3 uint8), depth (H x W float32, m), K, T_base_cam (4 x 4)

    def execute(self, traj: Trajectory) -> None: ...  # a checked joint trajectory, from the current q

    def open_gripper(self, width_m: float = MAX_OPENING_M) -> None: ...

    def close_gripper(self, force_n: float = 70.0) -> None: ...  # both fingers together, N

    def hold(self, duration_s: float) -> None: ...  # keep the current command for this long, s

    def gripper_width(self) -> float: ...  # the fingers' opening now, m (the hand's own sensor)

    # the wrist force-torque sensor, tared with the hand empty: the load the hand carries, [F (3) N, M (3) N m],
    # base frame, the moment about the TCP (anypart.robot.probe); None: the robot has no such sensor
    def wrench(self) -> np.ndarray | None: ...


@dataclass
class SimRobotConfig:
    type: str = "sim"
    world: Any = None  # an existing anypart.robot.sim.SimWorld; None: a new one
    seed: int = 0  # the new world's seed (ignored with ``world``)


@dataclass(frozen=True)
class WristSensorNoise:
    """The simulated wrist force-torque sensor's white noise, per reading (a 6-axis wrist sensor of the
    ATI Mini45 / Bota class resolves 0.05 N and 0.002 N m; a Panda's own joint-torque estimate does not: below)."""

    force_n: float = 0.05  # standard deviation of each force component, N
    torque_nm: float = 0.002  # ... of each moment component, N m


@dataclass
class FrankyRobotConfig:
    type: str = "franky"
    host: str = ""  # the robot's FCI address
    capture: Callable[[], dict] | None = None  # the user's camera: returns Robot.capture()'s dict (hand-eye calibrated)
    # the user's wrist force-torque sensor: returns Robot.wrench()'s 6 numbers (tared, base frame, moment about the
    # TCP). None: no sensor, so no probe lift (libfranka's O_F_ext_hat_K, estimated from the joint torques, has a
    # noise floor of several newtons: too coarse to weigh a 0.3 kg object's torque about the closing axis)
    wrench: Callable[[], np.ndarray] | None = None
    dynamics_factor: float = 0.2  # franky's relative dynamics factor (velocity, acceleration, jerk), 0-1
    waypoint_dt_s: float = 0.05  # spacing of the streamed waypoints along a checked trajectory, s
    gripper_speed_m_s: float = 0.05  # finger speed for open and close, m/s


class SimRobot:
    """The simulated Panda of :class:`anypart.robot.sim.SimWorld` (position control streamed at 240 Hz)."""

    def __init__(self, world=None, seed: int = 0, wrist_noise: WristSensorNoise | None = WristSensorNoise(),
                 rng: np.random.Generator | None = None):
        if world is None:
            from anypart.robot.sim import SimWorld

            world = SimWorld(seed=seed)
        self.world = world
        self.wrist_noise = wrist_noise  # None: the robot has no wrist force-torque sensor
        self.rng = rng if rng is not None else np.random.default_rng(seed)

    def q(self) -> np.ndarray:
        return self.world.q()

    def capture(self) -> dict:
        return self.world.capture()

    def execute(self, traj: Trajectory) -> None:
        traj.validate()
        self.world.follow(traj.q)

    def open_gripper(self, width_m: float = MAX_OPENING_M) -> None:
        self.world.set_gripper(width_m)

    def close_gripper(self, force_n: float = 70.0) -> None:
        self.world.close_gripper(force_n=force_n / 2.0)  # the simulator's finger motors take force per finger

    def hold(self, duration_s: float) -> None:
        self.world.settle(int(round(duration_s * 240)))

    def gripper_width(self) -> float:
        return self.world.finger_opening()

    def wrench(self) -> np.ndarray | None:
        if self.wrist_noise is None:
            return None
        n = self.wrist_noise
        sd = np.array([n.force_n] * 3 + [n.torque_nm] * 3)
        return self.world.hand_load() + self.rng.normal(0.0, 1.0, 6) * sd


class FrankyRobot:
    """A real Panda through franky (``pip install anypart[franky]``).

    :meth:`execute` streams the checked trajectory: waypoints every ``waypoint_dt_s`` along it, each with the
    trajectory's own joint velocity there, ending at rest on its last sample, so franky's motion generator
    joins points of the checked path instead of planning its own path to the goal.
    """

    def __init__(self, config: FrankyRobotConfig):
        import franky  # optional dependency

        if not config.host:
            raise ValueError("FrankyRobotConfig.host (the robot's FCI address) is required")
        self.config = config
        self._franky = franky
        self.arm = franky.Robot(config.host)
        self.arm.relative_dynamics_factor = config.dynamics_factor
        self.gripper = franky.Gripper(config.host)

    def q(self) -> np.ndarray:
        return np.asarray(self.arm.current_joint_state.position, dtype=np.float64)

    def capture(self) -> dict:
        if self.config.capture is None:
            raise RuntimeError("FrankyRobotConfig.capture (the camera) is not set")
        return self.config.capture()

    def waypoints(self, traj: Trajectory) -> list[tuple[np.ndarray, np.ndarray]]:
        """(position rad, velocity rad/s) samples of the checked trajectory that are streamed, last at rest."""
        dt = float(traj.t[1] - traj.t[0]) if len(traj.t) > 1 else self.config.waypoint_dt_s
        step = max(1, int(round(self.config.waypoint_dt_s / dt)))
        idx = list(range(step, len(traj.q) - 1, step)) + [len(traj.q) - 1]
        return [(traj.q[i], traj.qd[i] if i < len(traj.q) - 1 else np.zeros(7)) for i in idx]

    def execute(self, traj: Trajectory) -> None:
        traj.validate(self.config.dynamics_factor)
        if np.abs(self.q() - traj.q[0]).max() > 1e-3:
            raise RuntimeError("the trajectory does not start at the arm's current joint positions")
        f = self._franky
        motion = f.JointWaypointMotion([f.JointWaypoint(f.JointState(position=q.tolist(), velocity=v.tolist()))
                                        for q, v in self.waypoints(traj)])
        self.arm.move(motion)

    def open_gripper(self, width_m: float = MAX_OPENING_M) -> None:
        self.gripper.move(width_m, self.config.gripper_speed_m_s)

    def close_gripper(self, force_n: float = 70.0) -> None:
        self.gripper.grasp(0.0, self.config.gripper_speed_m_s, force_n, epsilon_outer=MAX_OPENING_M)

    def hold(self, duration_s: float) -> None:
        time.sleep(duration_s)

    def gripper_width(self) -> float:
        return float(self.gripper.width)  # franky's Gripper.width: the current finger opening, m

    def wrench(self) -> np.ndarray | None:
        if self.config.wrench is None:
            return None
        w = np.asarray(self.config.wrench(), dtype=np.float64).reshape(-1)
        if w.shape != (6,) or not np.isfinite(w).all():
            raise RuntimeError(f"the wrist sensor returned {w!r}, not 6 finite numbers")
        return w


def make_robot(config: SimRobotConfig | FrankyRobotConfig) -> Robot:
    """The robot a config describes; each robot's library is imported only here, when it is made."""
    if config.type == "sim":
        return SimRobot(config.world, config.seed)
    if config.type == "franky":
        return FrankyRobot(config)
    raise ValueError(f"unknown robot type {config.type!r} (sim or franky)")
