"""The trial protocol of the paper, in simulation: prompt, capture, GraspPart, execute, lift, hold, outcome.

Every trial talks to the cluster over gRPC with :class:`anypart.client.AnyPartClient`, exactly as a
remote robot would, sending its ``T_base_cam`` so grasps come back in the base frame.
"""
from __future__ import annotations

import json
import os
import time
from dataclasses import asdict, dataclass, field

import numpy as np

from anypart.errors import AnyPartError
from anypart.grasp.synthetic import look_at
from anypart.robot import outcomes
from anypart.robot.executor import GraspExecutor
from anypart.robot.objects import ObjectSpec
from anypart.robot.panda import Q_READY, PandaKinematics
from anypart.robot.sim import FINGER_JOINTS, TCP_LINK, SimWorld, TrajectoryChecker

ORIENTATIONS_DEG = (-90, -45, 0, 45, 90)  # the paper's single-object protocol
OBJECT_XY = (0.5, 0.0)  # m, base frame


@dataclass
class TrialSpec:
    trial_id: str
    scene: str  # single | multi
    objects: list[tuple[str, float, float, float]]  # (object name, x, y, yaw)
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
    n_grasps: int = 0
    chosen_rank: int | None = None
    skipped: list[str] = field(default_factory=list)
    timings_ms: dict = field(default_factory=dict)
    error: str = ""
    lift_m: float = 0.0
    images: dict = field(default_factory=dict)


def single_object_trials(library: list[ObjectSpec], seed: int = 0, repeats: int = 1) -> list[TrialSpec]:
    out = []
    for spec in library:
        for part in spec.parts:
            for deg in ORIENTATIONS_DEG:
                for r in range(repeats):
                    tid = f"single/{spec.name.replace(' ', '_')}/{part}/{deg:+d}/{r}"
                    out.append(TrialSpec(tid, "single", [(spec.name, *OBJECT_XY, float(np.radians(deg)))],
                                         spec.name, part, seed + r))
    return out


def multi_object_trials(library: list[ObjectSpec], n_scenes: int = 10, per_scene: int = 3, seed: int = 0,
                        objects_per_scene: int = 3) -> list[TrialSpec]:
    """Cluttered scenes: random non-overlapping placements, reproducible from the seed."""
    rng = np.random.default_rng(seed)
    out = []
    for s in range(n_scenes):
        idx = rng.choice(len(library), size=min(objects_per_scene, len(library)), replace=False)
        placed: list[tuple[str, float, float, float]] = []
        for i in idx:
            for _ in range(50):
                x, y = rng.uniform(0.4, 0.62), rng.uniform(-0.2, 0.2)
                if all(np.hypot(x - px, y - py) > 0.17 for _, px, py, _ in placed):
                    placed.append((library[i].name, float(x), float(y), float(rng.uniform(-np.pi, np.pi))))
                    break
        for t in range(per_scene):
            name = placed[int(rng.integers(len(placed)))][0]
            spec = next(o for o in library if o.name == name)
            part = spec.parts[int(rng.integers(len(spec.parts)))]
            out.append(TrialSpec(f"multi/{s}/{t}", "multi", placed, name, part, seed + s))
    return out


def observation_q(kin: PandaKinematics, world: SimWorld, target_xy) -> np.ndarray:
    """An arm configuration whose wrist camera looks at the target from above and behind."""
    tx, ty = target_xy
    T_base_cam = look_at((tx - 0.2, ty * 0.6, 0.42), (tx, ty, 0.02))
    T_hand_tcp = np.linalg.inv(kin.frame_pose(Q_READY, "panda_hand")) @ kin.fk(Q_READY)
    T_base_tcp = T_base_cam @ np.linalg.inv(world.camera.T_hand_cam) @ T_hand_tcp
    return kin.ik(T_base_tcp, Q_READY)


