"""Scene preparation's numerical pieces, judged against independent references (numpy's eigh, a plain
per-voxel mean, the true planes of a ray-cast scene)."""
from __future__ import annotations

import numpy as np
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.spatial import cKDTree

from anypart.grasp.scene import estimate_normals, prepare_scene, smallest_eigenvectors, voxel_downsample
from anypart.synthetic import Box, render
from anypart.geometry import look_at


@settings(max_examples=300, deadline=None)
@given(st.integers(0, 2**32 - 1), st.sampled_from(["generic", "planar", "linear", "point", "repeated"]))
def test_closed_form_smallest_eigenvector_is_an_eigenvector_of_the_smallest_eigenvalue(seed, kind):
    rng = np.random.default_rng(seed)
    scales = {"generic": rng.uniform(0.1, 2.0, 3), "planar": [1.0, rng.uniform(0.2, 1.0), 0.0],
              "linear": [1.0, 0.0, 0.0], "point": [0.0, 0.0, 0.0], "repeated": [1.0, 1e-3, 1e-3]}[kind]
    R = np.linalg.qr(rng.normal(size=(3, 3)))[0]
    pts = (rng.normal(size=(12, 3)) * np.asarray(scales) * 1e-2) @ R.T + rng.uniform(-1, 1, 3)
    pts -= pts.mean(axis=0)
    cov = (pts.T @ pts)[None]
    v = smallest_eigenvectors(cov)[0]
    lam = np.linalg.eigvalsh(cov[0])
    assert abs(np.linalg.norm(v) - 1.0) < 1e-9
    # A v = lambda_min v, measured against the spectrum's scale (holds in a repeated eigenspace too)
    assert np.linalg.norm(cov[0] @ v - lam[0] * v) <= 1e-7 * max(lam[2], 1e-30) + 1e-18


def test_closed_form_normals_equal_eigh_on_a_ray_cast_frame():
    s = render([Box((0.0, 0.0, 0.03), (0.05, 0.12, 0.06), 0.4)], look_at((0.0, -0.35, 0.45), (0.0, 0.0, 0.04)))
    scene = prepare_scene(s.depth, s.K)
    tree = cKDTree(scene.points)
    _, idx = tree.query(scene.points, k=12)
    nb = scene.points[idx] - scene.points[idx].mean(axis=1, keepdims=True)
    ref = np.linalg.eigh(np.matmul(nb.transpose(0, 2, 1), nb))[1][:, :, 0]
    dots = np.abs(np.einsum("ni,ni->n", estimate_normals(scene.points, tree), ref))
    assert np.quantile(dots, 0.999) > 1 - 1e-9 and dots.min() > 0.99


def test_voxel_downsample_is_the_mean_per_voxel():
    rng = np.random.default_rng(0)
    pts = rng.uniform(-0.3, 0.8, size=(5000, 3))
    out = voxel_downsample(pts, 0.05)
    keys = {}
    for p in pts:
        keys.setdefault(tuple(np.floor(p / 0.05).astype(int)), []).append(p)
    ref = np.array(sorted(np.mean(v, axis=0).tolist() for v in keys.values()))
    assert np.allclose(np.array(sorted(out.tolist())), ref, atol=1e-12)
    assert len(voxel_downsample(np.zeros((0, 3)), 0.05)) == 0


