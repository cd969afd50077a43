"""One runner for the real cell and the simulator: observe, world model, GraspPart, plan, check, execute, verify.

    runner = CellRunner(robot, camera, client, CellConfig.load("cell.json"), T_hand_cam)
    result = runner.run("red mug, handle", dry_run=True)   # sees from where it stands, plans the views and the
                                                           # grasp, writes the 3D view; nothing moves

Every decision is the robot's own: views reached by Ruckig trajectories checked against the support plane, the
arm itself and what it has observed so far (a view that cannot be reached safely is skipped and recorded);
frames placed by its encoders, its model and its hand-eye calibration; grasps validated (finite rigid poses,
widths within the hand, points inside the workspace box and where it observed something) and planned and
checked by :class:`anypart.robot.executor.GraspExecutor` against its world model (a grasp the object's weight
would turn is declined: "cannot hold"); the outcome verified by its hand's opening and what its wrist camera saw
of the object rise with the hand (:mod:`anypart.robot.hold`). With a :class:`Recorder` every frame, joint state, request, response and decision is kept;
:func:`replay` re-runs perception and planning on a recording and reports where the decisions differ.
"""
from __future__ import annotations

import json
import os
import time
from dataclasses import asdict, dataclass, field

import numpy as np

from anypart.hand import EMPTY_GRIP_M
from anypart.robot.errors import RobotError
from anypart.robot.executor import MAX_TORQUE_RATIO
from anypart.options import DEFAULT_TOP_K

RECORD_FORMAT = 1  # the recording's layout (run.json "format")


@dataclass
class CellConfig:
    """The cell: where the robot may grasp, how fast it moves, where it looks (base frame, m)."""

    workspace_min_m: tuple = (0.25, -0.40, -0.02)  # grasp points outside this box are refused, m
    workspace_max_m: tuple = (0.80, 0.40, 0.40)
    dynamics_factor: float = 0.2  # of the Panda's velocity / acceleration / jerk limits, for every motion (0, 1]
    views: tuple = ()  # observation views [[eye], [look-at]]; () = anypart.robot.trials.DEFAULT_VIEWS
    table_height_m: float | None = None  # the support plane's height when known (else estimated from depth)
    plane_margin_m: float = 0.02  # arm links stay this far above the support plane on the way to a view, m
    top_k: int = DEFAULT_TOP_K  # grasps asked of the cluster
    max_candidates: int = 10  # grasps tried at most (robust protocol)
    # grasps whose torque ratio (the cluster's estimate of the weight's torque over what the pads hold) is above this
    # are declined: "cannot hold" instead of a lift and a drop (anypart.robot.executor.MAX_TORQUE_RATIO)
    max_torque_ratio: float = MAX_TORQUE_RATIO
    timeout_s: float = 60.0  # GraspPart deadline, s
    hold_s: float = 1.0  # hold after the lift before verifying, s
    # lift 2 cm first and put the object down when the wrist camera sees it turn in the grip or the wrist
    # force-torque sensor (Robot.wrench) reads more torque than the pads hold (anypart.robot.probe)
    probe: bool = False

    def validate(self) -> "CellConfig":
        lo, hi = np.asarray(self.workspace_min_m, float), np.asarray(self.workspace_max_m, float)
        if lo.shape != (3,) or hi.shape != (3,) or not (lo < hi).all():
            raise ValueError("workspace_min_m and workspace_max_m are three numbers each, min below max")
        if not 0.0 < self.dynamics_factor <= 1.0:
            raise ValueError("dynamics_factor must lie in (0, 1]")
        if not self.max_torque_ratio > 0:
            raise ValueError(f"max_torque_ratio must be > 0, got {self.max_torque_ratio!r}")
        if self.top_k < 1 or self.max_candidates < 1 or self.timeout_s <= 0 or self.hold_s < 0:
            raise ValueError("top_k and max_candidates >= 1, timeout_s > 0, hold_s >= 0")
        return self

    @classmethod
    def load(cls, path: str | None) -> "CellConfig":
        """A config from a JSON file of these fields (absent fields keep their defaults); None: the defaults."""
        if not path:
            return cls().validate()
        with open(path) as f:
            data = json.load(f)
        unknown = sorted(set(data) - set(cls.__dataclass_fields__))
        if unknown:
            raise ValueError(f"{path}: unknown cell config fields {unknown}")
        for k in ("workspace_min_m", "workspace_max_m"):
            if k in data:
                data[k] = tuple(data[k])
        if "views" in data:
            data["views"] = tuple((tuple(map(float, e)), tuple(map(float, t))) for e, t in data["views"])
        return cls(**data).validate()


