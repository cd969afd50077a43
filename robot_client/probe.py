"""Weigh and watch before lifting: a short probe lift, decided by the robot from its own wrist sensors.

The cluster's torque ratio comes from the object's mass and centre of mass estimated from what the camera saw; a
thin steel part or a hollow vessel puts either off by several times (``anypart.grasp.quality``), and the object
then turns in the grip and hangs or drops. So after the fingers close the robot lifts ``lift_m`` (2 cm), waits
``dwell_s`` and reads two sensors:

- The wrist camera, compared with its frame at the close: an object held firmly rose with the camera, so its
  surface kept its place in the camera frame. The surface joined to the grasp is aligned between the two frames
  (:func:`anypart.robot.hold.grip_turn`); a rotation about the closing axis of more than ``turn_deg`` is an object
  turning in the grip (or pivoting on its far end, still on the table). A tilt across that axis (a vessel held by
  its rim leans a few degrees and stays) does not count.
- The wrist force-torque sensor (tared with the hand empty; optional): the weight W gives the mass, the moment about
  the TCP the horizontal offset of the centre of mass from it (a vertical force's moment sees no vertical offset,
  and neither does the torque about any closing axis). The torque about the closing axis over what the pads hold
  (``capacity_nm``, as the cluster's :class:`anypart.grasp.quality.GripModel`) is the **measured** torque ratio; above
  ``max_ratio`` the load is not expected to hold through the lift.

Either way the robot lowers the object the 2 cm it lifted it, opens, backs off (``execute_plan``) and chooses
again. After a measured ratio, with the measured mass and centre of mass (:func:`measured_ratios`). After a turn the
reading says little (the table carries part of the object, and which part changes the moment's sign), but what the
wrist camera saw sink (and rise on the other side) is the heavy side (:func:`heavy_side`, :func:`toward_mass`): the
next grasp is taken that side, the farthest that way first (the part allowing). No grasp left: "cannot hold",
without a drop from lift height.

The thresholds were set on development trials only (trained types, seed 0): the lifts that held turned 0.1-3.0
degrees about the closing axis at the probe (vessels tilted up to 15 degrees across it), apart from objects that
turned 4.4-17 degrees and still hung 10 cm clear; the slips turned 3.3-13.3 degrees; the masses measured of objects
held firmly were within 3 % of the truth (docs/benchmarks.md, "Weighing at a probe lift").
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from anypart.hand import GRIP_FORCE_N, LOWEST_OBJECT_FRICTION, PAD_TORSION_RADIUS_M
from anypart.robot.hold import HoldCheckConfig, grip_turn, object_motion

G_M_S2 = 9.81


@dataclass(frozen=True)
class ProbeConfig:
    lift_m: float = 0.02  # the probe lift along the lift's straight line, m
    dwell_s: float = 0.3  # held still before the reading, s (the reading itself averages 0.1 s)
    # the measured torque ratio above which the object is put down again though it did not turn at the probe: the
    # torque the pads hold at 1.5 x the world's lowest friction (the executor's limit on the cluster's estimate)
    max_ratio: float = 1.5
    # the object turned about the closing axis by more than this in the wrist camera (its surface's rigid motion in
    # the hand, anypart.robot.hold.grip_turn), degrees; a tilt across that axis settles and does not count
    turn_deg: float = 3.5
    # the heavy side: the object's pixels whose depth grew (it sank) or shrank (it rose) by more than this, m (the
    # probe lifts 20 mm)
    camera_changed_m: float = 0.005
    camera_above_m: float = 0.005  # the object's pixels: this far above the support plane, joined to the grasp, m
    # after a turn, the next grasp lies at least this much nearer the heavy side, m; those are tried farthest first
    regrasp_shift_m: float = 0.01
    min_weight_n: float = 0.2  # a lighter load weighs too little to place its centre of mass (ratio: 0)
    # the torque about the closing axis the two pads hold, N m: the lowest object friction of the world x the
    # grip force x the pads' torsion radius (anypart.hand; the cluster's GripModel.torque_capacity_nm is the same)
    capacity_nm: float = LOWEST_OBJECT_FRICTION * GRIP_FORCE_N * PAD_TORSION_RADIUS_M

    def validate(self) -> "ProbeConfig":
        if not 0.0 < self.lift_m <= 0.05:
            raise ValueError(f"lift_m must be in (0, 0.05] m, got {self.lift_m!r}")
        if not (self.dwell_s >= 0 and self.regrasp_shift_m >= 0 and min(self.max_ratio, self.turn_deg, self.min_weight_n,
                                                                       self.capacity_nm, self.camera_changed_m) > 0):
            raise ValueError("dwell_s, regrasp_shift_m >= 0; max_ratio, turn_deg, min_weight_n, capacity_nm and "
                             "camera_changed_m > 0")
        return self


@dataclass
class Load:
    """What the wrist sensor read at the probe."""

    mass_kg: float  # the measured weight over g
    com_base_m: np.ndarray | None  # (3,) the centre of mass at the TCP's height, base frame (None: too light)
    torque_tcp_nm: np.ndarray  # (3,) the moment about the TCP in the TCP frame (x, y closing, z approach)
    ratio: float  # |torque about the closing axis| / capacity: the measured torque ratio

    def as_record(self) -> dict:
        return {"mass_kg": round(self.mass_kg, 4), "ratio": round(self.ratio, 3),
                "torque_tcp_nm": [round(float(v), 4) for v in self.torque_tcp_nm],
                "com_base_m": None if self.com_base_m is None else [round(float(v), 4) for v in self.com_base_m]}


def measure_load(wrench: np.ndarray, T_base_tcp: np.ndarray, config: ProbeConfig = ProbeConfig()) -> Load:
    """The load from a wrist reading ``wrench`` = [F (3) N, M (3) N m], base frame, moment about the TCP at
    ``T_base_tcp`` (4 x 4). Raises ValueError on a reading that is not 6 finite numbers."""
    w = np.asarray(wrench, dtype=np.float64).reshape(-1)
    if w.shape != (6,) or not np.isfinite(w).all():
        raise ValueError(f"a wrench is 6 finite numbers, got {wrench!r}")
    F, M = w[:3], w[3:]
    R, p = np.asarray(T_base_tcp, dtype=np.float64)[:3, :3], np.asarray(T_base_tcp, dtype=np.float64)[:3, 3]
    weight = max(0.0, -float(F[2]))  # the load pulls the hand down
    tau = R.T @ M
    com = None
    if weight >= config.min_weight_n:
        # M = r x (0, 0, -W) = (-W r_y, W r_x, 0): the horizontal offset r of the centre of mass from the TCP
        com = p + np.array([M[1] / weight, -M[0] / weight, 0.0])
    return Load(weight / G_M_S2, com, tau, abs(float(tau[1])) / config.capacity_nm)


def measured_ratios(load: Load, poses_base: np.ndarray, shift_m: np.ndarray | None = None,
                    config: ProbeConfig = ProbeConfig()) -> np.ndarray:
    """The torque ratio each grasp (poses (N, 4, 4), base frame) would bear with the measured mass and centre of
    mass (moved by ``shift_m`` where the object has moved since the probe): |((c - p) x m g) . y| / capacity.
    Without a centre of mass (a load too light to place it) every ratio is 0."""
    poses = np.asarray(poses_base, dtype=np.float64).reshape(-1, 4, 4)
    if load.com_base_m is None:
        return np.zeros(len(poses))
    c = load.com_base_m + (np.zeros(3) if shift_m is None else np.asarray(shift_m, dtype=np.float64))
    f = np.array([0.0, 0.0, -load.mass_kg * G_M_S2])
    tau = np.cross(c[None] - poses[:, :3, 3], f[None])
    return np.abs(np.einsum("nj,nj->n", tau, poses[:, :3, 1])) / config.capacity_nm


def heavy_side(motion, T_probe_tcp: np.ndarray) -> np.ndarray | None:
    """From the wrist camera's motion at the probe (:class:`anypart.robot.hold.Motion`), the base-frame direction
    from the probed TCP toward the object's heavy side: an object turning in the grip sinks there (its pixels fell
    behind the hand) and rises on the other side (they came past it). Each group pulls by its pixel count; None
    when the camera saw neither."""
    p0 = np.asarray(T_probe_tcp, dtype=np.float64)[:3, 3]
    d = np.zeros(3)
    if motion is None:
        return None
    if motion.behind_m is not None:
        d += motion.behind_n * (motion.behind_m - p0)
    if motion.rose_m is not None:
        d -= motion.rose_n * (motion.rose_m - p0)
    return d if np.linalg.norm(d) > 0 else None


def toward_mass(T_probe_tcp: np.ndarray, heavy_dir: np.ndarray, poses_base: np.ndarray) -> np.ndarray | None:
    """How far each grasp (poses (N, 4, 4), base frame) lies from the probed grasp toward the object's heavy side
    (``heavy_dir``, a base-frame direction from :func:`heavy_side`), m (negative: the other way). Only the offset
    across the probed closing axis y0 turns the object about it, so the step is measured along the horizontal
    direction perpendicular to y0 that points that way. None where that direction is undefined (the closing axis
    vertical, or the heavy side mostly along the closing axis)."""
    T0 = np.asarray(T_probe_tcp, dtype=np.float64)
    y0 = T0[:3, 1]
    v = np.cross(np.array([0.0, 0.0, 1.0]), y0)  # horizontal, perpendicular to the closing axis
    n = float(np.linalg.norm(v))
    h = np.asarray(heavy_dir, dtype=np.float64)
    if n < 1e-6 or np.linalg.norm(h) == 0:
        return None
    v /= n
    side = float(h @ v) / float(np.linalg.norm(h))
    if abs(side) < 0.3:
        return None
    poses = np.asarray(poses_base, dtype=np.float64).reshape(-1, 4, 4)
    return (poses[:, :3, 3] - T0[:3, 3]) @ (np.sign(side) * v)


class Prober:
    """The probe :func:`anypart.robot.executor.execute_plan` asks after the probe lift: wait, read the wrist sensor
    where the robot's own kinematics put the TCP and compare the wrist camera's frame with the one at the close
    (``note_close``); go on unless the object turned or the measured torque ratio is above ``max_ratio``. Keeps
    every load it read (``loads``), whether it refused the last lift (``refused``) and why (``why``: "turned" or
    "heavy"). ``wrist_depth()``: the wrist camera's depth now with K and the camera pose the robot believes;
    ``plane``: the support plane (normal, offset) in the base frame. A robot without a wrist sensor (``wrench()``
    None) is judged by its camera alone."""

    def __init__(self, kinematics, config: ProbeConfig = ProbeConfig(), wrist_depth=None, plane=None):
        self.kin = kinematics
        self.config = config.validate()
        self.wrist_depth = wrist_depth
        self.plane = plane
        self.loads: list[Load] = []
        self.motions: list = []  # the wrist camera's object motion at each probe (anypart.robot.hold.Motion | None)
        self.turns: list = []  # ... as a rigid motion in the hand (anypart.robot.hold.GripTurn | None)
        self.refused = False
        self.why = ""
        self.T_probe: np.ndarray | None = None  # the TCP at the last probe, base frame (the robot's kinematics)
        self.T_probes: list[np.ndarray] = []  # ... at each probe
        self._close = None
        self._tcp_close: np.ndarray | None = None

    def note_close(self, q: np.ndarray) -> None:
        """Keep the wrist camera's frame and the TCP (from the joint reading ``q``) at the close (called when the
        fingers have closed)."""
        self._close = self.wrist_depth() if self.wrist_depth is not None else None
        self._tcp_close = self.kin.fk(q)

    def __call__(self, robot, plan) -> bool:
        cfg = self.config
        robot.hold(cfg.dwell_s)
        self.T_probe = self.kin.fk(robot.q())
        self.T_probes.append(self.T_probe)
        motion = turn = None
        if self._close is not None and self.plane is not None:
            (d0, K, T0), (d1, _, T1) = self._close, self.wrist_depth()  # one capture at the probe serves both
            normal, offset = self.plane
            turn = grip_turn(d0, d1, K, T0, T1, normal, offset, self._tcp_close, self.T_probe,
                             HoldCheckConfig(above_plane_m=cfg.camera_above_m))
            motion = object_motion(d0, d1, K, T0, normal, offset,
                                   HoldCheckConfig(changed_m=cfg.camera_changed_m, fell_m=cfg.camera_changed_m,
                                                   above_plane_m=cfg.camera_above_m),
                                   held_at_m=self._tcp_close[:3, 3])
            self.turns.append(turn)
        self.motions.append(motion)
        w = robot.wrench()
        load = measure_load(w, self.T_probe, cfg) if w is not None else None
        if load is not None:
            self.loads.append(load)
        turned = turn is not None and turn.turn_deg > cfg.turn_deg
        heavy = load is not None and load.ratio > cfg.max_ratio
        self.refused = turned or heavy
        self.why = "turned" if turned else "heavy" if heavy else ""
        return not self.refused

    def records(self) -> list[dict]:
        """Each probe as a record: the load read (mass_kg, ratio, torque_tcp_nm, com_base_m), the share of the
        object's pixels the wrist camera saw move, and whether and why the robot put the object down."""
        out = []
        for k, motion in enumerate(self.motions):
            last = k == len(self.motions) - 1
            heavy = heavy_side(motion, self.T_probes[k])
            load = self.loads[k] if k < len(self.loads) else None
            out.append({**(load.as_record() if load is not None else {}),
                        "moved_share": None if motion is None else round(motion.moved, 4),
                        **({} if k >= len(self.turns) or self.turns[k] is None else
                           {"turn_deg": round(self.turns[k].turn_deg, 2), "tilt_deg": round(self.turns[k].tilt_deg, 2),
                            "shift_mm": round(1000 * self.turns[k].shift_m, 1),
                            "fit_inliers": round(self.turns[k].inliers, 3)}),
                        "heavy_side": None if heavy is None else [round(float(v), 3) for v in heavy / np.linalg.norm(heavy)],
                        "refused": last and self.refused, "why": self.why if last else ""})
        return out
