"""From ranked grasps to a safe motion: IK, Ruckig segments, limit and collision checks, execution.

Pre-grasp 10 cm back along the approach, approach, close, lift 15 cm (success is judged at 10 cm of
clearance above the table, ``outcomes.LIFT_SUCCESS_M``), hold. The approach, probe and lift keep within 2 cm of
their straight lines (where the joint chord between two IK solutions leaves the line, the arm follows the line through
IK solutions 2 cm apart instead); a pre-grasp motion that meets an obstacle goes through the pose 15 cm above the
pre-grasp. With ``probe_m`` the lift is planned in two
checked segments, a probe of ``probe_m`` and the rest, and :func:`execute_plan` asks a probe (the wrist camera
and force-torque sensor, :mod:`anypart.robot.probe`) between them whether to go on; if not, the object is put down and the hand
backs off along its checked approach. Two protocols:

- ``paper``: the top-ranked grasp only (both finger symmetries, which are the same grasp); if it fails
  IK, the joint limits or the collision check, nothing moves and the trial is a kinematics issue.
- ``robust``: ranked candidates are tried in order until one passes IK, the limits and the collision
  check against the robot's own world model; the others are reported with the reason they were skipped.

In both, a grasp whose ``torque_ratio`` exceeds ``max_torque_ratio`` is declined (the object would turn in the
grip and drop) once its plan has passed every check; when no plan is left and a reachable grasp was declined
for its torque the result says ``cannot_hold``: the robot says it cannot hold the part instead of lifting and
dropping it (a grasp it could not reach anyway stays a kinematics issue).

Nothing moves before a whole plan has passed every check. The collision checker is a callable
``check(segment_name, trajectory, opening_m)`` that raises :class:`CollisionDetected`.
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from anypart.grasps import GraspSet
from anypart.robot.errors import CollisionDetected, RobotError
from anypart.robot.motion import Trajectory, plan, plan_through, reversed_trajectory
from anypart.hand import MAX_OPENING_M
from anypart.robot.panda import PandaKinematics

PREGRASP_M = 0.10
MAX_LINE_DEVIATION_M = 0.02  # a straight segment's TCP stays this close to its Cartesian line, m
VIA_RISE_M = 0.15  # a pre-grasp motion that meets an obstacle goes through the pose this far above the pre-grasp, m
LIFT_M = 0.15  # commanded lift, m: above the 10 cm the paper's success rule asks
PROTOCOLS = ("paper", "robust")
# grasps whose torque ratio is above this are declined (see the module docstring). Set on development trials only
# (trained types, seed 0, ground-truth masks, 172 trials): of the executed grasps above 1.5, 10 of 12 slipped; below
# it 14 of 131 did (docs/benchmarks.md, "Holding against the weight"; measured with 46c2b4f's estimate, whose object
# was the 3D cloud's component: the footprint's since db58ef7, the same in aggregate on those trials); with the mass law
# of 9700f5f the same trials, gate off: above 1.5 all 7 slipped
# (docs/results/dev/seed0_trained_single_antipodal_gate_off_mass_law.jsonl)
MAX_TORQUE_RATIO = 1.5
R_FLIP = np.diag([-1.0, -1.0, 1.0, 1.0])  # 180 degrees about the approach axis: the fingers swap


def invalid_grasp(T: np.ndarray, width_m: float) -> str:
    """Why a received grasp cannot be executed ("" when it can): a finite rigid 4 x 4 pose, a width in the hand's range."""
    T = np.asarray(T, dtype=float)
    if T.shape != (4, 4) or not np.isfinite(T).all():
        return "pose is not a finite 4 x 4 transform"
    R = T[:3, :3]
    if not np.allclose(R.T @ R, np.eye(3), atol=1e-4) or np.linalg.det(R) < 0.999 or not np.allclose(T[3], [0, 0, 0, 1]):
        return "pose is not a rigid transform"
    if not (np.isfinite(width_m) and 0.0 <= width_m <= MAX_OPENING_M + 1e-6):
        return f"width {width_m!r} m is outside [0, {MAX_OPENING_M}] m"
    return ""


class _PregraspBlocked(CollisionDetected):
    """The direct motion to the pre-grasp pose met something observed (GraspExecutor.plan_one goes over it)."""


@dataclass
class GraspPlan:
    index: int  # rank of the grasp in the response
    flipped: bool
    T_base_tcp: np.ndarray
    width: float
    segments: dict[str, Trajectory]  # pregrasp, approach, lift


@dataclass
class Skipped:
    index: int
    flipped: bool
    reason: str


@dataclass
class PlanResult:
    plan: GraspPlan | None
    skipped: list[Skipped] = field(default_factory=list)
    cannot_hold: bool = False  # no plan, and a reachable grasp was declined because the object would turn in the grip