@dataclass
class RunResult:
    prompt: str
    # dry run | holding | empty hand | left behind | hanging | no view | no grasp | not found | no safe plan |
    # cannot hold | failed
    outcome: str
    views_used: list = field(default_factory=list)  # indices of the views captured ("current": where it stood)
    views_skipped: list = field(default_factory=list)  # [{"view": i, "why": ...}]
    views_planned: list = field(default_factory=list)  # dry run: [{"view": i, "reachable": bool, "why": ...}]
    n_grasps: int = 0
    chosen: int | None = None  # rank of the executed (or, dry run, planned) grasp
    T_base_tcp: list | None = None  # its pose, base frame
    skipped: list = field(default_factory=list)  # grasps not taken and why
    gripper_width_m: float | None = None  # the hand's opening after the lift
    fell_share: float | None = None  # what the wrist camera saw of the object at the close that did not rise with it
    lowest_m: float | None = None  # the lowest of the object the wrist camera saw after the lift, above the table, m
    probe: list = field(default_factory=list)  # with CellConfig.probe: what the probe lift read (Prober.records)
    error: str = ""
    view3d: str = ""  # the 3D view written (dry run, or always with view3d)
    timings_ms: dict = field(default_factory=dict)


class Recorder:
    """Keeps a run: run.json (config, prompt, T_hand_cam, decisions, result), frames/NNN.npz (rgb, depth, K,
    q, T_base_cam), frames/wrist_NNN.npz (the hold check's captures at the close and after the hold),
    response.bin (the GraspPart response as received) and request.json (its options)."""

    def __init__(self, directory: str):
        self.dir = directory
        os.makedirs(os.path.join(directory, "frames"), exist_ok=True)
        self.doc: dict = {"format": RECORD_FORMAT, "frames": [], "decisions": []}

    def frame(self, view, f: dict, key: str = "frames") -> None:
        """One capture: ``view`` is the configured view's index, or "current" (where the arm stood); ``key``
        "wrist_frames" keeps the hold check's captures ("close", "lift + hold") apart from the observation."""
        self.doc.setdefault(key, [])
        n = len(self.doc[key])
        path = os.path.join(self.dir, "frames", f"{n:03d}.npz" if key == "frames" else f"wrist_{n:03d}.npz")
        K = f["K"]
        np.savez_compressed(path, rgb=f["rgb"], depth=f["depth"], K=np.array([K.fx, K.fy, K.cx, K.cy]), q=f["q"],
                            T_base_cam=f["T_base_cam"])
        self.doc[key].append({"view": view, "file": os.path.relpath(path, self.dir), "timestamp_s": f.get("timestamp_s")})

    def response(self, view: int, request: dict, raw: bytes) -> None:
        with open(os.path.join(self.dir, "response.bin"), "wb") as fh:
            fh.write(raw)
        self.doc["request"] = {"view": view, **request}

    def decision(self, what: str, **detail) -> None:
        self.doc["decisions"].append({"what": what, **detail})

    def close(self, **top) -> None:
        """Write run.json whole (a temporary file renamed over it: never half a file)."""
        self.doc.update(top)
        path = os.path.join(self.dir, "run.json")
        with open(path + ".tmp", "w") as fh:
            json.dump(self.doc, fh, indent=1, default=_jsonable)
        os.replace(path + ".tmp", path)


def _jsonable(o):
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, (np.floating, np.integer)):
        return o.item()
    raise TypeError(type(o).__name__)


