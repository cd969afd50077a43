"""Robot backends behind one interface: ``sim`` (pybullet, used by the tests) and ``franky`` (a real Panda).

Registered by name like the model backends; ``franky`` imports its library only when chosen.
"""
from __future__ import annotations

from typing import Protocol

import numpy as np

from anypart.backend import Registry
from anypart.robot.motion import Trajectory


class Robot(Protocol):
    def q(self) -> np.ndarray: ...  # rad (7,)

    def capture(self) -> dict: ...  # rgb, depth (m), K, T_base_cam

    def execute(self, traj: Trajectory) -> None: ...

    def open_gripper(self, width_m: float = 0.08) -> None: ...

    def close_gripper(self, force_n: float = 20.0) -> None: ...


class SimRobot:
    """The simulated Panda of :class:`anypart.robot.sim.SimWorld`."""

    def __init__(self, world=None, **kw):
        from anypart.robot.sim import SimWorld

        self.world = world or SimWorld(**kw)

    def q(self):
        return self.world.q()

    def capture(self):
        return self.world.capture()

    def execute(self, traj: Trajectory) -> None:
        traj.validate()
        self.world.follow(traj.q)

    def open_gripper(self, width_m: float = 0.08) -> None:
        self.world.set_gripper(width_m)
        self.world.settle(60)

    def close_gripper(self, force_n: float = 20.0) -> None:
        self.world.close_gripper(force_n=force_n)


class FrankyRobot:
    """A real Panda through franky (``pip install anypart[franky]``); not testable without a robot.

    The camera is the user's: pass ``capture`` returning the same dict as the simulator's
    (rgb, depth in metres, K, T_base_cam from the hand-eye calibration).
    """

    def __init__(self, host: str, capture=None, dynamics_factor: float = 0.2):
        import franky  # noqa: F401  (optional dependency)

        self._franky = franky
        self.arm = franky.Robot(host)
        self.arm.relative_dynamics_factor = dynamics_factor
        self.gripper = franky.Gripper(host)
        self._capture = capture

    def q(self):
        return np.asarray(self.arm.current_joint_state.position)

    def capture(self):
        if self._capture is None:
            raise RuntimeError("FrankyRobot needs a capture() callable for its camera")
        return self._capture()

    def execute(self, traj: Trajectory) -> None:
        traj.validate()
        self.arm.move(self._franky.JointMotion(traj.q[-1].tolist()))

    def open_gripper(self, width_m: float = 0.08) -> None:
        self.gripper.move(width_m, 0.05)

    def close_gripper(self, force_n: float = 20.0) -> None:
        self.gripper.grasp(0.0, 0.05, force_n, epsilon_outer=0.08)


ROBOTS = Registry("robot")
ROBOTS.register("sim", SimRobot, "pybullet", "simulated Panda (pybullet)")
ROBOTS.register("franky", FrankyRobot, "franky", "real Panda through franky")