class GraspExecutor:
    def __init__(self, kinematics: PandaKinematics, collision_checker=None, dynamics_factor: float = 0.2,
                 pregrasp_m: float = PREGRASP_M, lift_m: float = LIFT_M, max_candidates: int = 10,
                 protocol: str = "robust", max_torque_ratio: float = MAX_TORQUE_RATIO, probe_m: float = 0.0):
        if protocol not in PROTOCOLS:
            raise ValueError(f"protocol must be one of {PROTOCOLS}, got {protocol!r}")
        self.kin = kinematics
        self.check = collision_checker  # callable(segment_name, Trajectory, opening_m); raises CollisionDetected
        self.protocol = protocol
        self.dynamics_factor = dynamics_factor
        self.pregrasp_m = pregrasp_m
        self.lift_m = lift_m
        self.max_candidates = max_candidates
        # a grasp whose torque ratio (the cluster's estimate of the weight's torque about the closing axis over what
        # the pads hold) is above this is declined before anything moves: lifted, it would turn and drop
        if not max_torque_ratio > 0:
            raise ValueError(f"max_torque_ratio must be > 0, got {max_torque_ratio!r}")
        self.max_torque_ratio = float(max_torque_ratio)
        if not 0.0 <= probe_m < lift_m:
            raise ValueError(f"probe_m must be in [0, lift_m), got {probe_m!r}")
        self.probe_m = float(probe_m)  # the lift's first segment, m (0: one segment, no probe)

    def plan_one(self, T_grasp: np.ndarray, q_now: np.ndarray, width_m: float = MAX_OPENING_M) -> dict[str, Trajectory]:
        """Pre-grasp, approach, (probe,) lift to ``T_grasp`` from ``q_now``, every segment checked. Where the direct
        motion to the pre-grasp pose meets something the robot observed, it goes there through the pose
        VIA_RISE_M above it instead (and down along the vertical), as a person lifts a hand over an object."""
        try:
            return self._plan(T_grasp, q_now, width_m, via=False)
        except _PregraspBlocked as e:
            try:
                return self._plan(T_grasp, q_now, width_m, via=True)
            except RobotError as e2:
                raise CollisionDetected(f"{e}; through the pose {VIA_RISE_M * 100:.0f} cm above it: "
                                        f"{type(e2).__name__}: {e2}") from e2

    def _plan(self, T_grasp: np.ndarray, q_now: np.ndarray, width_m: float, via: bool) -> dict[str, Trajectory]:
        T_pre = T_grasp.copy()
        T_pre[:3, 3] -= T_grasp[:3, 2] * self.pregrasp_m  # back along the approach
        T_lift = T_grasp.copy()
        T_lift[2, 3] += self.lift_m  # straight up in the base frame
        if via:
            T_via = T_pre.copy()
            T_via[2, 3] += VIA_RISE_M
            q_via = self.kin.ik(T_via, q_now)
            q_pre = self.kin.ik(T_pre, q_via)
            pregrasp = plan_through([q_now, q_via, q_pre], self.dynamics_factor)
        else:
            q_pre = self.kin.ik(T_pre, q_now)
            pregrasp = plan(q_now, q_pre, self.dynamics_factor)
        segs = {"pregrasp": pregrasp}
        lines = [("approach", T_pre, T_grasp, self.dynamics_factor * 0.5)]
        T_from = T_grasp
        if self.probe_m > 0:
            T_probe = T_grasp.copy()
            T_probe[2, 3] += self.probe_m
            lines.append(("probe", T_grasp, T_probe, self.dynamics_factor * 0.5))
            T_from = T_probe
        lines.append(("lift", T_from, T_lift, self.dynamics_factor * 0.5))
        # the straight-line segments, each from where the one before ends, must stay near their Cartesian line (IK
        # may jump between branches, or the joint chord between two solutions bow away from the line): a segment that
        # leaves it is followed along the line instead, through IK solutions LINE_IK_STEP_M apart (the arm stops at
        # each), and must then keep to it. A segment that still leaves its line refuses the grasp once every IK has
        # been solved (an IK failure is reported first, as before).
        q_from, off_line = q_pre, None
        for name, a, b, factor in lines:
            q_to = self.kin.ik(b, q_from)
            traj = plan(q_from, q_to, factor)
            dev = self._line_deviation(traj, a[:3, 3], b[:3, 3])
            if dev > MAX_LINE_DEVIATION_M:
                qs = self.kin.ik_along_line(a, b, q_from)
                if qs is not None:
                    followed = plan_through([q_from] + qs, factor)
                    dev_followed = self._line_deviation(followed, a[:3, 3], b[:3, 3])
                    if dev_followed <= MAX_LINE_DEVIATION_M:
                        traj, dev, q_to = followed, dev_followed, qs[-1]
            if dev > MAX_LINE_DEVIATION_M and off_line is None:
                off_line = f"{name} leaves its straight line by {dev * 100:.1f} cm"
            segs[name] = traj
            q_from = q_to
        if off_line is not None:
            raise CollisionDetected(off_line)
        if self.check is not None:
            for name, traj in segs.items():
                try:
                    self.check(name, traj, width_m if name in ("probe", "lift") else MAX_OPENING_M)
                except CollisionDetected as e:
                    if name == "pregrasp" and not via:  # plan_one tries the way over it
                        raise _PregraspBlocked(str(e)) from e
                    raise
        return segs

    def _line_deviation(self, traj: Trajectory, a: np.ndarray, b: np.ndarray) -> float:
        ab = b - a
        L = float(np.linalg.norm(ab)) or 1.0
        worst = 0.0
        for q in traj.q[:: max(1, len(traj.q) // 12)]:
            p = self.kin.fk(q)[:3, 3]
            t = np.clip(np.dot(p - a, ab) / L ** 2, 0, 1)
            worst = max(worst, float(np.linalg.norm(p - (a + t * ab))))
        return worst

    def choose(self, grasps_base: GraspSet, q_now: np.ndarray) -> PlanResult:
        """The first ranked grasp (paper: the top one only) that passes validation, IK, the limits and the
        collision check. Nothing the cluster sent is trusted: a pose that is not a finite rigid transform, a
        width outside [0, the hand's opening] or a grasp point where the robot observed nothing (outside its
        world model, or more than 3 cm from any observed surface) is skipped with the reason."""
        out = PlanResult(None)
        n = 1 if self.protocol == "paper" else self.max_candidates
        for i in range(min(len(grasps_base), n)):
            T = grasps_base.poses[i]
            why = invalid_grasp(T, float(grasps_base.widths[i]))
            world = getattr(self.check, "world", None)  # the robot's own world model, when it checks with one
            if not why and world is not None:
                why = world.outside_observed(T[:3, 3])
            ratio = float(grasps_base.torque_ratio[i])
            if not why and not (np.isfinite(ratio) and ratio >= 0.0):
                why = f"torque ratio {ratio!r} is not a finite number >= 0"
            if why:
                out.skipped.append(Skipped(i, False, f"InvalidGrasp: {why}"))
                continue
            too_heavy = ratio > self.max_torque_ratio
            # prefer the symmetry whose closing axis keeps the wrist least rotated from now
            options = [(False, T), (True, T @ R_FLIP)]
            T_now = self.kin.fk(q_now)
            options.sort(key=lambda o: -float(np.dot(o[1][:3, 0], T_now[:3, 0])))
            for flipped, Tg in options:
                try:
                    segs = self.plan_one(Tg, q_now, float(grasps_base.widths[i]))
                except RobotError as e:
                    out.skipped.append(Skipped(i, flipped, f"{type(e).__name__}: {e}"))
                    continue
                if too_heavy:  # reachable, but the object would turn in the grip: declined, nothing moves
                    out.skipped.append(Skipped(i, flipped, f"CannotHold: the weight's torque about the closing axis "
                                                           f"is {ratio:.2f}x what the pads hold (at most "
                                                           f"{self.max_torque_ratio:g})"))
                    out.cannot_hold = True
                    break
                out.plan = GraspPlan(i, flipped, Tg, float(grasps_base.widths[i]), segs)
                out.cannot_hold = False
                return out
        return out


def execute_plan(robot, plan, hold_s: float = 2.0, on_phase=None, probe=None) -> bool:
    """Execute a checked plan through a :class:`anypart.robot.robot.Robot`: open, pre-grasp, approach, close,
    lift, hold; ``on_phase(name)`` is called after each phase. A plan with a "probe" segment stops after it to ask
    ``probe(robot, plan)`` (None: go on) whether to lift on: when it says no, the object is put down (the probe
    reversed), the hand opens and backs out along the approach reversed (phase "put down"), and the
    result is False. True when the lift and hold were executed."""
    phase = on_phase or (lambda name: None)
    robot.open_gripper()
    robot.execute(plan.segments["pregrasp"])
    phase("pre-grasp")
    robot.execute(plan.segments["approach"])
    phase("approach")
    robot.close_gripper()
    phase("close")
    if "probe" in plan.segments:
        robot.execute(plan.segments["probe"])
        if probe is not None and not probe(robot, plan):
            put_down(robot, plan)
            phase("put down")
            return False
        phase("probe")
    robot.execute(plan.segments["lift"])
    robot.hold(hold_s)
    phase("lift + hold")
    return True


def put_down(robot, plan_: GraspPlan) -> None:
    """After a probe: back down the probe's own checked path to the grasp, open, and back out along the approach's
    (both traced backwards: :func:`anypart.robot.motion.reversed_trajectory`)."""
    robot.execute(reversed_trajectory(plan_.segments["probe"]))
    robot.open_gripper()
    robot.execute(reversed_trajectory(plan_.segments["approach"]))
