"""The trial protocol of the paper, in simulation: prompt, capture, GraspPart, execute, lift, hold, outcome.

Every trial talks to the cluster over gRPC with :class:`anypart.client.AnyPartClient`, exactly as a
remote robot would, sending its ``T_base_cam`` so grasps come back in the base frame. The robot
decides from what a real robot has: fixed observation views (``DEFAULT_VIEWS``, chosen without the
target's position, reached by checked motion), frames placed by its own encoders, model and hand-eye
calibration, a D435-like depth sensor model (``anypart.robot.depth_sensor``), its own world
model (``anypart.robot.world_model``: its URDF, the support plane, an occupancy grid from its depth)
and the cluster's answers. Success, as the paper defines it: the object lifted at least 10 cm above
the table (its lowest point, ``outcomes.LIFT_SUCCESS_M``; the robot commands a 15 cm lift) by the
named part, and both fingers still hold it there after a 2 s hold.

The trial seed draws what should vary: placements (x, y, yaw within the reachable workspace), the
resting orientation of each object (``anypart.robot.objects.rest``), the clutter layouts and their
unlabelled distractors (pybullet_data's random objects).
"""
from __future__ import annotations

import json
import os
import time
import zlib
from dataclasses import asdict, dataclass, field

import numpy as np

from anypart.errors import AnyPartError
from anypart.geometry import backproject, box_iou, iou, look_at, transform_points
from anypart.hand import EMPTY_GRIP_M
from anypart.robot import outcomes
from anypart.robot.calibration import mounted_with_error
from anypart.robot.camera import CameraSpec
from anypart.robot.depth_sensor import DepthNoise
from anypart.robot.errors import RobotError
from anypart.robot.executor import MAX_TORQUE_RATIO, PROTOCOLS, GraspExecutor
from anypart.robot.objects import ObjectSpec
from anypart.robot.objects.split import GROUPS
from anypart.robot.panda import Q_READY, PandaKinematics
from anypart.robot.robot import SimRobot
from anypart.robot.sim import SimWorld
from anypart.robot.world_model import Capture, PandaBody, WorldModel, WorldModelChecker, WorldModelConfig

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
# Fixed observation views over the workspace: (camera position, look-at point), base frame, m.
# They cover x 0.3-0.75 m, y -0.3-0.3 m of the table; none depends on where the target is.
DEFAULT_VIEWS = (
    ((0.28, 0.00, 0.50), (0.53, 0.00, 0.0)),
    ((0.42, 0.30, 0.46), (0.53, -0.02, 0.0)),
    ((0.42, -0.30, 0.46), (0.53, 0.02, 0.0)),
)
STAGES = ("none", "perception", "grasp", "planning", "execution")
# --instructions: each trial's (object, part) said as one of these, drawn by the trial seed
INSTRUCTION_TEMPLATES = (
    "pick up the {o} by its {p}", "grab the {p} of the {o}", "the {o}'s {p}", "take the {o} by the {p}",
    "{o} {p}", "could you lift the {o} by its {p} please", "hold the {p} on the {o}", "{o}, {p}",
    "please grasp the {o} by the {p}", "get the {p} of the {o}",
)
VIEW3D = ("failures", "all", "none")


REGRASP_MIN_SHIFT_M = 0.015  # a re-grasp's point lies at least this far from the one that failed, m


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
    # what the robot's own signals said after the lift (anypart.robot.hold): holding, why, width_m, moved_share
    hold: dict = field(default_factory=dict)
    first_outcome: str = ""  # with a re-grasp: the first attempt's outcome (``outcome`` is the second's)
    regrasp: str = ""  # why the robot tried again ("the fingers closed to 1.2 mm after the lift"), or ""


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


def view_q(kin: PandaKinematics, T_hand_cam: np.ndarray, eye, target, q_seed=Q_READY) -> np.ndarray:
    """The arm configuration whose wrist camera sits at ``eye`` looking at ``target`` (base frame, m)."""
    return kin.ik_camera(look_at(eye, target), T_hand_cam, q_seed)