class CellRunner:
    def __init__(self, robot, camera, client, config: CellConfig | None = None, T_hand_cam: np.ndarray | None = None,
                 recorder: Recorder | None = None, out_dir: str = "out/robot"):
        from anypart.robot.camera import default_T_hand_cam
        from anypart.robot.panda import PandaKinematics, validate_pose
        from anypart.robot.world_model import PandaBody, WorldModelConfig

        self.robot, self.camera, self.client = robot, camera, client
        self.config = (config or CellConfig()).validate()
        self.T_hand_cam = validate_pose(T_hand_cam) if T_hand_cam is not None else default_T_hand_cam()
        self.kin = PandaKinematics()
        self.world_config = WorldModelConfig(table_height_m=self.config.table_height_m)
        self.body = PandaBody(self.world_config)
        self.recorder = recorder
        self._cannot_hold = False
        self.out_dir = out_dir

    # ------------------------------------------------------------------ steps
    def _plane_z(self) -> float:
        """The support plane's height for view paths: the configured table height, else the base's own plane."""
        return self.config.table_height_m if self.config.table_height_m is not None else 0.0

    def views(self) -> tuple:
        from anypart.robot.trials import DEFAULT_VIEWS

        return self.config.views or DEFAULT_VIEWS

    def _capture(self) -> dict:
        f = dict(self.camera.capture())
        f["q"] = self.robot.q()  # the encoders at the capture
        f["T_base_cam"] = self.kin.frame_pose(f["q"], "panda_hand") @ self.T_hand_cam
        return f

    def observe(self, result: RunResult, move: bool = True) -> list[dict]:
        """Reach each view by a checked trajectory and capture; frames placed by the robot's own pose. With
        ``move=False`` (a dry run) one frame from where the arm stands, and each view's trajectory planned and
        checked in turn from there but not executed (``result.views_planned``; checked against the support plane
        and the arm, not against what the views would have seen). The dry run's grasp is planned on that one
        frame from where the arm stands: a real run plans on all its views from the last one, and may choose
        another grasp."""
        if not move:
            from anypart.robot.world_model import path_is_clear
            from anypart.geometry import look_at
            from anypart.robot.motion import plan

            f = self._capture()
            q_from = f["q"]
            for i, (eye, target) in enumerate(self.views()):  # chained, as a run would move
                try:
                    q_goal = self.kin.ik_camera(look_at(eye, target), self.T_hand_cam, q_from)
                    why = path_is_clear(self.body, plan(q_from, q_goal, self.config.dynamics_factor),
                                        self._plane_z(), self.config.plane_margin_m)
                except RobotError as e:
                    why = f"{type(e).__name__}: {e}"
                if not why:
                    q_from = q_goal
                result.views_planned.append({"view": i, "reachable": not why, "why": why})
            result.views_used.append("current")
            if self.recorder:
                self.recorder.frame("current", f)
            return [f]
        from anypart.geometry import look_at
        from anypart.robot.motion import plan
        from anypart.robot.world_model import view_path_problem

        frames: list[dict] = []
        for i, (eye, target) in enumerate(self.views()):
            q_now = self.robot.q()
            try:
                q_goal = self.kin.ik_camera(look_at(eye, target), self.T_hand_cam, q_now)
                traj = plan(q_now, q_goal, self.config.dynamics_factor)
                why = view_path_problem(self.body, traj, frames, self.world_config, self._plane_z(),
                                        self.config.plane_margin_m)
            except RobotError as e:
                why = f"{type(e).__name__}: {e}"
            if why:
                result.views_skipped.append({"view": i, "why": why})
                if self.recorder:
                    self.recorder.decision("skip view", view=i, why=why)
                continue
            self.robot.execute(traj)
            self.robot.hold(0.1)
            f = self._capture()
            frames.append(f)
            result.views_used.append(i)
            if self.recorder:
                self.recorder.frame(i, f)
        return frames

    def perceive(self, frames: list[dict], prompt, result: RunResult):
        """GraspPart on each frame in turn until the cluster finds the part: (frame, response) or (None, None)."""
        from anypart.client import result_from_response
        from anypart.errors import AnyPartError

        last = ""
        for i, f in enumerate(frames):
            req = self.client.build_request(f["rgb"], f["depth"], f["K"], prompt, T_base_cam=f["T_base_cam"],
                                            top_k=self.config.top_k)
            try:
                resp = self.client.grasp_part_raw(req, self.config.timeout_s)
            except AnyPartError as e:
                last = f"{e.code.name}: {e.message}"
                if self.recorder:
                    self.recorder.decision("not found in view", view=result.views_used[i], why=last)
                continue
            if self.recorder:
                self.recorder.response(result.views_used[i], {"prompt": str(prompt), "top_k": self.config.top_k},
                                       resp.SerializeToString())
            return f, result_from_response(resp)
        result.error = last
        return None, None

    def plan(self, frames: list[dict], frame: dict, res, result: RunResult):
        """The first ranked grasp that is valid, inside the workspace box and where the robot observed something,
        with a plan that passes IK, the limits and the world-model check."""
        from anypart.geometry import backproject, transform_points
        from anypart.robot.executor import GraspExecutor
        from anypart.robot.world_model import Capture, WorldModel, WorldModelChecker

        wm = WorldModel.from_captures([Capture(f["depth"], f["K"], f["T_base_cam"]) for f in frames], self.world_config)
        if res.mask.shape == frame["depth"].shape and res.mask.any():
            pts, _ = backproject(frame["depth"], frame["K"], res.mask)
            wm.set_target(transform_points(frame["T_base_cam"], pts))
        grasps = res.grasps.transformed(frame["T_base_cam"])  # by the robot's own T_base_cam, not pose_base
        lo, hi = np.asarray(self.config.workspace_min_m), np.asarray(self.config.workspace_max_m)
        inside = np.array([bool(np.all((p >= lo) & (p <= hi))) if np.isfinite(p).all() else False
                           for p in grasps.poses[:, :3, 3]]) if len(grasps) else np.zeros(0, bool)
        for i in np.flatnonzero(~inside):
            result.skipped.append(f"#{i}: outside the workspace box")
        keep = np.flatnonzero(inside)
        from anypart.robot.probe import ProbeConfig

        executor = GraspExecutor(self.kin, WorldModelChecker(wm, self.body), dynamics_factor=self.config.dynamics_factor,
                                 max_candidates=self.config.max_candidates,
                                 max_torque_ratio=self.config.max_torque_ratio,
                                 probe_m=ProbeConfig().lift_m if self.config.probe else 0.0)
        choice = executor.choose(grasps.take(keep), self.robot.q())
        self._cannot_hold = choice.cannot_hold
        result.skipped += [f"#{int(keep[s.index])}{' flipped' if s.flipped else ''}: {s.reason}" for s in choice.skipped]
        if choice.plan is not None:
            choice.plan.index = int(keep[choice.plan.index])  # its rank in the response
        return wm, choice.plan

    def execute(self, plan, result: RunResult, wm=None) -> None:
        """Run the checked plan; the wrist camera captures at the close and after the hold, and the robot's own
        verdict (:mod:`anypart.robot.hold`: finger opening, what the camera saw move in the grip) is the outcome."""
        from anypart.robot.hold import verdict, wrist_verdict
        from anypart.robot.executor import execute_plan

        from anypart.robot.probe import ProbeConfig, Prober

        wrist: dict = {}
        prober = None
        if self.config.probe and wm is not None:
            def wrist_depth():
                f = self._capture()
                return f["depth"], f["K"], f["T_base_cam"]

            prober = Prober(self.kin, ProbeConfig(), wrist_depth=wrist_depth, plane=(wm.plane.normal, wm.plane.offset_m))

        def phase(name: str) -> None:
            if name == "close" and prober is not None:
                prober.note_close(self.robot.q())
            if name in ("close", "lift + hold"):
                try:  # the camera's verdict is a second opinion: a failed capture must not stop the grasp
                    wrist[name] = self._capture()
                except Exception as e:  # noqa: BLE001 (any camera failure: recorded, the finger opening decides)
                    result.skipped.append(f"wrist capture at {name!r} failed: {type(e).__name__}: {e}")
                    return
                if self.recorder:
                    self.recorder.frame(name, wrist[name], key="wrist_frames")

        lifted = execute_plan(self.robot, plan, self.config.hold_s, phase, prober)
        result.probe = prober.records() if prober is not None else []
        if not lifted:  # put down after the probe: the pads would not hold it
            result.outcome = "cannot hold"
            result.error = f"put down after the probe lift ({prober.why})"
            return
        result.gripper_width_m = float(self.robot.gripper_width())
        seen = verdict(result.gripper_width_m, None)
        if wm is not None and len(wrist) == 2:
            a, b = wrist["close"], wrist["lift + hold"]
            try:
                reach = wm.target_reach(self.kin.fk(a["q"])[:3, 3])  # the object as the observation views saw it
                seen = wrist_verdict(result.gripper_width_m, (a["depth"], a["K"], a["T_base_cam"]),
                                     (b["depth"], b["K"], b["T_base_cam"]), wm.plane.normal, wm.plane.offset_m,
                                     self.kin.fk(b["q"])[:3, 3], reach)
            except ValueError as e:  # frames of different sizes: the camera cannot tell
                result.skipped.append(f"hold check: {e}")
        result.fell_share = None if seen.motion is None else seen.motion.fell
        result.lowest_m = seen.lowest_m
        result.outcome = "holding" if seen.holding else \
            "empty hand" if result.gripper_width_m < EMPTY_GRIP_M else "hanging" if seen.hanging else "left behind"

    # ------------------------------------------------------------------ the run
    def run(self, prompt, dry_run: bool = False, view3d: bool | None = None) -> RunResult:
        """One grasp of ``prompt`` (a "object, part" string, an instruction or an (object, part) pair). A failure
        on the way (the robot, the camera, the cluster) is recorded, with everything before it, then raised."""
        result = RunResult(str(prompt), "no grasp")
        if self.recorder:
            self.recorder.doc["prompt"] = list(prompt) if isinstance(prompt, (tuple, list)) else prompt
        self._finished = False
        self._cannot_hold = False  # set by plan(): a grasp was declined for the weight's torque and none was planned
        try:
            return self._run(prompt, dry_run, view3d, result)
        except BaseException as e:
            if not self._finished:  # a failure before the record was written: record it, then raise it
                result.outcome, result.error = "failed", f"{type(e).__name__}: {e}"
                try:
                    self._finish(result)
                except Exception:  # the record cannot be written either: the first failure is the one raised
                    pass
            raise

    def _run(self, prompt, dry_run: bool, view3d: bool | None, result: RunResult) -> RunResult:
        t0 = time.perf_counter()
        frames = self.observe(result, move=not dry_run)
        result.timings_ms["observe"] = (time.perf_counter() - t0) * 1000.0
        if not frames:
            result.outcome, result.error = "no view", "no observation view could be reached safely"
            return self._finish(result)
        t1 = time.perf_counter()
        frame, res = self.perceive(frames, prompt, result)
        result.timings_ms["grasp_part"] = (time.perf_counter() - t1) * 1000.0
        if res is None:
            result.outcome = "not found"
            return self._finish(result)
        result.n_grasps = len(res.grasps)
        t2 = time.perf_counter()
        wm, plan = self.plan(frames, frame, res, result) if len(res.grasps) else (None, None)
        result.timings_ms["plan"] = (time.perf_counter() - t2) * 1000.0
        if plan is not None:
            result.chosen, result.T_base_tcp = plan.index, np.round(plan.T_base_tcp, 6).tolist()
        if self.recorder:
            self.recorder.decision("grasp", chosen=result.chosen, skipped=list(result.skipped))
        if dry_run or view3d:
            result.view3d = self._write_view(frame, res, plan)
        if plan is None:
            result.outcome = "no grasp" if not len(res.grasps) else \
                "cannot hold" if self._cannot_hold else "no safe plan"
            return self._finish(result)
        if dry_run:
            result.outcome = "dry run"
            return self._finish(result)
        self.execute(plan, result, wm)
        return self._finish(result)

    def _finish(self, result: RunResult) -> RunResult:
        self._finished = True
        if self.recorder:
            self.recorder.close(config=asdict(self.config), T_hand_cam=self.T_hand_cam, result=asdict(result))
        return result

    def _write_view(self, frame, res, plan) -> str:
        from anypart.view3d import ViewExtras, write_view

        tcp = None
        if plan is not None:
            qs = np.concatenate([plan.segments[k].q[::20] for k in ("pregrasp", "approach", "probe", "lift")
                                 if k in plan.segments])
            tcp = np.array([self.kin.fk(q)[:3, 3] for q in qs])
        path = os.path.join(self.recorder.dir if self.recorder else self.out_dir, "view3d.html")
        return write_view(path, frame["rgb"], frame["depth"], frame["K"], mask=res.mask if res.mask.size else None,
                          box=res.box, grasps=res.grasps, T_base_cam=frame["T_base_cam"],
                          extras=ViewExtras(executed=None if plan is None else plan.index, tcp_path_m=tcp,
                                            notes=["planned, not executed" if plan is not None else "no plan"]))


