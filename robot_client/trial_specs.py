"""What a trial is: the placements the trial seed draws, the specs of single-object and cluttered trials, their
validation before anything runs, the objects put on the table, and the record a trial leaves.

The trial seed draws what should vary: placements (x, y, yaw within the reachable workspace), the resting orientation
of each object (``anypart.robot.objects.rest``), the clutter layouts and their unlabelled distractors (pybullet_data's
random objects).
"""
from __future__ import annotations

import os
import zlib
from dataclasses import dataclass, field

import numpy as np

from anypart.robot import outcomes
from anypart.robot.errors import RobotError
from anypart.robot.objects import ObjectSpec
from anypart.robot.panda import Q_READY, PandaKinematics
from anypart.robot.sim import SimWorld

ORIENTATIONS_DEG = (-90, -45, 0, 45, 90)  # the paper's single-object protocol: five yaws per part ...
YAW_JITTER_DEG = 22.5  # ... each drawn within this of its orientation by the trial seed
OBJECT_XY = (0.5, 0.0)  # m, base frame: the centre of the single-object placements (benchmarks use it as is)
SINGLE_X_M = (0.42, 0.60)  # single-object placements drawn from this box, base frame, m
SINGLE_Y_M = (-0.15, 0.15)
CLUTTER_X_M = (0.36, 0.66)  # clutter layouts, base frame, m
CLUTTER_Y_M = (-0.25, 0.25)
CLUTTER_GAP_M = 0.015  # clutter: at least this between two objects' footprint circles (in their resting poses)
OWN_POSE_WEIGHT = 0.5  # chance that an object rests in its file's own orientation (when it rests in it)
N_DISTRACTOR_FILES = 1000  # pybullet_data/random_urdfs/000..999
WORKSPACE_X_M = (0.30, 0.72)  # where objects may be placed, base frame, m
WORKSPACE_Y_M = (-0.30, 0.30)
STAGES = ("none", "perception", "grasp", "planning", "execution")


class TrialConfigError(ValueError):
    """A trial set that cannot run as asked (an unknown object or part, an unreachable placement, a bad option)."""


@dataclass
class TrialSpec:
    trial_id: str
    scene: str  # single | multi
    objects: list[tuple]  # (object name, x m, y m, yaw rad, resting pose index into rest_poses(object))
    target: str  # object name
    part: str
    seed: int


@dataclass
class TrialRecord:
    trial_id: str
    scene: str
    target: str
    part: str
    outcome: str
    perception: str
    grasp_backend: str
    protocol: str = "robust"
    depth_noise: str = "d435"
    stage: str = ""  # which stage failed: none | perception | grasp | planning | execution
    view: int | None = None  # index of the observation view sent to the cluster
    n_grasps: int = 0
    chosen_rank: int | None = None
    instruction: str = ""  # the prompt said, with --instructions
    skipped: list[str] = field(default_factory=list)
    timings_ms: dict = field(default_factory=dict)
    error: str = ""
    lift_m: float = 0.0  # how far the target's frame rose, m
    clearance_m: float = 0.0  # the target's lowest point above the table after the hold, m (success: >= 0.10)
    group: str = ""  # the target's type: trained | held-out (anypart.robot.objects.split)
    placements: list = field(default_factory=list)  # every object: name, x, y, yaw, pose and its settled pose
    box_iou: float | None = None  # model perception: predicted object box vs ground truth
    mask_iou: float | None = None  # model perception: predicted part mask vs ground truth
    world_model: dict = field(default_factory=dict)
    images: dict = field(default_factory=dict)
    torque_ratio: float | None = None  # the executed grasp's torque ratio as the cluster estimated it
    # what the robot's own signals said after the lift (anypart.robot.hold): holding, why, width_m, fell_share, moved_share
    hold: dict = field(default_factory=dict)
    first_outcome: str = ""  # with a re-grasp: the first attempt's outcome (``outcome`` is the second's)
    first_try: dict = field(default_factory=dict)  # ... and its chosen_rank, torque_ratio and hold verdict
    regrasp: str = ""  # why the robot tried again ("the fingers closed to 1.2 mm after the lift"), or ""
    # the judge's verdict on the request before the robot acted (anypart.robot.feasibility.Feasibility.as_record):
    # graspable, cannot be held or no grasp exists; {} when not judged
    feasibility: dict = field(default_factory=dict)
    # the wrist sensor's readings at each probe lift (anypart.robot.probe.Load.as_record, with "refused": the robot
    # put the object down); [] without --probe
    probe: list = field(default_factory=list)