@dataclass
class TrialConfig:
    """How a trial is run; nothing here depends on where the target is."""

    protocol: str = "robust"  # paper: the top-ranked grasp only; robust: ranked candidates until one is feasible
    depth_noise: DepthNoise = field(default_factory=DepthNoise)  # the sensor model (DepthNoise.none(): exact)
    views: tuple = DEFAULT_VIEWS  # fixed observation poses: (camera eye, look-at point), base frame, m
    world: WorldModelConfig = field(default_factory=WorldModelConfig)  # the robot's own world model
    max_candidates: int = 10  # robust protocol: grasps tried at most (each with both finger symmetries)
    hold_s: float = 2.0  # hold after the lift before judging, s
    top_k: int = 10  # grasps asked of the cluster
    timeout_s: float = 60.0  # GraspPart deadline, s
    view3d: str = "failures"  # write a 3D view (HTML, anypart.view3d) of: failures, all trials or none
    instructions: bool = False  # say each (object, part) as an instruction (INSTRUCTION_TEMPLATES) instead of fields
    regrasp: bool = False  # robust protocol: after a grasp the hand feels empty, re-observe and try once more
    # the camera's mount on the hand as the robot believes it (a hand-eye calibration,
    # anypart.robot.calibration.load_hand_eye); None: the nominal mount (camera.default_T_hand_cam)
    T_hand_cam: np.ndarray | None = None
    mount_error_mm: float = 0.0  # the simulated camera's true mount: the nominal one moved this far ...
    mount_error_deg: float = 0.0  # ... and turned this much (directions from mount_seed: calibration.mounted_with_error)
    mount_seed: int = 0
    # how the arm reaches the observation views: "planned" moves it by Ruckig trajectories checked against the
    # support plane, the arm and what the earlier views saw, as the real runner does (a view that cannot be
    # reached safely is skipped and recorded); "reset" puts it there, a simulator's shortcut (the trial figures
    # committed before this option name it in their commands)
    view_motion: str = "planned"
    # decline grasps whose torque ratio (the cluster's estimate) is above this: "cannot hold" instead of a slip
    # (inf: never decline; the default and how it was chosen: anypart.robot.executor.MAX_TORQUE_RATIO)
    max_torque_ratio: float = MAX_TORQUE_RATIO

    def validate(self) -> "TrialConfig":
        if self.protocol not in PROTOCOLS:
            raise TrialConfigError(f"protocol must be one of {PROTOCOLS}, got {self.protocol!r}")
        if not self.views:
            raise TrialConfigError("at least one observation view is needed")
        if self.view3d not in VIEW3D:
            raise TrialConfigError(f"view3d must be one of {VIEW3D}, got {self.view3d!r}")
        if self.regrasp and self.protocol != "robust":
            raise TrialConfigError("a re-grasp belongs to the robust protocol (the paper's tries its top grasp once)")
        if not self.max_torque_ratio > 0:
            raise TrialConfigError(f"max_torque_ratio must be > 0, got {self.max_torque_ratio!r}")
        if self.view_motion not in ("reset", "planned"):
            raise TrialConfigError(f"view_motion must be reset or planned, got {self.view_motion!r}")
        if not (0.0 <= self.mount_error_mm <= 50.0 and 0.0 <= self.mount_error_deg <= 10.0):
            raise TrialConfigError("mount errors must lie in [0, 50] mm and [0, 10] degrees")
        if self.T_hand_cam is not None:
            from anypart.robot.panda import validate_pose

            try:
                self.T_hand_cam = validate_pose(np.asarray(self.T_hand_cam, np.float64))
            except ValueError as e:
                raise TrialConfigError(f"T_hand_cam: {e}") from None
        self.world.validate()
        return self


