"""Ruckig trajectories within the Panda's limits, checked before anything moves.

One trajectory per segment (Ruckig's intermediate waypoints call a cloud service in the community
build, so they are not used). The community Ruckig does not enforce position limits: the sampled
trajectory and its position extrema are checked against them here.
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from anypart.robot.errors import LimitViolation
from anypart.robot.panda import A_MAX, J_MAX, Q_MAX, Q_MIN, V_MAX, validate_q

CONTROL_DT_S = 1.0 / 240.0  # the simulator's step; a real Panda streams at 1 kHz


@dataclass
class Trajectory:
    t: np.ndarray  # (N,) s
    q: np.ndarray  # (N, 7) rad
    qd: np.ndarray  # (N, 7) rad/s
    qdd: np.ndarray  # (N, 7) rad/s^2
    duration: float  # s

    def validate(self, dynamics_factor: float = 1.0) -> None:
        """Reject NaN and any sample outside the position, velocity or acceleration limits."""
        for name, arr in (("q", self.q), ("qd", self.qd), ("qdd", self.qdd)):
            if not np.isfinite(arr).all():
                raise LimitViolation(f"trajectory {name} contains NaN or inf")
        if np.any(self.q < Q_MIN - 1e-6) or np.any(self.q > Q_MAX + 1e-6):
            raise LimitViolation("trajectory leaves the joint position limits")
        if np.any(np.abs(self.qd) > V_MAX * dynamics_factor * 1.001 + 1e-9):
            raise LimitViolation("trajectory exceeds the joint velocity limits")
        if np.any(np.abs(self.qdd) > A_MAX * dynamics_factor * 1.001 + 1e-9):
            raise LimitViolation("trajectory exceeds the joint acceleration limits")


def reversed_trajectory(traj: Trajectory) -> Trajectory:
    """The same path traced backwards in the same time: positions reversed, velocities negated (accelerations keep
    their sign), so every sample is one that was checked."""
    return Trajectory(traj.t[-1] - traj.t[::-1], traj.q[::-1].copy(), -traj.qd[::-1], traj.qdd[::-1].copy(),
                      traj.duration)


def plan(q_start: np.ndarray, q_goal: np.ndarray, dynamics_factor: float = 0.2,
         dt: float = CONTROL_DT_S) -> Trajectory:
    """A time-optimal, jerk-limited, rest-to-rest trajectory from q_start to q_goal.

    ``dynamics_factor`` scales libfranka's velocity, acceleration and jerk limits (0 < f <= 1).
    """
    from ruckig import InputParameter, Result, Ruckig, Trajectory as RTrajectory

    if not 0 < dynamics_factor <= 1:
        raise ValueError("dynamics_factor must lie in (0, 1]")
    q0, q1 = validate_q(q_start), validate_q(q_goal)
    otg = Ruckig(7)
    inp = InputParameter(7)
    inp.current_position, inp.target_position = q0.tolist(), q1.tolist()
    inp.current_velocity = inp.current_acceleration = [0.0] * 7
    inp.target_velocity = inp.target_acceleration = [0.0] * 7
    inp.max_velocity = (V_MAX * dynamics_factor).tolist()
    inp.max_acceleration = (A_MAX * dynamics_factor).tolist()
    inp.max_jerk = (J_MAX * dynamics_factor).tolist()
    traj = RTrajectory(7)
    res = otg.calculate(inp, traj)
    if res not in (Result.Working, Result.Finished):
        raise LimitViolation(f"Ruckig could not plan this segment ({res})")
    for i, ext in enumerate(traj.position_extrema):  # not enforced by the community Ruckig
        if ext.min < Q_MIN[i] - 1e-6 or ext.max > Q_MAX[i] + 1e-6:
            raise LimitViolation(f"joint {i + 1} would reach [{ext.min:.4f}, {ext.max:.4f}] rad, "
                                 f"outside [{Q_MIN[i]:.4f}, {Q_MAX[i]:.4f}]")
    T = traj.duration
    ts = np.arange(0.0, T + dt, dt)
    ts[-1] = T
    q, qd, qdd = (np.zeros((len(ts), 7)) for _ in range(3))
    for k, t in enumerate(ts):
        p, v, a = traj.at_time(float(t))
        q[k], qd[k], qdd[k] = p, v, a
    out = Trajectory(ts, q, qd, qdd, float(T))
    out.validate(dynamics_factor)
    return out


def plan_through(qs: list[np.ndarray], dynamics_factor: float = 0.2, dt: float = CONTROL_DT_S) -> Trajectory:
    """Rest-to-rest :func:`plan` segments through the configurations ``qs`` in order, as one trajectory (the arm
    stops at each: the community Ruckig plans no intermediate waypoints). For a Cartesian line whose joint-space
    chord leaves the line: its IK solutions a few cm apart."""
    if len(qs) < 2:
        raise ValueError("plan_through needs at least two configurations")
    parts = [plan(a, b, dynamics_factor, dt) for a, b in zip(qs[:-1], qs[1:])]
    t, q, qd, qdd, t0 = [parts[0].t[:1]], [parts[0].q[:1]], [parts[0].qd[:1]], [parts[0].qdd[:1]], 0.0
    for p in parts:  # each part's first sample is the previous part's last (both at rest): kept once
        t.append(p.t[1:] + t0)
        q.append(p.q[1:])
        qd.append(p.qd[1:])
        qdd.append(p.qdd[1:])
        t0 += p.duration
    return Trajectory(np.concatenate(t), np.concatenate(q), np.concatenate(qd), np.concatenate(qdd), float(t0))
