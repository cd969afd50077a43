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

import os
import time
import zlib
from dataclasses import dataclass, field

import numpy as np

from anypart.errors import AnyPartError
from anypart.geometry import backproject, look_at, transform_points
from anypart.hand import EMPTY_GRIP_M
from anypart.robot import outcomes
from anypart.robot.calibration import mounted_with_error
from anypart.robot.camera import CameraSpec
from anypart.robot.depth_sensor import DepthNoise
from anypart.robot.errors import RobotError
from anypart.robot.executor import MAX_TORQUE_RATIO, PROTOCOLS, GraspExecutor
from anypart.robot.objects import ObjectSpec
from anypart.robot.panda import Q_READY, PandaKinematics
from anypart.robot.probe import ProbeConfig, Prober, heavy_side, measured_ratios, toward_mass
from anypart.robot.robot import SimRobot
from anypart.robot.sim import SimWorld
from anypart.robot.world_model import Capture, PandaBody, WorldModel, WorldModelChecker, WorldModelConfig
# the protocol split by concern: what a trial is (trial_specs), how it is judged (trial_judge), its records and summary
# (trial_records), its report and plot (report); this module runs trials
from anypart.robot.trial_judge import _perception_iou, execute_and_judge
from anypart.robot.trial_specs import TrialConfigError, TrialRecord, TrialSpec, failure_stage, place_objects
from anypart.options import DEFAULT_TOP_K, MAX_TOP_K

# Fixed observation views over the workspace: (camera position, look-at point), base frame, m.
# They cover x 0.3-0.75 m, y -0.3-0.3 m of the table; none depends on where the target is.
DEFAULT_VIEWS = (
    ((0.28, 0.00, 0.50), (0.53, 0.00, 0.0)),
    ((0.42, 0.30, 0.46), (0.53, -0.02, 0.0)),
    ((0.42, -0.30, 0.46), (0.53, 0.02, 0.0)),
)
# --instructions: each trial's (object, part) said as one of these, drawn by the trial seed
INSTRUCTION_TEMPLATES = (
    "pick up the {o} by its {p}", "grab the {p} of the {o}", "the {o}'s {p}", "take the {o} by the {p}",
    "{o} {p}", "could you lift the {o} by its {p} please", "hold the {p} on the {o}", "{o}, {p}",
    "please grasp the {o} by the {p}", "get the {p} of the {o}",
)
VIEW3D = ("failures", "all", "none")


REGRASP_MIN_SHIFT_M = 0.015  # a re-grasp's point lies at least this far from the one that failed, m


def view_q(kin: PandaKinematics, T_hand_cam: np.ndarray, eye, target, q_seed=Q_READY) -> np.ndarray:
    """The arm configuration whose wrist camera sits at ``eye`` looking at ``target`` (base frame, m)."""
    return kin.ik_camera(look_at(eye, target), T_hand_cam, q_seed)


def regrasp_dead_end(toward_sank: bool, turned: bool) -> tuple[str, str]:
    """The outcome and the reason where a re-grasp finds no candidate left. After the object moved in the grip
    (``turned``: the fingers held something, and the candidates were kept to those of a lower torque ratio than
    the grasp that failed), the weight turned it about the pads, so a grasp that is not nearer
    the side that sank (``toward_sank``) or of a lower torque ratio would turn it too: the part cannot be held
    where it was named, and the robot says so (the object lies where it put it down), as for a request whose every
    grasp the torque estimate declines. Where the fingers closed on nothing, the re-observation found no other
    grasp: no grasp."""
    if toward_sank:
        return outcomes.CANNOT_HOLD, "no grasp away from the first toward the side that sank"
    if turned:
        return outcomes.CANNOT_HOLD, "no grasp away from the first with a lower torque ratio"
    return outcomes.NO_GRASP, "no grasp away from the first"