class TrialRunner:
    """Runs trials as a real robot would: only its own model, its sensors and the cluster's answers decide.

    The simulator's state is used to step physics, to render what the sensor sees, to provide
    ground-truth masks when ``perception="gt"`` (perception isolated, labelled as such) and to judge
    the outcome: never to choose a view, a grasp or whether a motion is safe.
    """

    def __init__(self, client, library: list[ObjectSpec], perception: str = "gt", grasp_backend: str = "",
                 out_dir: str | None = None, save_images: bool = True, config: TrialConfig | None = None):
        if perception not in ("gt", "models"):
            raise TrialConfigError(f"perception must be gt or models, got {perception!r}")
        self.client = client
        self.library = {o.name: o for o in library}
        self.perception = perception
        self.grasp_backend = grasp_backend
        self.out_dir = out_dir
        self.save_images = save_images and out_dir is not None
        self.config = (config or TrialConfig()).validate()
        self.kin = PandaKinematics()
        self.body = PandaBody(self.config.world)
        # the robot's own belief about its camera's mount (never the simulator's): aims the views, places frames
        cfg = self.config
        self.T_hand_cam = cfg.T_hand_cam if cfg.T_hand_cam is not None else CameraSpec().T_hand_cam
        # where the simulator mounts the camera (renders from; the robot never reads it)
        self._true_T_hand_cam = mounted_with_error(cfg.mount_error_mm, cfg.mount_error_deg, cfg.mount_seed)
        self.view_qs = []
        for eye, tgt in self.config.views:
            try:
                self.view_qs.append(view_q(self.kin, self.T_hand_cam, eye, tgt))
            except RobotError as e:
                raise TrialConfigError(f"observation view {eye} -> {tgt} is not reachable: {e}") from e

    def on_phase(self, name: str, world: SimWorld) -> None:
        """Called after each executed phase (pre-grasp, approach, close, lift + hold); a hook for filming."""

    def run(self, spec: TrialSpec) -> TrialRecord:
        rec = TrialRecord(spec.trial_id, spec.scene, spec.target, spec.part, outcomes.NO_GRASP, self.perception,
                          self.grasp_backend, protocol=self.config.protocol,
                          depth_noise=self.config.depth_noise.name, group=self.library[spec.target].group)
        world = SimWorld(seed=spec.seed, camera=CameraSpec(T_hand_cam=self._true_T_hand_cam))
        self._seen: dict = {}
        try:
            rec = self._run(world, spec, rec)
        finally:
            world.close()
        rec.stage = failure_stage(rec)
        want = self.config.view3d == "all" or (self.config.view3d == "failures" and rec.outcome != outcomes.SUCCESS)
        if want and self.out_dir is not None and "frame" in self._seen:
            rec.images["view3d"] = self._write_view(spec, rec)
        return rec

    def _write_view(self, spec: TrialSpec, rec: TrialRecord) -> str:
        """The trial's 3D view (what the robot saw, the grasps, what it executed, where the fingers touched)."""
        from anypart.view3d import ViewExtras, write_view

        seen = self._seen
        frame, res, plan = seen["frame"], seen["res"], seen.get("plan")
        tcp = None
        if plan is not None:
            qs = np.concatenate([plan.segments[k].q[::20] for k in ("pregrasp", "approach", "lift")])
            tcp = np.array([self.kin.fk(q)[:3, 3] for q in qs])
        notes = [f"{spec.target}, {spec.part}", rec.outcome, f"stage {rec.stage}"]
        if rec.chosen_rank is not None:
            notes.append(f"executed #{rec.chosen_rank}")
        extras = ViewExtras(executed=rec.chosen_rank, contacts_m=seen.get("contacts"), tcp_path_m=tcp,
                            plane=seen.get("plane"), notes=notes)
        path = os.path.join(self.out_dir, "views", spec.trial_id.replace("/", "_") + ".html")
        return write_view(path, frame["rgb"], frame["depth"], frame["K"], mask=res.mask if res.mask.size else None,
                          box=res.box, grasps=res.grasps, T_base_cam=frame["T_base_cam"], extras=extras,
                          title=spec.trial_id, shared_js=True)

    def capture_views(self, world: SimWorld, rng: np.random.Generator) -> list[dict]:
        """Move to each fixed view and capture; the depth passes through the sensor model."""
        noise = self.config.depth_noise
        frames = []
        self.views_skipped = []
        for i, q in enumerate(self.view_qs):
            if self.config.view_motion == "planned":
                why = self._move_to_view(world, q, frames)
                if why:
                    self.views_skipped.append(f"view {i}: {why}")
                    continue
            else:
                world.reset_arm(q)
                world.settle(30)
            f = world.capture()
            f["view"] = i  # which configured view
            # where the camera was: the robot's encoders, its model and its hand-eye calibration (the
            # simulator's own camera pose stays out of every decision)
            f["q"] = world.q()  # the arm's joint state at the capture (its encoders)
            f["T_base_cam_true"] = f["T_base_cam"]  # the simulator's: for the judge only
            f["T_base_cam"] = self.kin.frame_pose(f["q"], "panda_hand") @ self.T_hand_cam
            f["depth"] = noise.apply(f["depth"], f["K"].fx, f["K"].fy, rng)
            frames.append(f)
        return frames

    def _move_to_view(self, world: SimWorld, q_goal: np.ndarray, frames: list[dict]) -> str:
        """Reach a view by a checked trajectory from where the arm stands ('' when done, else why not, and
        nothing moved): the same checks as the real runner's (:func:`anypart.robot.world_model.view_path_problem`)."""
        from anypart.robot.motion import plan
        from anypart.robot.world_model import VIEW_DYNAMICS_FACTOR, VIEW_PLANE_MARGIN_M, view_path_problem

        try:
            traj = plan(world.q(), q_goal, VIEW_DYNAMICS_FACTOR)
            plane = self.config.world.table_height_m or 0.0
            why = view_path_problem(self.body, traj, frames, self.config.world, plane, VIEW_PLANE_MARGIN_M)
        except RobotError as e:
            why = f"{type(e).__name__}: {e}"
        if not why:
            SimRobot(world).execute(traj)
        return why

    def _perceive(self, frames: list[dict], world: SimWorld, target, spec: TrialSpec, rec: TrialRecord):
        """GraspPart on the view that shows the target best: with gt masks, the most part pixels; with models,
        the first view the cluster finds the part in."""
        if self.perception == "gt":
            masks = [world.part_mask(f, target, spec.part) & (f["depth"] > 0) for f in frames]
            order = [int(np.argmax([m.sum() for m in masks]))]
            if masks[order[0]].sum() == 0:
                rec.error = "the target part is not visible from any observation view"
                return None, None, None
        else:
            order = list(range(len(frames)))
        last_error = ""
        prompt = (spec.target, spec.part)
        if self.config.instructions:
            rng = np.random.default_rng([spec.seed, zlib.crc32(spec.trial_id.encode()), 7])
            t = INSTRUCTION_TEMPLATES[int(rng.integers(len(INSTRUCTION_TEMPLATES)))]
            prompt = rec.instruction = t.format(o=spec.target, p=spec.part)
        for v in order:
            f = frames[v]
            kw = {"mask": masks[v]} if self.perception == "gt" else {}
            t0 = time.perf_counter()
            try:
                res = self.client.grasp_part(f["rgb"], f["depth"], f["K"], prompt,
                                             T_base_cam=f["T_base_cam"], top_k=self.config.top_k,
                                             timeout=self.config.timeout_s, seed=spec.seed, **kw)
            except AnyPartError as e:
                last_error = f"{e.code.name}: {e.message}"
                continue
            rec.timings_ms = {**res.timings_ms, "client_roundtrip": (time.perf_counter() - t0) * 1000.0}
            rec.view = f.get("view", v)  # the configured view it was (views may have been skipped)
            mask = res.mask if res.mask.shape == f["depth"].shape else kw.get("mask")
            return f, res, mask
        rec.error = last_error
        return None, None, None

    def _run(self, world: SimWorld, spec: TrialSpec, rec: TrialRecord) -> TrialRecord:
        placed, rec.placements = place_objects(world, spec, self.library)
        target = placed[spec.target]
        rng = np.random.default_rng([spec.seed, zlib.crc32(spec.trial_id.encode())])
        frames = self.capture_views(world, rng)
        rec.skipped += self.views_skipped
        if not frames:
            rec.error = "no observation view could be reached safely"
            return rec
        wm = WorldModel.from_captures([Capture(f["depth"], f["K"], f["T_base_cam"]) for f in frames],
                                      self.config.world)
        frame, res, mask = self._perceive(frames, world, target, spec, rec)
        if res is None:
            return rec
        self._seen.update(frame=frame, res=res, plane=(wm.plane.normal, wm.plane.offset_m))
        rec.n_grasps = len(res.grasps)
        if self.perception == "models":
            rec.box_iou, rec.mask_iou = _perception_iou(frame, world, target, spec.part, res)
        if self.save_images:
            rec.images = self._save_images(spec, frame, res)
        if rec.n_grasps == 0:
            return rec
        pts, _ = backproject(frame["depth"], frame["K"], mask)
        n_target = wm.set_target(transform_points(frame["T_base_cam"], pts))
        rec.world_model = {"points": wm.n_points, "occupied_voxels": int(wm.occupied.sum()),
                           "target_voxels": n_target, "plane_height_m": round(-wm.plane.offset_m, 4),
                           "unobserved": wm.config.unobserved}
        executor = GraspExecutor(self.kin, WorldModelChecker(wm, self.body), protocol=self.config.protocol,
                                 max_candidates=self.config.max_candidates,
                                 max_torque_ratio=self.config.max_torque_ratio)
        t1 = time.perf_counter()
        # in the base frame by the robot's own T_base_cam, never the server's pose_base
        choice = executor.choose(res.grasps.transformed(frame["T_base_cam"]), world.q())  # the arm's own joint state
        rec.timings_ms["motion_planning"] = (time.perf_counter() - t1) * 1000.0
        rec.skipped += [f"#{s.index}{' flipped' if s.flipped else ''}: {s.reason}" for s in choice.skipped]
        target_links = frozenset(l for l, n in target.links.items() if n == spec.part)
        obs = outcomes.Observation(produced=True, feasible=choice.plan is not None, target_body=target.body,
                                   target_links=target_links, cannot_hold=choice.cannot_hold)
        if choice.plan is None:
            rec.outcome = outcomes.classify(obs)
            return rec
        rec.chosen_rank = choice.plan.index
        rec.torque_ratio = round(float(res.grasps.torque_ratio[choice.plan.index]), 4)
        self._seen["plan"] = choice.plan

        wrist: dict = {}

        def phase(name: str, w: SimWorld) -> None:
            if name == "close":
                self._seen["contacts"] = w.finger_contact_points()
            if name in ("close", "lift + hold"):
                wrist[name] = self._wrist_depth(w, rng)
            self.on_phase(name, w)

        rec.outcome = execute_and_judge(world, choice.plan, placed, target, spec.part, frame, obs,
                                        self.config.hold_s, phase)
        rec.lift_m = float(obs.lift_m[target.body])
        rec.clearance_m = float(obs.clearance_m.get(target.body, 0.0))
        seen = self._hold_verdict(world, wrist, wm)
        rec.hold = {"holding": seen.holding, "why": seen.why, "width_m": round(seen.width_m, 5),
                    "moved_share": None if seen.moved_share is None else round(seen.moved_share, 4)}
        if self.config.regrasp and self.config.protocol == "robust" and not seen.holding:
            self._regrasp(world, spec, rec, placed, target, choice.plan, rng, seen, res.grasps.torque_ratio[choice.plan.index])
        return rec

    def _wrist_depth(self, world: SimWorld, rng: np.random.Generator) -> tuple:
        """The wrist camera's depth now, through the sensor model, and where the robot believes the camera is."""
        f = world.capture()
        T_base_cam = self.kin.frame_pose(world.q(), "panda_hand") @ self.T_hand_cam
        return self.config.depth_noise.apply(f["depth"], f["K"].fx, f["K"].fy, rng), f["K"], T_base_cam

    def _hold_verdict(self, world: SimWorld, wrist: dict, wm: WorldModel):
        """The robot's own verdict after the lift: its finger opening and what its wrist camera saw move."""
        from anypart.robot.hold import moved_share, verdict

        share = None
        if "close" in wrist and "lift + hold" in wrist:
            (d0, K, T0), (d1, _, _) = wrist["close"], wrist["lift + hold"]
            share = moved_share(d0, d1, K, T0, wm.plane.normal, wm.plane.offset_m)
        return verdict(SimRobot(world).gripper_width(), share)

    def _regrasp(self, world: SimWorld, spec: TrialSpec, rec: TrialRecord, placed: dict, target, tried,
                 rng: np.random.Generator, seen, tried_ratio: float) -> None:
        """Once, when the robot's own signals say it does not hold the object (:mod:`anypart.robot.hold`: the fingers
        closed on nothing, or what the wrist camera saw of the object moved in the grip): put it back down (the lift
        reversed) and open, let the scene settle, observe again from the views, ask the cluster again and execute the
        best feasible grasp away from the one that failed (and, after motion in the grip, one whose torque ratio is
        lower: that torque was too much). The judge's outcome of the first try goes to ``first_outcome``."""
        from anypart.robot.motion import plan as plan_motion

        robot = SimRobot(world)
        rec.first_outcome, rec.regrasp = rec.outcome, seen.why
        turned = seen.width_m >= EMPTY_GRIP_M  # something is between the fingers: it moved in the grip
        if turned:
            try:  # back down the checked lift's own path, then let go
                robot.execute(plan_motion(world.q(), tried.segments["lift"].q[0], 0.1))
            except RobotError as e:
                rec.skipped.append(f"re-grasp: could not put it down: {type(e).__name__}: {e}")
        robot.open_gripper()
        world.settle(240)
        if turned:
            try:  # the open hand straight up again, clear of the object
                robot.execute(plan_motion(world.q(), tried.segments["lift"].q[-1], 0.1))
            except RobotError as e:
                rec.skipped.append(f"re-grasp: could not retreat: {type(e).__name__}: {e}")
            world.settle(120)
        frames = self.capture_views(world, rng)
        rec.skipped += [f"re-grasp: {s}" for s in self.views_skipped]
        if not frames:
            rec.outcome = outcomes.NO_GRASP
            rec.skipped.append("re-grasp: no observation view could be reached safely")
            return
        wm = WorldModel.from_captures([Capture(f["depth"], f["K"], f["T_base_cam"]) for f in frames],
                                      self.config.world)
        again = TrialRecord(spec.trial_id, spec.scene, spec.target, spec.part, outcomes.NO_GRASP, rec.perception,
                            rec.grasp_backend)
        frame, res, mask = self._perceive(frames, world, target, spec, again)
        if res is None or len(res.grasps) == 0:  # nothing to try: the hand is open, the object is not held
            rec.outcome = outcomes.NO_GRASP
            rec.skipped.append(f"re-grasp: {again.error or 'no grasp'}")
            return
        pts, _ = backproject(frame["depth"], frame["K"], mask)
        wm.set_target(transform_points(frame["T_base_cam"], pts))
        grasps = res.grasps.transformed(frame["T_base_cam"])
        near = np.linalg.norm(grasps.poses[:, :3, 3] - tried.T_base_tcp[:3, 3], axis=1) < REGRASP_MIN_SHIFT_M
        if turned and tried_ratio > 0:
            near |= grasps.torque_ratio >= tried_ratio
        grasps = grasps.take(np.nonzero(~near)[0])
        if len(grasps) == 0:
            rec.outcome = outcomes.NO_GRASP
            rec.skipped.append("re-grasp: no grasp away from the first" + (" with a lower torque ratio" if turned else ""))
            return
        executor = GraspExecutor(self.kin, WorldModelChecker(wm, self.body), protocol=self.config.protocol,
                                 max_candidates=self.config.max_candidates,
                                 max_torque_ratio=self.config.max_torque_ratio)
        choice = executor.choose(grasps, world.q())
        rec.skipped += [f"re-grasp #{s.index}: {s.reason}" for s in choice.skipped]
        rec.regrasp += f"; re-observed: {len(grasps)} grasps away from the first"
        target_links = frozenset(l for l, n in target.links.items() if n == spec.part)
        obs = outcomes.Observation(produced=True, feasible=choice.plan is not None, target_body=target.body,
                                   target_links=target_links, cannot_hold=choice.cannot_hold)
        if choice.plan is None:
            rec.outcome = outcomes.classify(obs)
            return
        rec.outcome = execute_and_judge(world, choice.plan, placed, target, spec.part, frame, obs,
                                        self.config.hold_s, lambda name, w: self.on_phase(name, w))
        rec.lift_m = float(obs.lift_m[target.body])
        rec.clearance_m = float(obs.clearance_m.get(target.body, 0.0))

    def _save_images(self, spec: TrialSpec, frame, res) -> dict:
        import cv2

        from anypart.overlay import draw_overlay, save_rgb

        d = os.path.join(self.out_dir, "images")
        os.makedirs(d, exist_ok=True)
        stem = spec.trial_id.replace("/", "_")
        rgb_p, ov_p = os.path.join(d, f"{stem}_rgb.png"), os.path.join(d, f"{stem}_overlay.png")
        save_rgb(rgb_p, frame["rgb"])
        cv2.imwrite(os.path.join(d, f"{stem}_depth_mm.png"), np.clip(frame["depth"] * 1000, 0, 65535).astype(np.uint16))
        save_rgb(ov_p, draw_overlay(frame["rgb"], frame["K"], res.mask if res.mask.size else None, res.box,
                                    res.grasps, label=f"{spec.target}, {spec.part}"))
        return {"rgb": rgb_p, "overlay": ov_p}


