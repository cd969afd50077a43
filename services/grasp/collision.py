"""The Panda hand against the observed scene: points inside the hand, fingers in space the camera cannot see.

Used by the stage's final check and by backends that filter their own candidates (the antipodal planner),
so it lives beside them, not in the stage that calls the backends.
"""
from __future__ import annotations

import numpy as np

from anypart import gripper
from anypart.geometry import project
from anypart.grasp.scene import Scene
from anypart.grasps import GraspSet

# the palm keeps this far from every observed point at the grasp (the stage's final check; a grasp that does not
# backs off along its approach): the robot's own check sees the scene through depth noise and 4 mm voxels, and a palm
# planned against the points themselves can meet a voxel of its target (the robot then refuses the grasp)
PALM_CLEARANCE_M = 0.005
OCCLUSION_TOL_M = 0.03  # a finger's inner face (or the palm's) this far behind the observed surface: unseen volume


def in_free_space(scene: Scene, poses: np.ndarray, widths: np.ndarray) -> np.ndarray:
    """Which grasps' fingers and palm stay out of the space hidden behind observed surfaces.

    A single view does not see an object's back. A finger's inner face, or the palm's face toward the
    fingers, that projects onto a pixel whose observed depth is nearer by more than OCCLUSION_TOL_M would
    lie inside a thick hidden volume (the back of a bottle seen from the side; the body behind a handle
    approached across the view), so it counts as occupied; thin parts (handles, up to ~2 cm) may hide the
    far finger (pixels without depth count as free).
    """
    if len(poses) == 0:
        return np.zeros(0, dtype=bool)
    fingers = gripper.finger_samples(widths, n_y=1)  # (A, m, 3): the fingers' inner faces
    palm = gripper.palm_samples()
    palm = np.broadcast_to(palm, (len(fingers),) + palm.shape)
    local = np.concatenate([fingers, palm], axis=1)
    pts = np.einsum("aij,amj->ami", poses[:, :3, :3], local) + poses[:, None, :3, 3]
    flat = pts.reshape(-1, 3)
    uv = np.round(project(flat, scene.K)).astype(np.int64)
    h, w = scene.shape
    inside = (uv[:, 0] >= 0) & (uv[:, 0] < w) & (uv[:, 1] >= 0) & (uv[:, 1] < h) & (flat[:, 2] > 0)
    observed = np.zeros(len(flat))
    observed[inside] = scene.depth[uv[inside, 1], uv[inside, 0]]
    hidden = (observed > 0) & (flat[:, 2] > observed + OCCLUSION_TOL_M)
    return ~hidden.reshape(len(poses), -1).any(axis=1)


def collision_free(scene: Scene, grasps: GraspSet, margin: float = 0.0, palm_margin: float = 0.0) -> np.ndarray:
    """Which grasps' hand (palm and fingers at their width; ``margin`` and ``palm_margin`` as in
    :func:`anypart.gripper.collision_counts`) contains no scene point, with the fingers out of unseen space."""
    ok = np.zeros(len(grasps), dtype=bool)
    for i in range(len(grasps)):
        T = grasps.poses[i]
        idx = scene.tree.query_ball_point(T[:3, 3], r=gripper.REACH_M + 0.01 + palm_margin)
        if not idx:
            ok[i] = True
            continue
        local = (scene.points[idx] - T[:3, 3]) @ T[:3, :3]
        ok[i] = gripper.collision_counts(local[None], grasps.widths[i:i + 1], margin, palm_margin)[0] == 0
    return ok & in_free_space(scene, grasps.poses, grasps.widths)
