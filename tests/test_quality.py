"""The grasp-quality model: known answers (friction cone, the weight's torque), the hybrid backend."""
from __future__ import annotations

import numpy as np
import pytest
from scipy.spatial import cKDTree

from anypart.geometry import Intrinsics
from anypart.grasp.quality import GripModel, grasp_quality
from anypart.grasp.scene import Scene
from anypart.grasps import GraspSet, stack_poses

UP = np.array([0.0, 0.0, 1.0])  # these scenes are built in a z-up frame: the support plane is z = 0


def _scene(points, normals):
    points, normals = np.asarray(points, float), np.asarray(normals, float)
    tree = cKDTree(points)
    return Scene(np.zeros((2, 2), np.float32), Intrinsics(1, 1, 0, 0), points, normals, tree, points, tree, UP, 0.0, 0.0)


def _grasp(center, approach, closing, width=0.04):
    z = np.asarray(approach, float) / np.linalg.norm(approach)
    y = np.asarray(closing, float) / np.linalg.norm(closing)
    x = np.cross(y, z)
    R = np.column_stack([x, y, z])
    assert np.allclose(R.T @ R, np.eye(3)) and np.isclose(np.linalg.det(R), 1.0)  # orthonormal, right-handed
    c = np.asarray(center, float)
    return stack_poses(R[None], c[None])[0], np.stack([c - y * width / 2, c + y * width / 2])


def _set(grasps, width=0.04):
    return GraspSet(np.stack([g[0] for g in grasps]), np.full(len(grasps), width), np.ones(len(grasps)),
                    np.stack([g[1] for g in grasps]))


def test_normals_outside_the_friction_cone_score_zero():
    """A 4 cm slab (faces at x = +-0.02, normals +-x): closing along x is force closure; closing 60 degrees
    off the normals (outside the 31-degree cone of friction 0.6) scores 0."""
    yy, zz = np.meshgrid(np.linspace(-0.05, 0.05, 26), np.linspace(0.035, 0.065, 8))  # 10 x 3 cm faces
    face = np.stack([np.full(yy.size, 0.02), yy.ravel(), zz.ravel()], 1)
    pts = np.concatenate([face, face * [-1, 1, 1]])
    nrm = np.concatenate([np.tile([1.0, 0, 0], (len(face), 1)), np.tile([-1.0, 0, 0], (len(face), 1))])
    scene = _scene(pts, nrm)
    a = np.deg2rad(60)
    aligned = _grasp((0, 0, 0.05), (0, 0, -1), (1, 0, 0))
    tilted = _grasp((0, 0, 0.05), (0, 0, -1), (np.cos(a), np.sin(a), 0))
    # the tilted pads still touch the faces: put its contacts on them
    tilted = (tilted[0], np.array([[-0.02, -0.02 * np.tan(a), 0.05], [0.02, 0.02 * np.tan(a), 0.05]]))
    q, t = grasp_quality(scene, _set([aligned, tilted]), pts, GripModel(friction=0.6))
    assert t["fc"][0] == 1.0 and q[0] > 0
    assert t["fc"][1] == 0.0 and q[1] == 0.0


def test_a_grasp_near_the_centre_of_mass_beats_one_at_the_end_of_a_long_heavy_handle():
    """A pan: a heavy bowl (r 8 cm) and a 15 cm handle along +x; top-down grasps closing across the handle."""
    rng = np.random.default_rng(0)
    r, th = 0.08 * np.sqrt(rng.random(3000)), rng.uniform(0, 2 * np.pi, 3000)
    bowl = np.stack([r * np.cos(th), r * np.sin(th), np.full(3000, 0.025)], 1)
    hx = np.arange(0.082, 0.24, 0.003)  # the handle starts at the bowl's rim: one object
    hy = np.linspace(-0.012, 0.012, 7)
    X, Y = np.meshgrid(hx, hy)
    handle = np.stack([X.ravel(), Y.ravel(), np.full(X.size, 0.02)], 1)
    sides = np.concatenate([np.stack([hx, np.full_like(hx, s), np.full_like(hx, 0.012)], 1) for s in (-0.013, 0.013)])
    pts = np.concatenate([bowl, handle, sides])
    nrm = np.concatenate([np.tile(UP, (len(bowl) + len(handle), 1)),
                          np.concatenate([np.tile([0, s, 0.0], (len(hx), 1)) for s in (-1.0, 1.0)])])
    scene = _scene(pts, nrm)
    part = np.concatenate([handle, sides])
    near = _grasp((0.10, 0, 0.012), (0, 0, -1), (0, 1, 0), 0.03)
    far = _grasp((0.23, 0, 0.012), (0, 0, -1), (0, 1, 0), 0.03)
    near = (near[0], np.array([[0.10, -0.013, 0.012], [0.10, 0.013, 0.012]]))
    far = (far[0], np.array([[0.23, -0.013, 0.012], [0.23, 0.013, 0.012]]))
    q, t = grasp_quality(scene, _set([near, far], 0.03), part)
    assert t["fc"].tolist() == [1.0, 1.0]
    assert t["d_axis_m"][1] > t["d_axis_m"][0] + 0.1  # the far grasp's lever arm is 13 cm longer
    assert t["hold"][0] > t["hold"][1] and q[0] > q[1]
    # a stronger grip holds more torque: the far grasp gets better
    _, t_strong = grasp_quality(scene, _set([near, far], 0.03), part, GripModel(grip_force_n=140.0))
    assert t_strong["hold"][1] > t["hold"][1]


@pytest.mark.slow
def test_hybrid_backend_ranks_both_planners_candidates(mug_scene):
    from anypart.grasp.registry import GRASP_BACKENDS
    from anypart.grasp.scene import prepare_scene
    from anypart.grasp.stage import Mode, on_mask, predict_grasps

    b = GRASP_BACKENDS.create("hybrid")
    b.load()
    assert {p.name for p in b.parts} == {"antipodal", "contact-graspnet"}
    scene = prepare_scene(mug_scene.depth, mug_scene.K)
    g = predict_grasps(b, scene, mug_scene.mask("handle"), Mode.MASK, top_k=5, seed=0)
    assert 1 <= len(g) <= 5 and on_mask(scene, g, mug_scene.mask("handle")).all()
    assert np.all(np.diff(g.scores) <= 1e-12) and np.all((g.scores > 0) & (g.scores <= 1))