def execute_plan(robot, plan, hold_s: float = 2.0, on_phase=None) -> None:
    """Execute a checked plan through a :class:`anypart.robot.robot.Robot`: open, pre-grasp, approach, close,
    lift, hold. ``on_phase(name)`` is called after each phase."""
    phase = on_phase or (lambda name: None)
    robot.open_gripper()
    robot.execute(plan.segments["pregrasp"])
    phase("pre-grasp")
    robot.execute(plan.segments["approach"])
    phase("approach")
    robot.close_gripper()
    phase("close")
    robot.execute(plan.segments["lift"])
    robot.hold(hold_s)
    phase("lift + hold")


def execute_and_judge(world: SimWorld, plan, placed: dict, target, part: str, frame: dict, obs: outcomes.Observation,
                      hold_s: float = 2.0, on_phase=None) -> str:
    """Execute a checked plan on the simulated robot and judge it from the simulator.

    ``placed``: every object in the scene by name; ``frame``: the capture the grasp came from (for the
    judge's TCP offsets). Fills ``obs`` (contacts, lifts) and returns the outcome category.
    """
    z0 = {o.body: world.object_height(o) for o in placed.values()}
    closed: set = set()

    def phase(name: str) -> None:
        nonlocal closed
        if name == "close":
            closed = world.finger_contacts()
        if on_phase is not None:
            on_phase(name, world)

    execute_plan(SimRobot(world), plan, hold_s, phase)
    # judged from the simulator: what happened, not what the robot decided
    obs.contacts_closed = closed
    obs.contacts_held = world.finger_contacts()
    obs.lift_m = {o.body: world.object_height(o) - z0[o.body] for o in placed.values()}
    obs.clearance_m = {o.body: world.lowest_point(o.body) for o in placed.values()}
    gt_mask = world.part_mask(frame, target, part)
    obs.tcp_offset_along_m, obs.tcp_offset_lateral_m = _tcp_offsets(plan.T_base_tcp, frame, gt_mask)
    return outcomes.classify(obs)