class TrialRunner:
    def __init__(self, client, library: list[ObjectSpec], perception: str = "gt", grasp_backend: str = "",
                 out_dir: str | None = None, save_images: bool = True, top_k: int = 10, timeout_s: float = 60.0):
        self.client = client
        self.library = {o.name: o for o in library}
        self.perception = perception
        self.grasp_backend = grasp_backend
        self.out_dir = out_dir
        self.save_images = save_images and out_dir is not None
        self.top_k = top_k
        self.timeout_s = timeout_s
        self.kin = PandaKinematics()

    def run(self, spec: TrialSpec) -> TrialRecord:
        rec = TrialRecord(spec.trial_id, spec.scene, spec.target, spec.part, outcomes.NO_GRASP, self.perception,
                          self.grasp_backend)
        world = SimWorld(seed=spec.seed)
        try:
            return self._run(world, spec, rec)
        finally:
            world.close()

    def _run(self, world: SimWorld, spec: TrialSpec, rec: TrialRecord) -> TrialRecord:
        placed = {name: world.add_object(self.library[name], (x, y), yaw) for name, x, y, yaw in spec.objects}
        target = placed[spec.target]
        world.settle(240)
        tx, ty, _ = spec.objects[[o[0] for o in spec.objects].index(spec.target)][1:]
        q_obs = observation_q(self.kin, world, (tx, ty))
        world.reset_arm(q_obs)
        world.settle(30)
        frame = world.capture()
        mask = world.part_mask(frame, target, spec.part)
        kw = {"mask": mask} if self.perception == "gt" else {}
        if self.perception == "gt" and not mask.any():
            rec.error = "the target part is not visible from the observation pose"
            return rec
        t0 = time.perf_counter()
        try:
            res = self.client.grasp_part(frame["rgb"], frame["depth"], frame["K"], (spec.target, spec.part),
                                         T_base_cam=frame["T_base_cam"], top_k=self.top_k, timeout=self.timeout_s,
                                         seed=spec.seed, **kw)
        except AnyPartError as e:
            rec.error = f"{e.code.name}: {e.message}"
            return rec
        rec.timings_ms = {**res.timings_ms, "client_roundtrip": (time.perf_counter() - t0) * 1000.0}
        rec.n_grasps = len(res.grasps)
        if self.save_images:
            rec.images = self._save_images(spec, frame, res)
        if rec.n_grasps == 0:
            return rec
        target_links = frozenset(l for l, n in target.links.items() if n == spec.part)
        checker = TrajectoryChecker(world, target.body)
        executor = GraspExecutor(self.kin, checker)
        t1 = time.perf_counter()
        choice = executor.choose(res.grasps_base, world.q())
        rec.timings_ms["motion_planning"] = (time.perf_counter() - t1) * 1000.0
        rec.skipped = [f"#{s.index}{' flipped' if s.flipped else ''}: {s.reason}" for s in choice.skipped]
        obs = outcomes.Observation(produced=True, feasible=choice.plan is not None, target_body=target.body,
                                   target_links=target_links)
        if choice.plan is None:
            rec.outcome = outcomes.classify(obs)
            return rec
        plan = choice.plan
        rec.chosen_rank = plan.index
        z0 = {o.body: world.object_height(o) for o in placed.values()}
        world.set_gripper(0.08)
        world.follow(plan.segments["pregrasp"].q)
        world.follow(plan.segments["approach"].q)
        world.close_gripper()
        obs.contacts_closed = world.finger_contacts()
        world.follow(plan.segments["lift"].q, settle_steps=120)  # lift, then hold 0.5 s
        obs.contacts_held = world.finger_contacts()
        obs.lift_m = {o.body: world.object_height(o) - z0[o.body] for o in placed.values()}
        rec.lift_m = float(obs.lift_m[target.body])
        obs.tcp_offset_along_m, obs.tcp_offset_lateral_m = _tcp_offsets(plan.T_base_tcp, frame, mask)
        rec.outcome = outcomes.classify(obs)
        return rec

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


def _tcp_offsets(T_base_tcp, frame, mask) -> tuple[float, float]:
    from anypart.grasp.scene import backproject

    pts, _ = backproject(frame["depth"], frame["K"], mask)
    if len(pts) == 0:
        return 0.0, 1.0
    T = frame["T_base_cam"]
    pts = pts @ T[:3, :3].T + T[:3, 3]
    d = pts - T_base_tcp[:3, 3]
    near = d[np.argmin(np.linalg.norm(d, axis=1))]
    along = float(near @ T_base_tcp[:3, 2])
    lateral = float(np.linalg.norm(near - along * T_base_tcp[:3, 2]))
    return along, lateral


def summarise(records: list[dict]) -> dict:
    n = len(records)
    counts = {c: 0 for c in outcomes.CATEGORIES}
    for r in records:
        counts[r["outcome"]] = counts.get(r["outcome"], 0) + 1
    return {"trials": n, "success_rate": (counts[outcomes.SUCCESS] / n) if n else 0.0,
            "outcomes": {k: v for k, v in counts.items()}}


def load_done(path: str) -> dict[str, dict]:
    done = {}
    if os.path.exists(path):
        with open(path) as f:
            for line in f:
                line = line.strip()
                if line:
                    r = json.loads(line)
                    done[r["trial_id"]] = r
    return done


def append_record(path: str, rec: TrialRecord) -> dict:
    d = asdict(rec)
    with open(path, "a") as f:
        f.write(json.dumps(d) + "\n")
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