def failure_stage(rec: TrialRecord) -> str:
    """Which stage a trial failed at (``none`` for a success)."""
    if rec.outcome == outcomes.SUCCESS:
        return "none"
    if rec.n_grasps == 0 and (rec.error or rec.view is None):
        return "perception"  # no mask, or the object / part was not found
    if rec.mask_iou is not None and rec.mask_iou < 0.5:
        return "perception"  # grasps on a wrong mask
    if rec.outcome in (outcomes.NO_GRASP, outcomes.CANNOT_HOLD):
        return "grasp"
    if rec.outcome == outcomes.KINEMATICS:
        return "planning"
    return "execution"


def validate_trials(specs: list["TrialSpec"], library: list[ObjectSpec], kin: PandaKinematics | None = None,
                    check_rest: bool = False) -> None:
    """Every target and part exists, every placement is on the reachable table and, with ``check_rest``,
    every scene's objects rest where they are placed (settled in a world without the robot);
    TrialConfigError naming the trial and object otherwise."""
    from anypart.robot.sim import ObjectRestError

    lib = {o.name: o for o in library}
    kin = kin or PandaKinematics()
    checked: set[tuple[float, float]] = set()
    for s in specs:
        for name, x, y, *_ in s.objects:
            if name not in lib:
                raise TrialConfigError(f"{s.trial_id}: object {name!r} is not in the library ({len(lib)} objects)")
            if not (WORKSPACE_X_M[0] <= x <= WORKSPACE_X_M[1] and WORKSPACE_Y_M[0] <= y <= WORKSPACE_Y_M[1]):
                raise TrialConfigError(f"{s.trial_id}: {name!r} at ({x:.3f}, {y:.3f}) m is outside the workspace "
                                       f"x {WORKSPACE_X_M}, y {WORKSPACE_Y_M} m")
            key = (round(x, 2), round(y, 2))
            if key not in checked:
                T = np.diag([1.0, -1.0, -1.0, 1.0])  # TCP pointing down, 10 cm above the placement
                T[:3, 3] = [x, y, 0.10]
                try:
                    kin.ik(T, Q_READY)
                except RobotError as e:
                    raise TrialConfigError(f"{s.trial_id}: placement ({x:.3f}, {y:.3f}) m is unreachable: {e}") from e
                checked.add(key)
        if s.part not in lib[s.target].parts:
            raise TrialConfigError(f"{s.trial_id}: {s.target!r} has no part {s.part!r} "
                                   f"(its parts: {', '.join(lib[s.target].parts)})")
    if check_rest:
        seen: set = set()
        for s in specs:
            key = tuple(s.objects)
            if key in seen:  # a clutter scene's other targets: the same scene
                continue
            seen.add(key)
            world = SimWorld(robot=False)
            try:
                place_objects(world, s, lib)
            except ObjectRestError as e:
                raise TrialConfigError(f"{s.trial_id}: {e}") from e
            finally:
                world.close()


def place_objects(world: SimWorld, spec: "TrialSpec", library: dict) -> tuple[dict, list[dict]]:
    """Place a trial's objects (each in its drawn resting pose, by its lowest point) and let them settle;
    returns (placed objects by name, their placements with settled poses). ObjectRestError if one does not rest."""
    from anypart.robot.objects.rest import SETTLE_STEPS, rest_poses

    placed, info = {}, []
    for name, x, y, yaw, *pose in spec.objects:
        k = int(pose[0]) if pose else 0
        rp = rest_poses(library[name])
        quat = rp[min(k, len(rp) - 1)].quat_xyzw
        placed[name] = world.add_object(library[name], (x, y), yaw, quat)
        info.append({"name": name, "x_m": round(x, 4), "y_m": round(y, 4), "yaw_rad": round(yaw, 4), "pose": k})
    settled = world.settle_objects(SETTLE_STEPS, list(placed.values()))
    for i, sp in zip(info, settled):
        i["settled"] = {"position_m": sp["position_m"], "quat_xyzw": sp["quat_xyzw"]}
    return placed, info


def _draw_pose(rng: np.random.Generator, poses) -> int:
    """A resting pose index: the file's own orientation with OWN_POSE_WEIGHT, else by the drops' shares."""
    if len(poses) == 1:
        return 0
    own = poses[0].up_in_object == (0.0, 0.0, 1.0)
    w = np.array([p.share for p in poses], float) + 1e-6
    if own:
        w[0] = 0.0
        w = w / w.sum() * (1 - OWN_POSE_WEIGHT)
        w[0] = OWN_POSE_WEIGHT
    return int(rng.choice(len(poses), p=w / w.sum()))