def _perception_iou(frame, world: SimWorld, target, part: str, res) -> tuple[float | None, float]:
    """Judging only: the predicted box against the target's true box, the predicted mask against the true part."""
    gt_part = world.part_mask(frame, target, part)
    m = res.mask if res.mask.shape == gt_part.shape else np.zeros_like(gt_part)
    mask_iou = iou(m, gt_part) if (m | gt_part).any() else 0.0
    obj = frame["body"] == target.body
    if res.box is None or not obj.any():
        return None, mask_iou
    rows, cols = np.nonzero(obj)
    return float(box_iou(res.box, (cols.min(), rows.min(), cols.max() + 1, rows.max() + 1))), mask_iou


def _tcp_offsets(T_base_tcp, frame, mask) -> tuple[float, float]:
    """Judging only: the executed TCP against the target part's true visible points (along / across the approach)."""
    pts, _ = backproject(frame["depth"], frame["K"], mask)
    if len(pts) == 0:
        return 0.0, 1.0
    pts = transform_points(frame.get("T_base_cam_true", frame["T_base_cam"]), pts)  # where they truly are
    d = pts - T_base_tcp[:3, 3]
    near = d[np.argmin(np.linalg.norm(d, axis=1))]
    along = float(near @ T_base_tcp[:3, 2])
    lateral = float(np.linalg.norm(near - along * T_base_tcp[:3, 2]))
    return along, lateral