def test_the_table_plane_and_the_box_top_get_their_true_normals():
    s = render([Box((0.0, 0.0, 0.03), (0.05, 0.12, 0.06), 0.4)], look_at((0.0, -0.35, 0.45), (0.0, 0.0, 0.04)))
    scene = prepare_scene(s.depth, s.K)
    R_cam_world = np.linalg.inv(s.T_world_cam)[:3, :3]
    up_cam = R_cam_world @ np.array([0.0, 0.0, 1.0])  # world z in the camera frame
    pts_w = (s.T_world_cam[:3, :3] @ scene.points.T).T + s.T_world_cam[:3, 3]
    flat = (np.abs(pts_w[:, 2]) < 1e-3) | ((np.abs(pts_w[:, 2] - 0.06) < 1e-3) & (np.abs(pts_w[:, 0]) < 0.015)
                                           & (np.abs(pts_w[:, 1]) < 0.04))
    far_from_edges = flat & (np.hypot(pts_w[:, 0], pts_w[:, 1]) > 0.12) | flat & (pts_w[:, 2] > 0.03)
    dots = scene.normals[far_from_edges] @ up_cam
    assert far_from_edges.sum() > 500 and np.quantile(dots, 0.05) > 0.999


def test_a_scene_prepared_without_normals_estimates_the_same_ones_at_first_use():
    s = render([Box((0.0, 0.0, 0.03), (0.05, 0.12, 0.06), 0.4)], look_at((0.0, -0.35, 0.45), (0.0, 0.0, 0.04)))
    eager, lazy = prepare_scene(s.depth, s.K), prepare_scene(s.depth, s.K, normals=False)
    assert lazy._normals is None and eager._normals is not None
    assert np.array_equal(lazy.points, eager.points) and np.array_equal(lazy.up, eager.up)
    assert np.array_equal(lazy.normals, eager.normals)
    assert lazy.normals is lazy.normals  # estimated once


def test_the_grasp_server_prepares_normals_only_for_the_quality_ranking():
    import asyncio

    from anypart.codec import encode_depth, encode_intrinsics
    from anypart.grasp.backends.antipodal import AntipodalBackend
    from anypart.grasp.server import GraspServicer
    from anypart.v1 import grasp_pb2

    s = render([Box((0.0, 0.0, 0.03), (0.05, 0.12, 0.06), 0.4)], look_at((0.0, -0.35, 0.45), (0.0, 0.0, 0.04)))
    for ranking, has_normals in (("backend", False), ("quality", True)):
        servicer = GraspServicer(AntipodalBackend(), ranking=ranking, shm_dir="")
        servicer.backend.load()
        servicer.ready = True
        req = grasp_pb2.PrepareSceneRequest(scene_key="r", depth=encode_depth(s.depth),
                                            intrinsics=encode_intrinsics(s.K))
        asyncio.run(servicer.PrepareScene(req, None))
        assert (servicer.cache.get("r")._normals is not None) is has_normals, ranking


def test_a_part_is_back_projected_once_per_scene_and_mask_for_the_planner_and_the_stage(monkeypatch):
    import anypart.grasp.scene as scene_mod
    from anypart.geometry import backproject
    from anypart.grasp.registry import GRASP_BACKENDS
    from anypart.grasp.stage import predict_grasps

    s = render([Box((0.0, 0.0, 0.03), (0.05, 0.12, 0.06), 0.4)], look_at((0.0, -0.35, 0.45), (0.0, 0.0, 0.04)))
    scene = prepare_scene(s.depth, s.K)
    pts, rc = backproject(s.depth, s.K)
    z_world = pts @ s.T_world_cam[2, :3] + s.T_world_cam[2, 3]
    mask = np.zeros(s.depth.shape, bool)
    mask[rc[z_world > 0.01, 0], rc[z_world > 0.01, 1]] = True  # the box, above the table
    calls = []
    monkeypatch.setattr(scene_mod, "backproject", lambda *a: calls.append(a) or backproject(*a))
    b = GRASP_BACKENDS.create("antipodal")
    b.load()
    assert len(predict_grasps(b, scene, mask, top_k=3)) >= 1
    assert len(calls) == 1 and calls[0][2] is mask  # the planner's and the stage's part points: one back-projection
    pts = scene.region_points(mask)
    assert not pts.flags.writeable and np.array_equal(pts, backproject(s.depth, s.K, mask)[0])
    assert np.array_equal(scene.frame_points, backproject(s.depth, s.K)[0]) and scene.frame_points is scene.frame_points