def single_object_trials(library: list[ObjectSpec], seed: int = 0, repeats: int = 1,
                         orientations: int = len(ORIENTATIONS_DEG)) -> list[TrialSpec]:
    """Every part of every object at the paper's five orientations (or ``orientations`` of them, evenly spread);
    the seed draws each trial's placement (x, y in SINGLE_X_M x SINGLE_Y_M, the yaw within YAW_JITTER_DEG of
    its orientation) and resting pose."""
    from anypart.robot.objects.rest import rest_poses

    if not 1 <= orientations <= len(ORIENTATIONS_DEG):
        raise TrialConfigError(f"orientations must be 1 to {len(ORIENTATIONS_DEG)}, got {orientations}")
    degs = [ORIENTATIONS_DEG[int(i)] for i in np.linspace(0, len(ORIENTATIONS_DEG) - 1, orientations).round()]
    out = []
    for spec in library:
        poses = rest_poses(spec)
        for part in spec.parts:
            for deg in degs:
                for r in range(repeats):
                    tid = f"single/{spec.name.replace(' ', '_')}/{part}/{deg:+d}/{r}"
                    rng = np.random.default_rng([seed, zlib.crc32(tid.encode())])
                    x, y = float(rng.uniform(*SINGLE_X_M)), float(rng.uniform(*SINGLE_Y_M))
                    yaw = float(np.radians(deg + rng.uniform(-YAW_JITTER_DEG, YAW_JITTER_DEG)))
                    out.append(TrialSpec(tid, "single", [(spec.name, x, y, yaw, _draw_pose(rng, poses))],
                                         spec.name, part, seed + r))
    return out


def distractor_library(n: int, seed: int) -> list[ObjectSpec]:
    """n unlabelled distractors from pybullet_data's random objects (no parts anyone asks for), drawn by the seed."""
    import pybullet_data

    from anypart.robot.objects.rest import rest_poses
    from anypart.robot.sim import ObjectRestError

    root = os.path.join(pybullet_data.getDataPath(), "random_urdfs")
    rng = np.random.default_rng([seed, 0xD15])
    out = []
    for k in rng.permutation(N_DISTRACTOR_FILES):
        if len(out) == n:
            break
        spec = ObjectSpec(f"distractor {k:03d}", ("random_obj",), os.path.join(root, f"{k:03d}", f"{k:03d}.urdf"))
        try:
            rest_poses(spec)  # only those that rest on the table (some of the random shapes roll)
        except ObjectRestError:
            continue
        out.append(spec)
    return out


def multi_object_trials(library: list[ObjectSpec], n_scenes: int = 10, per_scene: int = 3, seed: int = 0,
                        objects_per_scene: int = 3, distractors: list[ObjectSpec] | None = None,
                        distractors_per_scene: int = 1) -> list[TrialSpec]:
    """Cluttered scenes, reproducible from the seed: which objects, their non-overlapping placements, yaws
    and resting poses, plus unlabelled distractors (never a target)."""
    from anypart.robot.objects.rest import rest_poses

    rng = np.random.default_rng([seed, 0xC1])
    out = []
    for s in range(n_scenes):
        idx = rng.choice(len(library), size=min(objects_per_scene, len(library)), replace=False)
        chosen = [library[i] for i in idx]
        if distractors:
            di = rng.choice(len(distractors), size=min(distractors_per_scene, len(distractors)), replace=False)
            chosen += [distractors[i] for i in di]
        placed: list[tuple] = []
        circles: list[tuple[float, float, float]] = []  # footprint centre x, y and radius, m
        for spec in chosen:
            poses = rest_poses(spec)
            pose = _draw_pose(rng, poses)
            r, (dx, dy) = poses[pose].footprint_m, poses[pose].footprint_center_m
            for _ in range(200):  # footprints do not overlap (CLUTTER_GAP_M between them); else the object stays out
                x, y = rng.uniform(*CLUTTER_X_M), rng.uniform(*CLUTTER_Y_M)
                yaw = float(rng.uniform(-np.pi, np.pi))
                cx, cy = x + np.cos(yaw) * dx - np.sin(yaw) * dy, y + np.sin(yaw) * dx + np.cos(yaw) * dy
                if all(np.hypot(cx - qx, cy - qy) > r + qr + CLUTTER_GAP_M for qx, qy, qr in circles):
                    placed.append((spec.name, float(x), float(y), yaw, pose))
                    circles.append((cx, cy, r))
                    break
        targets = [o for o in chosen if not o.name.startswith("distractor ") and any(p[0] == o.name for p in placed)]
        for t in range(per_scene):
            spec = targets[int(rng.integers(len(targets)))]
            part = spec.parts[int(rng.integers(len(spec.parts)))]
            out.append(TrialSpec(f"multi/{s}/{t}", "multi", placed, spec.name, part, seed + s))
    return out


def object_type(name: str) -> str:
    """"red milk jug" -> "milk jug": an object's type (its library family, else its name without a colour word)."""
    return ObjectSpec(name, (), "").type