def object_type(name: str) -> str:
    """"red milk jug" -> "milk jug": an object's type (its library family, else its name without a colour word)."""
    return ObjectSpec(name, (), "").type


def _rates(records: list[dict]) -> dict:
    n = len(records)
    counts = {c: 0 for c in outcomes.CATEGORIES}
    for r in records:
        counts[r["outcome"]] = counts.get(r["outcome"], 0) + 1
    out = {"trials": n, "success_rate": (counts[outcomes.SUCCESS] / n) if n else 0.0, "outcomes": counts}
    regrasped = [r for r in records if r.get("regrasp")]
    if regrasped:  # the first attempt's outcome where the robot tried again, the only one elsewhere
        first = sum(1 for r in records if (r.get("first_outcome") or r["outcome"]) == outcomes.SUCCESS)
        out.update(success_rate_first_try=first / n, regrasps=len(regrasped),
                   regrasp_successes=sum(1 for r in regrasped if r["outcome"] == outcomes.SUCCESS))
    return out


def _group(r: dict) -> str:
    from anypart.robot.objects.split import group_of

    return r.get("group") or group_of(object_type(r["target"]))


def _stat(values: list[float], q: float) -> float | None:
    return float(np.percentile(values, q)) if values else None


def summarise(records: list[dict]) -> dict:
    """One summary object for a set of trial records (the ``--json`` output of ``anypart sim trials``)."""
    first = records[0] if records else {}
    out = {k: first.get(k, "") for k in ("protocol", "perception", "grasp_backend", "depth_noise")}
    out.update(_rates(records))
    out["by_stage"] = {st: sum(1 for r in records if r.get("stage") == st) for st in STAGES}
    out["by_scene"] = {sc: _rates([r for r in records if r["scene"] == sc])
                       for sc in sorted({r["scene"] for r in records})}
    out["by_group"] = {}  # trained and held-out types apart (anypart.robot.objects.split)
    for g in GROUPS:
        rs = [r for r in records if _group(r) == g]
        out["by_group"][g] = {**_rates(rs), "by_scene": {sc: {k: v for k, v in _rates([r for r in rs if r["scene"] == sc]).items()
                                                              if k != "outcomes"} for sc in sorted({r["scene"] for r in rs})}}
    parts = sorted({f"{object_type(r['target'])}/{r['part']}" for r in records})
    out["by_part"] = {k: {kk: v for kk, v in _rates([r for r in records if f"{object_type(r['target'])}/{r['part']}" == k]).items()
                          if kk != "outcomes"} for k in parts}
    rt = [r["timings_ms"]["client_roundtrip"] for r in records if "client_roundtrip" in r.get("timings_ms", {})]
    pl = [r["timings_ms"]["motion_planning"] for r in records if "motion_planning" in r.get("timings_ms", {})]
    out["roundtrip_ms"] = {"median": _stat(rt, 50), "p95": _stat(rt, 95)}
    out["planning_ms"] = {"median": _stat(pl, 50)}
    checked = [r for r in records if r.get("hold")]
    if checked:  # the robot's own hold verdict after the first lift against the judge's outcome of that lift
        judged = lambda r: r.get("first_outcome") or r["outcome"]  # noqa: E731
        out["hold_check"] = {
            "lifts": len(checked),
            "held_and_believed": sum(judged(r) == outcomes.SUCCESS and r["hold"]["holding"] for r in checked),
            "held_but_doubted": sum(judged(r) == outcomes.SUCCESS and not r["hold"]["holding"] for r in checked),
            "lost_and_noticed": sum(judged(r) != outcomes.SUCCESS and not r["hold"]["holding"] for r in checked),
            "lost_unnoticed": sum(judged(r) != outcomes.SUCCESS and r["hold"]["holding"] for r in checked),
            "camera_could_not_tell": sum(r["hold"].get("moved_share") is None for r in checked)}
    ratios = [r for r in records if r.get("torque_ratio") is not None]
    if ratios:  # the executed grasps' torque ratios (the cluster's estimate) by what the judge saw
        def med(rs):
            return _stat([r["torque_ratio"] for r in rs], 50)
        first = lambda r: r.get("first_outcome") or r["outcome"]  # noqa: E731
        out["torque_ratio"] = {"held_median": med([r for r in ratios if first(r) == outcomes.SUCCESS]),
                               "slipped_median": med([r for r in ratios if first(r) == outcomes.SLIPPED])}
    if any(r.get("mask_iou") is not None for r in records):
        out["perception_iou"] = {
            "mask_median": _stat([r["mask_iou"] for r in records if r.get("mask_iou") is not None], 50),
            "box_median": _stat([r["box_iou"] for r in records if r.get("box_iou") is not None], 50)}
    return out