# ---------------------------------------------------------------------------------------------- replay
def load_recording(directory: str) -> tuple[dict, list[dict]]:
    from anypart.geometry import Intrinsics

    with open(os.path.join(directory, "run.json")) as f:
        doc = json.load(f)
    if doc.get("format") != RECORD_FORMAT:
        raise ValueError(f"{directory}: recording format {doc.get('format')!r}, this code reads {RECORD_FORMAT}")
    frames = []
    for entry in doc["frames"]:
        z = np.load(os.path.join(directory, entry["file"]))
        frames.append({"rgb": z["rgb"], "depth": z["depth"], "K": Intrinsics(*map(float, z["K"])), "q": z["q"],
                       "T_base_cam": z["T_base_cam"]})
    return doc, frames


class _ReplayRobot:
    """The recorded arm, standing still at the joint state it planned from (nothing can move in a replay)."""

    def __init__(self, q):
        self._q = np.asarray(q, float)

    def q(self):
        return self._q

    def execute(self, traj):
        raise RobotError("a replay never moves")


def replay(directory: str, client) -> dict:
    """Perception and planning again on a recording's frames (the cluster ``client`` answers anew) and what
    differs from the recorded decisions: the chosen grasp's rank and pose."""
    doc, frames = load_recording(directory)
    cfg = CellConfig(**{**doc["config"], "workspace_min_m": tuple(doc["config"]["workspace_min_m"]),
                        "workspace_max_m": tuple(doc["config"]["workspace_max_m"]),
                        "views": tuple((tuple(e), tuple(t)) for e, t in doc["config"]["views"])})
    recorded = doc["result"]
    prompt = doc.get("prompt", recorded["prompt"])
    prompt = tuple(prompt) if isinstance(prompt, list) else prompt  # as the run was given it
    runner = CellRunner(_ReplayRobot(frames[-1]["q"] if frames else np.zeros(7)), None, client, cfg,
                        np.asarray(doc["T_hand_cam"]))
    # planning alone, on the response the run received: a difference here is the planner's, not perception's
    planned_on_recorded = None
    resp_path = os.path.join(directory, "response.bin")
    if os.path.exists(resp_path) and "request" in doc and frames:
        from anypart.client import result_from_response
        from anypart.v1 import anypart_pb2

        with open(resp_path, "rb") as fh:
            recorded_res = result_from_response(anypart_pb2.GraspPartResponse.FromString(fh.read()))
        view = doc["request"]["view"]
        views = [e["view"] for e in doc["frames"]]
        if view not in views:
            raise ValueError(f"the recorded response is of view {view!r}, which no recorded frame is")
        k = views.index(view)
        _, p = runner.plan(frames, frames[k], recorded_res, RunResult(str(prompt), ""))
        planned_on_recorded = None if p is None else p.index
    result = RunResult(str(prompt), "no grasp", views_used=list(recorded["views_used"]))
    frame, res = runner.perceive(frames, prompt, result)
    plan = None
    if res is not None and len(res.grasps):
        _, plan = runner.plan(frames, frame, res, result)
    chosen = None if plan is None else plan.index
    diffs = []
    if "request" in doc and planned_on_recorded != recorded["chosen"]:
        diffs.append(f"planning on the recorded response: recorded #{recorded['chosen']}, now #{planned_on_recorded}")
    if chosen != recorded["chosen"]:
        diffs.append(f"chosen grasp: recorded #{recorded['chosen']}, replayed #{chosen}")
    elif plan is not None and recorded["T_base_tcp"] is not None:
        d_mm = float(np.linalg.norm(plan.T_base_tcp[:3, 3] - np.asarray(recorded["T_base_tcp"])[:3, 3]) * 1000)
        if d_mm > 1.0:
            diffs.append(f"chosen grasp #{chosen} moved {d_mm:.1f} mm")
    return {"recorded": {"chosen": recorded["chosen"], "outcome": recorded["outcome"]},
            "replayed": {"chosen": chosen, "n_grasps": 0 if res is None else len(res.grasps),
                         "skipped": result.skipped, "planned_on_recorded_response": planned_on_recorded},
            "same_choice": not diffs, "differences": diffs}
