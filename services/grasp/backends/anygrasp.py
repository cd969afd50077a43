"""AnyGrasp (licensed SDK, graspnet.net) with the paper's post-filter.

The SDK (``gsnet`` module and a license folder) cannot be installed from PyPI. When it is not
importable the server stays NOT_SERVING and answers FAILED_PRECONDITION saying how to get it.
The stage function applies the post-filter: grasps whose contacts reproject off the mask are dropped.
"""
from __future__ import annotations

import os

import numpy as np

from anypart.errors import FailedPrecondition
from anypart.grasp.base import GraspBackend
from anypart.grasp.scene import Scene, backproject
from anypart.grasps import GraspSet, stack_poses

# AnyGrasp's gripper frame: x approach, y closing (the graspnet convention); ours: z approach, y closing.
R_OURS_FROM_ANYGRASP = np.array([[0.0, 0.0, 1.0], [0.0, 1.0, 0.0], [-1.0, 0.0, 0.0]])


class AnyGraspBackend(GraspBackend):
    default_model_id = "anygrasp-sdk"

    def __init__(self, name="anygrasp", model_id=None, device=None, checkpoint: str | None = None, **options):
        super().__init__(name, model_id, device or "cuda", **options)
        self.checkpoint = checkpoint or os.environ.get("ANYGRASP_CHECKPOINT", "")

    def weights_present(self) -> bool:
        return bool(self.checkpoint) and os.path.isfile(self.checkpoint)

    def load(self) -> None:
        try:
            from gsnet import AnyGrasp  # the licensed SDK
        except ImportError:
            raise FailedPrecondition(
                "backend 'anygrasp' needs the licensed AnyGrasp SDK (module gsnet), which is not installed: "
                "request a license at https://github.com/graspnet/anygrasp_sdk, install it, and set "
                "ANYGRASP_CHECKPOINT to its checkpoint", reason="MISSING_LIBRARY") from None
        if not self.weights_present():
            raise FailedPrecondition("set ANYGRASP_CHECKPOINT to the AnyGrasp checkpoint file",
                                     reason="MISSING_WEIGHTS")

        class Cfg:
            checkpoint_path = self.checkpoint
            max_gripper_width = 0.08
            gripper_height = 0.03
            top_down_grasp = False
            debug = False

        self.net = AnyGrasp(Cfg)
        self.net.load_net()
        self.loaded = True

    def predict(self, scene: Scene, region: np.ndarray, rng: np.random.Generator, max_grasps: int) -> GraspSet:
        pts, _ = backproject(scene.depth, scene.K, region)
        lims = [*(pts.min(0) - 0.05), *(pts.max(0) + 0.05)]
        lims = [lims[0], lims[3], lims[1], lims[4], lims[2], lims[5]]
        gg, _ = self.net.get_grasp(scene.points.astype(np.float32), np.zeros_like(scene.points, np.float32),
                                   lims=lims, apply_object_mask=True, dense_grasp=False, collision_detection=True)
        if gg is None or len(gg) == 0:
            return GraspSet()
        R = np.asarray(gg.rotation_matrices) @ R_OURS_FROM_ANYGRASP.T
        t = np.asarray(gg.translations)
        depth = np.asarray(gg.depths)
        poses = stack_poses(R, t + R[:, :, 2] * depth[:, None])  # graspnet's origin sits at the finger base
        widths = np.asarray(gg.widths)
        c = poses[:, :3, 3]
        contacts = np.stack([c - R[:, :, 1] * widths[:, None] / 2, c + R[:, :, 1] * widths[:, None] / 2], 1)
        return GraspSet(poses, widths, np.asarray(gg.scores), contacts)