RUN_KEY = "run"  # the first line of a trial JSONL: {"run": {option: value}}, every option that changes a trial


def load_done(path: str, run_options: dict | None = None) -> dict[str, dict]:
    """The records of an earlier run of the same trial set (resume). ``run_options``: every option that changes
    a trial; a file written with other options is refused (TrialConfigError naming them), and a new file
    starts with them as its first line."""
    done: dict[str, dict] = {}
    header = None
    if os.path.exists(path):
        with open(path) as f:
            lines = [ln.strip() for ln in f]
        lines = [ln for ln in lines if ln]
        for k, line in enumerate(lines):
            try:
                r = json.loads(line)
            except json.JSONDecodeError:
                if k == len(lines) - 1:  # a torn last line (the run was killed mid-write): cut it, that trial reruns
                    tmp = f"{path}.{os.getpid()}.tmp"
                    with open(tmp, "w") as f:
                        f.write("".join(ln + "\n" for ln in lines[:-1]))
                    os.replace(tmp, path)
                    break
                raise TrialConfigError(f"{path}: line {k + 1} is not JSON; the file is damaged") from None
            if RUN_KEY in r and "trial_id" not in r:
                header = r[RUN_KEY]
                continue
            done[r["trial_id"]] = r
    if run_options is None:
        return done
    want = json.loads(json.dumps(run_options))  # as it reads back from JSON
    if header is None and done:
        raise TrialConfigError(f"{path} holds {len(done)} trials of a run whose options were not recorded; "
                               f"move it away or use another --out-dir")
    if header is not None and header != want:
        diff = sorted(k for k in set(header) | set(want) if header.get(k) != want.get(k))
        raise TrialConfigError(f"{path} was written by a run with other options: "
                               + ", ".join(f"{k} {header.get(k)!r} there, {want.get(k)!r} now" for k in diff)
                               + "; use another --out-dir or the same options")
    if header is None:
        os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
        with open(path, "a") as f:
            f.write(json.dumps({RUN_KEY: want}) + "\n")
    return done


