"""The main job (``anypart demo``): the local cluster, a scene, "mug, handle", a simulated grasp."""
from __future__ import annotations

import os
import time

import numpy as np

from anypart.robot.trials import TrialConfig, TrialRunner
from anypart.robot.trial_specs import TrialSpec


def _external_view(world, width=480, height=360) -> np.ndarray:
    """A fixed third-person view of the scene with the hand visible."""
    p = world.p
    from anypart.robot.sim import FINGER_JOINTS, HAND_LINK

    for link in (HAND_LINK, *FINGER_JOINTS):
        p.changeVisualShape(world.robot, link, rgbaColor=[0.9, 0.9, 0.9, 1], physicsClientId=world.cid)
    view = p.computeViewMatrix([1.05, -0.65, 0.55], [0.45, 0.0, 0.08], [0, 0, 1])
    proj = p.computeProjectionMatrixFOV(50, width / height, 0.05, 5.0)
    img = p.getCameraImage(width, height, view, proj, renderer=p.ER_TINY_RENDERER, physicsClientId=world.cid)[2]
    for link in (HAND_LINK, *FINGER_JOINTS):
        p.changeVisualShape(world.robot, link, rgbaColor=[0, 0, 0, 0], physicsClientId=world.cid)
    return np.asarray(img, np.uint8).reshape(height, width, 4)[:, :, :3].copy()


class FilmingRunner(TrialRunner):
    """A trial runner that also photographs the motion after each executed phase (the ``on_phase`` hook)."""

    def __init__(self, *a, **kw):
        super().__init__(*a, **kw)
        self.frames: list[tuple[str, np.ndarray]] = []

    def on_phase(self, name, world):
        self.frames.append((name, _external_view(world)))


def motion_strip(frames, path: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, axes = plt.subplots(1, len(frames), figsize=(4 * len(frames), 3.4))
    for ax, (name, img) in zip(np.atleast_1d(axes), frames):
        ax.imshow(img)
        ax.set_title(name)
        ax.axis("off")
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)


def run_demo(out_dir: str = "out/demo", grasp: str | None = None, detector: str | None = None,
             segmenter: str | None = None, yaw_deg: float = 30.0, console=None) -> dict:
    from anypart.client import AnyPartClient
    from anypart.cluster.launcher import LocalCluster
    from anypart.robot.objects import load_library

    say = console.print if console else print
    os.makedirs(out_dir, exist_ok=True)
    t0 = time.perf_counter()
    cluster = LocalCluster(detector, segmenter, grasp, port=0, ephemeral=True,
                           env={"HF_HUB_OFFLINE": "1", "OMP_NUM_THREADS": "1"})
    cluster.start()
    say(f"cluster up at {cluster.address} in {time.perf_counter() - t0:.1f} s")
    for p in cluster.procs.values():
        say(f"  {p.service:12s} {p.address:22s} {p.status}{'  (' + p.message[:100] + ')' if p.message else ''}")
    models_ready = all(cluster.procs[s].status == "SERVING" for s in ("detector", "segmenter"))
    perception = "models" if models_ready else "gt"
    runner_note = ("robust protocol, D435-like depth noise, a world model from 3 fixed views "
                   "(its URDF, the estimated table plane, an occupancy grid of its own depth)")
    say(f"robot: {runner_note}")
    try:
        with AnyPartClient(cluster.address, timeout_s=30) as client:
            names = {b.stage: b.name for b in client.list_backends()}
        if models_ready:
            lite_note = ("  (lite: our small RGB-D model trained on this simulator; use the foundation models on "
                         "real robots)" if "lite" in (names.get("detector"), names.get("segmenter")) else "")
            say(f"perception: detector {names.get('detector')} -> segmenter {names.get('segmenter')}{lite_note}")
        else:
            say("perception: ground-truth part masks (no detector / segmenter is serving; see `anypart models list`)")
        lib = load_library()
        mug = next(o for o in lib if o.name == "blue mug")
        distractor = next(o for o in lib if o.name == "green bottle")
        spec = TrialSpec("demo", "multi", [(mug.name, 0.5, 0.0, float(np.radians(yaw_deg))),
                                           (distractor.name, 0.52, -0.2, 0.0)], mug.name, "handle", 0)
        with AnyPartClient(cluster.address, timeout_s=120) as client:
            backend = next((b.name for b in client.list_backends() if b.stage == "grasp"), "")
            runner = FilmingRunner(client, lib, perception=perception, grasp_backend=backend, out_dir=out_dir,
                                   config=TrialConfig(view3d="all"))
            rec = runner.run(spec)
        if runner.frames:
            motion_strip(runner.frames, os.path.join(out_dir, "motion.png"))
    finally:
        cluster.stop()
    say(f"prompt: 'blue mug, handle'   grasp backend: {backend}   outcome: {rec.outcome}"
        + (f"   (lifted {rec.lift_m * 100:.1f} cm)" if rec.lift_m else "") + (f"   error: {rec.error}" if rec.error else ""))
    if rec.mask_iou is not None:
        say(f"perception vs ground truth: part mask IoU {rec.mask_iou:.2f}, object box IoU "
            f"{rec.box_iou if rec.box_iou is None else round(rec.box_iou, 2)}")
    say("timings (ms): " + ", ".join(f"{k} {v:.0f}" for k, v in rec.timings_ms.items()))
    if rec.images.get("overlay"):
        say(f"overlay: {rec.images['overlay']}")
    if rec.images.get("view3d"):
        say(f"3D view: {rec.images['view3d']} (opens offline in a browser)")
    if runner.frames:
        say(f"motion: {os.path.join(out_dir, 'motion.png')}")
    return {"outcome": rec.outcome, "perception": perception, "backends": names, "grasp_backend": backend, "timings_ms": rec.timings_ms,
            "images": rec.images, "lift_m": rec.lift_m}