@dataclass
class TrialConfig:
    """How a trial is run; nothing here depends on where the target is."""

    protocol: str = "robust"  # paper: the top-ranked grasp only; robust: ranked candidates until one is feasible
    depth_noise: DepthNoise = field(default_factory=DepthNoise)  # the sensor model (DepthNoise.none(): exact)
    views: tuple = DEFAULT_VIEWS  # fixed observation poses: (camera eye, look-at point), base frame, m
    world: WorldModelConfig = field(default_factory=WorldModelConfig)  # the robot's own world model
    max_candidates: int = 10  # robust protocol: grasps tried at most (each with both finger symmetries)
    hold_s: float = 2.0  # hold after the lift before judging, s
    top_k: int = DEFAULT_TOP_K  # grasps asked of the cluster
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
    # the judge's feasibility check of each request before the robot acts (anypart.robot.feasibility: could any
    # parallel-jaw grasp meet it at all, from the simulator's truth); recorded beside the outcome, never read by it
    feasibility: bool = True
    # lift 2 cm first and put the object down when the wrist camera sees it turn in the grip or the wrist sensor
    # weighs more torque than the pads hold; with regrasp, choose again (anypart.robot.probe); None: no probe
    probe: ProbeConfig | None = None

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
        if self.probe is not None:
            try:
                self.probe.validate()
            except ValueError as e:
                raise TrialConfigError(f"probe: {e}") from None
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
            placed, rec.placements = place_objects(world, spec, self.library)
            if self.config.feasibility:  # the judge's, before the robot acts; nothing the robot does reads it
                rec.feasibility = self._judge_request(world, placed[spec.target], spec.part)
            rec = self._run(world, spec, rec, placed)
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
            qs = np.concatenate([plan.segments[k].q[::20] for k in ("pregrasp", "approach", "probe", "lift")
                                 if k in plan.segments])
            tcp = np.array([self.kin.fk(q)[:3, 3] for q in qs])
        notes = [f"{spec.target}, {spec.part}", rec.outcome, f"stage {rec.stage}"]
        if rec.chosen_rank is not None:
            notes.append(f"executed #{rec.chosen_rank}")
        judge = rec.feasibility or {}
        if judge.get("verdict"):
            notes.append(f"judge: {judge['verdict']}")
        hand = (np.array(judge["T_world_tcp"]).reshape(4, 4), judge["width_m"]) if judge.get("T_world_tcp") else None
        extras = ViewExtras(executed=rec.chosen_rank, contacts_m=seen.get("contacts"), tcp_path_m=tcp,
                            plane=seen.get("plane"), notes=notes, judge_hand=hand)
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

    def _perceive(self, frames: list[dict], world: SimWorld, target, spec: TrialSpec, rec: TrialRecord,
                  top_k: int | None = None):
        """GraspPart on the view that shows the target best: with gt masks, the most part pixels; with models,
        the first view the cluster finds the part in. ``top_k``: grasps asked for (default the config's)."""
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
                                             T_base_cam=f["T_base_cam"], top_k=top_k or self.config.top_k,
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

    @staticmethod
    def _judge_request(world: SimWorld, target, part: str) -> dict:
        """Judging only: whether any parallel-jaw grasp could meet the request (anypart.robot.feasibility)."""
        from anypart.robot.feasibility import judge_request

        return judge_request(world, target.body, target.part_links(part)).as_record()

    def _run(self, world: SimWorld, spec: TrialSpec, rec: TrialRecord, placed: dict) -> TrialRecord:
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
        target_points = transform_points(frame["T_base_cam"], pts)
        n_target = wm.set_target(target_points)
        rec.world_model = {"points": wm.n_points, "occupied_voxels": int(wm.occupied.sum()),
                           "target_voxels": n_target, "plane_height_m": round(-wm.plane.offset_m, 4),
                           "unobserved": wm.config.unobserved}
        executor = self._executor(wm)
        t1 = time.perf_counter()
        # in the base frame by the robot's own T_base_cam, never the server's pose_base
        choice = executor.choose(res.grasps.transformed(frame["T_base_cam"]), world.q())  # the arm's own joint state
        rec.timings_ms["motion_planning"] = (time.perf_counter() - t1) * 1000.0
        rec.skipped += [f"#{s.index}{' flipped' if s.flipped else ''}: {s.reason}" for s in choice.skipped]
        target_links = target.part_links(spec.part)
        obs = outcomes.Observation(produced=True, feasible=choice.plan is not None, target_body=target.body,
                                   target_links=target_links, cannot_hold=choice.cannot_hold)
        if choice.plan is None:
            rec.outcome = outcomes.classify(obs)
            return rec
        rec.chosen_rank = choice.plan.index
        rec.torque_ratio = round(float(res.grasps.torque_ratio[choice.plan.index]), 4)
        self._seen["plan"] = choice.plan

        wrist: dict = {}
        prober = self._prober(world, wm, rng)
        rec.outcome = execute_and_judge(world, choice.plan, placed, target, spec.part, frame, obs,
                                        self.config.hold_s, self._phase_hook(rng, wrist, prober), prober,
                                        SimRobot(world, rng=rng))
        if prober is not None and prober.refused:  # the robot put it down after weighing it
            self._probe_refused(world, spec, rec, placed, target, prober, rng, target_points)
            return rec
        rec.probe = prober.records() if prober is not None else []
        rec.lift_m = float(obs.lift_m[target.body])
        rec.clearance_m = float(obs.clearance_m.get(target.body, 0.0))
        seen = self._hold_verdict(world, wrist, wm)
        m = seen.motion
        rec.hold = {"holding": seen.holding, "why": seen.why, "width_m": round(seen.width_m, 5),
                    "fell_share": None if m is None else round(m.fell, 4),
                    "moved_share": None if m is None else round(m.moved, 4),
                    "lowest_m": None if seen.lowest_m is None else round(seen.lowest_m, 4)}
        if self.config.regrasp and self.config.protocol == "robust" and not seen.holding:
            self._regrasp(world, spec, rec, placed, target, choice.plan, rng, seen, res.grasps.torque_ratio[choice.plan.index])
        return rec

    def _executor(self, wm: WorldModel, max_torque_ratio: float | None = None) -> GraspExecutor:
        """The robot's executor on its world model: the config's protocol and limits, the probe's lift segment."""
        return GraspExecutor(self.kin, WorldModelChecker(wm, self.body), protocol=self.config.protocol,
                             max_candidates=self.config.max_candidates,
                             max_torque_ratio=self.config.max_torque_ratio if max_torque_ratio is None else max_torque_ratio,
                             probe_m=0.0 if self.config.probe is None else self.config.probe.lift_m)

    def _prober(self, world: SimWorld, wm: WorldModel, rng: np.random.Generator) -> Prober | None:
        """The probe-lift decision (anypart.robot.probe) on the robot's wrist camera and its world model's plane."""
        if self.config.probe is None:
            return None
        return Prober(self.kin, self.config.probe, wrist_depth=lambda: self._wrist_depth(world, rng),
                      plane=(wm.plane.normal, wm.plane.offset_m))

    def _probe_refused(self, world: SimWorld, spec: TrialSpec, rec: TrialRecord, placed: dict, target,
                       prober: Prober, rng: np.random.Generator, first_points: np.ndarray) -> None:
        """At the probe lift the object turned in the grip (the wrist camera) or weighed more torque than the pads
        hold (the wrist sensor); the robot has put it down and backed off (``execute_plan``). Without a re-grasp
        that is the outcome: "cannot hold". With one (robust protocol): observe again, ask the cluster for three
        times the grasps and keep, after a measured torque, those whose ratio under the **measured** mass and
        centre of mass (moved with the part's observed centroid) is at most the probe's limit; after a turn, those
        at least ``regrasp_shift_m`` nearer the heavy side the wrist camera saw sink than the probed grasp, the
        farthest first (``heavy_side``, ``toward_mass``; where it cannot tell the side, those whose estimated ratio
        is below the probed one's). The best feasible one is executed, probed
        again; refused again, or none left: "cannot hold"."""
        cfg = self.config.probe
        records = prober.records()
        load = prober.loads[-1] if prober.loads else None
        rec.probe = records
        rec.first_outcome = outcomes.CANNOT_HOLD
        rec.first_try = {"chosen_rank": rec.chosen_rank, "torque_ratio": rec.torque_ratio, "probe": records[-1]}
        rec.regrasp = (f"at the probe lift the wrist camera saw the object turn {prober.turns[-1].turn_deg:.1f} degrees "
                       f"in the grip (at most {cfg.turn_deg:g})" if prober.why == "turned" else
                       f"at the probe lift the wrist sensor read a torque ratio of {load.ratio:.2f} (at most "
                       f"{cfg.max_ratio:g})") + "; put down"
        rec.outcome = outcomes.CANNOT_HOLD
        if not (self.config.regrasp and self.config.protocol == "robust"):
            return
        world.settle(240)
        seen = self._observe_again(world, spec, rec, target, rng, top_k=min(MAX_TOP_K, 3 * self.config.top_k))
        if seen is None:
            return
        wm, frame, res, pts = seen
        shift = pts.mean(0) - first_points.mean(0) if len(pts) and len(first_points) else np.zeros(3)
        grasps = res.grasps.transformed(frame["T_base_cam"])
        limit = self.config.max_torque_ratio
        if prober.why == "heavy":
            grasps.torque_ratio = measured_ratios(load, grasps.poses, shift, cfg)
            limit = cfg.max_ratio
            kept = np.arange(len(grasps))
        else:
            heavy = heavy_side(prober.motions[-1], prober.T_probe)
            T0 = prober.T_probe.copy()
            T0[:3, 3] += shift
            step = None if heavy is None else toward_mass(T0, heavy, grasps.poses)
            if step is not None:  # toward the heavy side, the farthest first
                kept = np.flatnonzero(step >= cfg.regrasp_shift_m)
                kept = kept[np.argsort(-step[kept], kind="stable")]
            else:
                kept = np.flatnonzero(grasps.torque_ratio < (rec.torque_ratio or 0.0))
        grasps = grasps.take(kept)
        choice = self._executor(wm, max_torque_ratio=limit).choose(grasps, world.q())
        rec.skipped += [f"re-grasp #{int(kept[s.index])}: {s.reason}" for s in choice.skipped]
        rec.regrasp += f"; re-observed: {len(kept)} of {len(res.grasps)} grasps kept"
        target_links = target.part_links(spec.part)
        obs = outcomes.Observation(produced=True, feasible=choice.plan is not None, target_body=target.body,
                                   target_links=target_links, cannot_hold=choice.cannot_hold or len(grasps) == 0)
        if choice.plan is None:
            rec.outcome = outcomes.classify(obs)
            return
        rec.chosen_rank = int(kept[choice.plan.index])
        rec.torque_ratio = round(float(grasps.torque_ratio[choice.plan.index]), 4)
        choice.plan.index = rec.chosen_rank
        self._seen.update(frame=frame, res=res, plan=choice.plan)
        self._second_try(world, spec, rec, placed, target, frame, obs, choice.plan, wm, rng)

    def _second_try(self, world: SimWorld, spec: TrialSpec, rec: TrialRecord, placed: dict, target, frame: dict,
                    obs: outcomes.Observation, plan, wm: WorldModel, rng: np.random.Generator) -> None:
        """A re-grasp's execution, judged: probed again where the config probes (refused again: "cannot hold")."""
        second = self._prober(world, wm, rng)
        rec.outcome = execute_and_judge(world, plan, placed, target, spec.part, frame, obs, self.config.hold_s,
                                        self._phase_hook(rng, None, second), second, SimRobot(world, rng=rng))
        rec.probe += second.records() if second is not None else []
        if second is not None and second.refused:
            rec.outcome = outcomes.CANNOT_HOLD
            return
        rec.lift_m = float(obs.lift_m[target.body])
        rec.clearance_m = float(obs.clearance_m.get(target.body, 0.0))

    def _observe_again(self, world: SimWorld, spec: TrialSpec, rec: TrialRecord, target, rng: np.random.Generator,
                       top_k: int | None = None):
        """A re-grasp's second look: the views again, a new world model, GraspPart again (``top_k`` grasps), the
        target's part points placed in the world model. (world model, frame, response, the part's base-frame
        points), or None (recorded in ``rec.skipped``) when no view could be reached or no grasp came back."""
        frames = self.capture_views(world, rng)
        rec.skipped += [f"re-grasp: {s}" for s in self.views_skipped]
        if not frames:
            rec.skipped.append("re-grasp: no observation view could be reached safely")
            return None
        wm = WorldModel.from_captures([Capture(f["depth"], f["K"], f["T_base_cam"]) for f in frames],
                                      self.config.world)
        again = TrialRecord(spec.trial_id, spec.scene, spec.target, spec.part, outcomes.NO_GRASP, rec.perception,
                            rec.grasp_backend)
        frame, res, mask = self._perceive(frames, world, target, spec, again, top_k=top_k)
        if res is None or len(res.grasps) == 0:
            rec.skipped.append(f"re-grasp: {again.error or 'no grasp'}")
            return None
        pts, _ = backproject(frame["depth"], frame["K"], mask)
        pts = transform_points(frame["T_base_cam"], pts)
        wm.set_target(pts)
        return wm, frame, res, pts

    def _phase_hook(self, rng: np.random.Generator, wrist: dict | None = None, prober: Prober | None = None):
        """What runs after each executed phase: the finger contacts for the 3D view, the wrist camera's depth at the
        close and after the hold into ``wrist`` (when given: the hold verdict's frames), the probe's frame at the
        close, then :meth:`on_phase`."""
        def phase(name: str, w: SimWorld) -> None:
            if name == "close":
                self._seen["contacts"] = w.finger_contact_points()
                if prober is not None:
                    prober.note_close(w.q())
            if wrist is not None and name in ("close", "lift + hold"):
                wrist[name] = self._wrist_depth(w, rng)
                wrist[f"{name}: tcp"] = self.kin.fk(w.q())[:3, 3]  # where the robot's joints put the TCP then
            self.on_phase(name, w)

        return phase

    def _wrist_depth(self, world: SimWorld, rng: np.random.Generator) -> tuple:
        """The wrist camera's depth now, through the sensor model, and where the robot believes the camera is."""
        f = world.capture()
        T_base_cam = self.kin.frame_pose(world.q(), "panda_hand") @ self.T_hand_cam
        return self.config.depth_noise.apply(f["depth"], f["K"].fx, f["K"].fy, rng), f["K"], T_base_cam

    def _hold_verdict(self, world: SimWorld, wrist: dict, wm: WorldModel):
        """The robot's own verdict after the lift: its finger opening and what its wrist camera saw left behind."""
        from anypart.robot.hold import verdict, wrist_verdict

        width = SimRobot(world).gripper_width()
        if "close" not in wrist or "lift + hold" not in wrist:
            return verdict(width, None)
        reach = wm.target_reach(wrist["close: tcp"])  # the object as the observation views saw it
        return wrist_verdict(width, wrist["close"], wrist["lift + hold"], wm.plane.normal, wm.plane.offset_m,
                             wrist["lift + hold: tcp"], reach)

    def _regrasp(self, world: SimWorld, spec: TrialSpec, rec: TrialRecord, placed: dict, target, tried,
                 rng: np.random.Generator, seen, tried_ratio: float) -> None:
        """Once, when the robot's own signals say it does not hold the object (:mod:`anypart.robot.hold`: the fingers
        closed on nothing, or what the wrist camera saw of the object moved in the grip): put it back down (the lift
        reversed) and open, let the scene settle, observe again from the views, ask the cluster again and execute the
        best feasible grasp away from the one that failed (after motion in the grip, one whose torque ratio is
        lower: that torque was too much; after the object turned and hung, one toward the side the wrist camera saw
        sink, the farthest first, as after a probe). The judge's outcome of the first try goes to ``first_outcome``,
        its rank, torque ratio and verdict to ``first_try``. Putting it down retraces the checked lift's own
        configurations (the swept volume checked before the lift) with the hand closed, then with it open: the object
        hanging from the pads is not in the robot's world model, as it was not during the lift."""
        from anypart.robot.motion import plan as plan_motion

        robot = SimRobot(world)
        rec.first_outcome, rec.regrasp = rec.outcome, seen.why
        turned = seen.width_m >= EMPTY_GRIP_M  # something is between the fingers: it moved in the grip
        hung = seen.motion if seen.hanging else None  # how it turned: where the camera saw it sink and rise
        if turned:
            try:  # back down the checked lift's own path, then let go
                robot.execute(plan_motion(world.q(), tried.segments.get("probe", tried.segments["lift"]).q[0], 0.1))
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
        seen = self._observe_again(world, spec, rec, target, rng)
        if seen is None:  # nothing to try: the hand is open, the object is not held
            rec.outcome = outcomes.NO_GRASP
            return
        wm, frame, res, _ = seen
        grasps = res.grasps.transformed(frame["T_base_cam"])
        near = np.linalg.norm(grasps.poses[:, :3, 3] - tried.T_base_tcp[:3, 3], axis=1) < REGRASP_MIN_SHIFT_M
        step = None
        if hung is not None:  # it turned and hung: toward the side the wrist camera saw sink, the farthest first
            heavy = heavy_side(hung, tried.T_base_tcp)
            step = None if heavy is None else toward_mass(tried.T_base_tcp, heavy, grasps.poses)
        if step is not None:
            near |= step < REGRASP_MIN_SHIFT_M
        elif turned and tried_ratio > 0:
            near |= grasps.torque_ratio >= tried_ratio
        kept = np.nonzero(~near)[0]  # the re-grasp's candidates by their rank in the cluster's new answer
        if step is not None:
            kept = kept[np.argsort(-step[kept], kind="stable")]
        grasps = grasps.take(kept)
        if len(grasps) == 0:
            rec.outcome, why = regrasp_dead_end(toward_sank=step is not None, turned=turned and tried_ratio > 0)
            rec.skipped.append("re-grasp: " + why)
            return
        choice = self._executor(wm).choose(grasps, world.q())
        rec.skipped += [f"re-grasp #{int(kept[s.index])}: {s.reason}" for s in choice.skipped]
        rec.regrasp += f"; re-observed: {len(grasps)} grasps away from the first"
        target_links = target.part_links(spec.part)
        obs = outcomes.Observation(produced=True, feasible=choice.plan is not None, target_body=target.body,
                                   target_links=target_links, cannot_hold=choice.cannot_hold)
        if choice.plan is None:
            rec.outcome = outcomes.classify(obs)
            return
        # from here the record describes the second try (the first's rank, ratio and verdict stay in first_try)
        rec.first_try = {"chosen_rank": rec.chosen_rank, "torque_ratio": rec.torque_ratio, "hold": rec.hold}
        rec.chosen_rank = int(kept[choice.plan.index])
        rec.torque_ratio = round(float(grasps.torque_ratio[choice.plan.index]), 4)
        choice.plan.index = rec.chosen_rank
        self._seen.update(frame=frame, res=res, plan=choice.plan)  # the 3D view shows the try that was judged last
        self._second_try(world, spec, rec, placed, target, frame, obs, choice.plan, wm, rng)

    def _save_images(self, spec: TrialSpec, frame, res) -> dict:
        import cv2

        from anypart.bench.overlay import draw_overlay, save_rgb

        d = os.path.join(self.out_dir, "images")
        os.makedirs(d, exist_ok=True)
        stem = spec.trial_id.replace("/", "_")
        rgb_p, ov_p = os.path.join(d, f"{stem}_rgb.png"), os.path.join(d, f"{stem}_overlay.png")
        save_rgb(rgb_p, frame["rgb"])
        cv2.imwrite(os.path.join(d, f"{stem}_depth_mm.png"), np.clip(frame["depth"] * 1000, 0, 65535).astype(np.uint16))
        save_rgb(ov_p, draw_overlay(frame["rgb"], frame["K"], res.mask if res.mask.size else None, res.box,
                                    res.grasps, label=f"{spec.target}, {spec.part}"))
        return {"rgb": rgb_p, "overlay": ov_p}