def append_record(path: str, rec: TrialRecord) -> dict:
    """Append one record and flush it to disk (an interrupted run keeps every finished trial)."""
    d = asdict(rec)
    with open(path, "a") as f:
        f.write(json.dumps(d) + "\n")
        f.flush()
        os.fsync(f.fileno())
    return d


def sankey_png(records_by_backend: dict[str, list[dict]], path: str) -> None:
    """A Sankey diagram of trial outcomes per grasp backend (matplotlib)."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.sankey import Sankey

    n = max(1, len(records_by_backend))
    fig, axes = plt.subplots(1, n, figsize=(7 * n, 5), squeeze=False)
    for ax, (backend, recs) in zip(axes[0], records_by_backend.items()):
        s = summarise(recs)
        cats = [(c, v) for c, v in s["outcomes"].items() if v]
        total = max(1, s["trials"])
        flows = [1.0] + [-v / total for _, v in cats]
        labels = [f"{s['trials']} trials"] + [f"{c} ({v})" for c, v in cats]
        orient = [0] + [(-1 if i % 2 else 1) if c != outcomes.SUCCESS else 0 for i, (c, _) in enumerate(cats)]
        # stagger the branch lengths so that the labels of small neighbouring flows do not overlap
        lengths = [0.4] + [0.25 + 0.3 * (i // 2) for i in range(len(cats))]
        Sankey(ax=ax, scale=1.0, offset=0.3, head_angle=120, format="", unit="").add(
            flows=flows, labels=labels, orientations=orient, pathlengths=lengths, facecolor="#4C72B0").finish()
        ax.set_title(f"{backend}: {100 * s['success_rate']:.1f}% success")
        ax.axis("off")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)
