"""Our Contact-GraspNet against cgn-pytorch's own network code on its bundled scenes.

The reference (cgn_pytorch 0.4.3, a test-only dependency with torch-geometric 2.4) needs torch-cluster's
fps / radius / knn, which do not install here: this test supplies them as plain functions (brute force; the radius
query on a KD-tree) with torch-cluster's semantics (greedy FPS from index 0; the first ``max_num_neighbors`` points by
index within r; exact k nearest). Both implementations get the same 20k points and the same
first-level sample.

Tolerance. In float64 (on the first scene) both are run and must agree to 1e-9 relative on the logits
(measured 3e-12): the same function. In float32, as served, the unnormalised logits reach 1e5 in magnitude and large terms
cancel in the heads, so summation order (we compute the first layer per source point, not per edge)
moves a few logits by up to 1e-3 relative: the float32 check is on what a grasp depends on:
confidence within 1e-3, contact points exactly equal, positions within 0.5 mm, rotation entries
within 1e-2 (measured worst: 1e-4, 0.3 mm, 3.4e-3), widths within 0.1 mm.
"""
from __future__ import annotations

import numpy as np
import pytest

torch = pytest.importorskip("torch")
pytest.importorskip("torch_geometric")
from anypart.bench.reference_cgn import knn_module, load_reference, package_dir, ref_fps, ref_knn, ref_radius

PKG = package_dir()
if PKG is None:
    pytest.skip("cgn-pytorch is not installed (make setup installs it)", allow_module_level=True)
SCENES = sorted((PKG / "scenes").glob("*.npz"))


@pytest.fixture(scope="module")
def reference():
    return load_reference()


@pytest.fixture(scope="module")
def ours():
    from anypart.grasp.backends.contact_graspnet.model import load_checkpoint

    return load_checkpoint(PKG / "checkpoints" / "current.pth")  # strict: same keys and shapes


def test_graph_ops_match_the_reference_ops():
    from anypart.grasp.backends.contact_graspnet.model import (ball_query_multi, farthest_point_sample,
                                                               knn_interpolate)

    g = torch.Generator().manual_seed(0)
    pos = torch.rand(3000, 3, generator=g) * 0.3
    idx = farthest_point_sample(pos, 256)
    assert torch.equal(idx, ref_fps(pos, ratio=256 / 3000))
    centers = pos[idx]
    for (nb, valid), r in zip(ball_query_multi(pos, centers, (0.02, 0.04)), (0.02, 0.04)):
        rows, cols = ref_radius(pos, centers, r, max_num_neighbors=64)
        for i in range(0, 256, 17):
            assert nb[i][valid[i]].tolist() == cols[rows == i].tolist()
    x = torch.rand(3000, 5, generator=g)
    tgt = torch.rand(100, 3, generator=g) * 0.3
    from torch_geometric.nn import knn_interpolate as pyg_knn_interpolate

    knn_module().knn = ref_knn
    torch.testing.assert_close(knn_interpolate(x, pos, tgt), pyg_knn_interpolate(x, pos, tgt, k=3), atol=1e-5,
                               rtol=1e-4)


@pytest.mark.slow
@pytest.mark.parametrize("scene", SCENES, ids=[s.stem for s in SCENES])
def test_same_contacts_scores_and_grasps_as_the_reference(reference, ours, scene):
    from anypart.grasp.backends.contact_graspnet.model import FoldedContactGraspNet

    pts = torch.from_numpy(np.load(scene, allow_pickle=True)["arr_0"][0]).float()
    idx0 = ref_fps(pts, ratio=2048 / pts.shape[0])
    zeros = torch.zeros(len(pts), dtype=torch.long)
    # float64: the two networks are the same function (measured: 3e-12 relative on the logits); on the first scene
    # (the reference's float64 pass is the test's slowest step: 12 s a scene)
    if scene == SCENES[0]:
        _same_function_in_float64(reference, ours, pts, idx0, zeros)
    # float32, as served: decisions and poses agree within rounding, on every scene
    with torch.inference_mode():
        r_pts, r_grasps, r_s, r_w, _, _ = reference.float()(pts[:, 3:], pcd_poses=pts, batch=zeros, idxs=idx0,
                                                            gripper_depth=0.1034, gripper_width=0.08)
        out = ours.float()(pts, idx0, gripper_depth=0.1034, gripper_width=0.08)
        folded = FoldedContactGraspNet(ours.float())(pts, idx0, gripper_depth=0.1034, gripper_width=0.08)
    for o in (out, folded):
        torch.testing.assert_close(o["points"], r_pts[0], atol=0, rtol=0)
        torch.testing.assert_close(torch.sigmoid(o["logits"]), torch.sigmoid(r_s[0]), atol=1e-3, rtol=0)
        torch.testing.assert_close(o["grasps"][:, :3, 3], r_grasps[0][:, :3, 3], atol=5e-4, rtol=0)
        torch.testing.assert_close(o["grasps"][:, :3, :3], r_grasps[0][:, :3, :3], atol=1e-2, rtol=0)
        torch.testing.assert_close(o["widths"], r_w[0], atol=1e-4, rtol=0)


def _same_function_in_float64(reference, ours, pts, idx0, zeros):
    from anypart.grasp.backends.contact_graspnet.model import FoldedContactGraspNet

    with torch.inference_mode():
        r_pts, r_grasps, r_s, r_w, _, _ = reference.double()(pts[:, 3:].double(), pcd_poses=pts.double(), batch=zeros,
                                                             idxs=idx0, gripper_depth=0.1034, gripper_width=0.08)
        out = ours.double()(pts.double(), idx0, gripper_depth=0.1034, gripper_width=0.08)
    folded = FoldedContactGraspNet(ours, torch.float64)(pts.double(), idx0, gripper_depth=0.1034, gripper_width=0.08)
    for o in (out, folded):  # the served network (batch norms folded, heads fused) is the same function too
        torch.testing.assert_close(o["points"], r_pts[0], atol=0, rtol=0)
        torch.testing.assert_close(o["logits"], r_s[0], atol=1e-7, rtol=1e-9)
        torch.testing.assert_close(o["widths"], r_w[0], atol=1e-9, rtol=0)
        # the reference builds its poses in float32 (torch.eye(4)): compare at float32 precision
        torch.testing.assert_close(o["grasps"].float(), r_grasps[0].float(), atol=2e-6, rtol=0)
