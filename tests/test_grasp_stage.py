"""The grasp stage on synthetic depth of known geometry: grasps on the part, no penetration, limits."""
from __future__ import annotations

import numpy as np
import pytest

from anypart.errors import InvalidArgument
from anypart.grasp import gripper
from anypart.grasp.backends.antipodal import AntipodalBackend
from anypart.grasp.scene import prepare_scene
from anypart.grasp.collision import collision_free
from anypart.grasp.stage import Mode, on_mask, predict_grasps
from anypart.geometry import look_at
from anypart.grasp.synthetic import Box, default_scene, mug, render


def _hand_points_world(T_world_grasp, width):
    """Corners of the finger and palm boxes in the world frame."""
    pts = []
    for name, (lo, hi) in gripper.boxes(width).items():
        if name == "closing":
            continue
        for corner in np.array(np.meshgrid(*zip(lo, hi))).T.reshape(-1, 3):
            pts.append(T_world_grasp[:3, :3] @ corner + T_world_grasp[:3, 3])
    return np.array(pts)


def _inside_primitive(p, prim):
    if isinstance(prim, Box):
        c, s = np.cos(prim.yaw), np.sin(prim.yaw)
        R = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
        local = (p - np.asarray(prim.center)) @ R
        return np.all(np.abs(local) < np.asarray(prim.size) / 2 - 1e-3, axis=1)
    d = p - np.asarray(prim.center)
    return (d[:, 0] ** 2 + d[:, 1] ** 2 < (prim.radius - 1e-3) ** 2) & (np.abs(d[:, 2]) < prim.height / 2 - 1e-3)


SCENES = [("mug", 0.0, "handle"), ("mug", 0.9, "handle"), ("mug", -0.6, "body"), ("box", 0.4, "box")]


@pytest.mark.parametrize("kind,yaw,part", SCENES)
@pytest.mark.parametrize("mode", [Mode.MASK, Mode.POST_FILTER])
def test_grasps_lie_on_the_part_and_penetrate_nothing(kind, yaw, part, mode):
    s = default_scene(kind, yaw=yaw)
    scene = prepare_scene(s.depth, s.K)
    mask = s.mask(part)
    g = predict_grasps(AntipodalBackend(), scene, mask, mode, top_k=8, seed=1)
    assert len(g) >= 1, f"no grasp on {kind}/{part}"
    assert on_mask(scene, g, mask).all()
    assert np.all((g.widths > 0) & (g.widths <= gripper.MAX_WIDTH_M))
    assert collision_free(scene, g).all()
    # the contact midpoint lies on the requested part's primitive (world frame, within 1.5 cm)
    part_prims = [p for p in s.primitives if p.label == part]
    for T_cam, contacts, width in zip(g.poses, g.contacts, g.widths):
        T_w = s.T_world_cam @ T_cam
        hand = _hand_points_world(T_w, width)
        assert hand[:, 2].min() > -0.002, "the hand goes below the table"
        for prim in s.primitives:
            assert not _inside_primitive(hand, prim).any(), "a hand corner lies inside an object"
        mid_w = s.T_world_cam[:3, :3] @ contacts.mean(0) + s.T_world_cam[:3, 3]
        near = np.inf
        for prim in part_prims:
            c = np.asarray(prim.center)
            near = min(near, np.linalg.norm(mid_w[:2] - c[:2]) - (getattr(prim, "radius", 0.0)
                                                                      or np.linalg.norm(prim.size[:2]) / 2))
        assert near < 0.015


def test_deterministic_with_a_seed(mug_scene):
    scene = prepare_scene(mug_scene.depth, mug_scene.K)
    m = mug_scene.mask("handle")
    a = predict_grasps(AntipodalBackend(), scene, m, seed=3)
    b = predict_grasps(AntipodalBackend(), scene, m, seed=3)
    np.testing.assert_array_equal(a.poses, b.poses)


def test_bad_masks_give_clear_errors(mug_scene):
    scene = prepare_scene(mug_scene.depth, mug_scene.K)
    with pytest.raises(InvalidArgument, match="empty"):
        predict_grasps(AntipodalBackend(), scene, np.zeros_like(mug_scene.depth, bool))
    sky = render([], look_at((0, -0.3, 0.4), (0, 0, 0)), table=False)  # nothing in view: no depth anywhere
    with pytest.raises(InvalidArgument, match="fewer than 10 valid"):
        prepare_scene(sky.depth, sky.K)
    holes = mug_scene.depth.copy()
    m = mug_scene.mask("handle")
    holes[m] = 0.0
    with pytest.raises(InvalidArgument, match="valid depth"):
        predict_grasps(AntipodalBackend(), prepare_scene(holes, mug_scene.K), m)
    with pytest.raises(InvalidArgument, match="mask is"):
        predict_grasps(AntipodalBackend(), scene, np.ones((10, 10), bool))


def test_cluttered_scene_grasps_avoid_neighbours():
    prims = mug(0.0, 0.0, 0.5) + [Box((0.09, 0.07, 0.04), (0.05, 0.05, 0.08), 0.2, "box")] + \
        mug(-0.1, 0.05, -0.8, color=(30, 160, 60))
    s = render(prims, look_at((0.0, -0.38, 0.5), (0, 0.02, 0.03)))
    scene = prepare_scene(s.depth, s.K)
    handles = [i + 1 for i, p in enumerate(prims[:4]) if p.label == "handle"]
    m = np.isin(s.labels, handles)
    g = predict_grasps(AntipodalBackend(), scene, m, top_k=6, seed=0)
    assert len(g) >= 1 and collision_free(scene, g).all()


def test_hand_height_above_the_table_is_exact_for_the_box_model():
    """The analytic lowest point of palm and fingers equals the lowest box corner, over random poses."""
    from itertools import product

    from scipy.spatial.transform import Rotation

    from anypart.grasp import gripper

    rng = np.random.default_rng(3)
    up = np.array([0.1, -0.2, 1.0]) / np.linalg.norm([0.1, -0.2, 1.0])
    d = -0.05
    R = Rotation.random(64, random_state=3).as_matrix()
    centers = rng.normal(0, 0.1, (64, 3))
    widths = rng.uniform(0, gripper.MAX_WIDTH_M, 64)
    got = gripper.lowest_above_plane(R, centers, widths, up, d)
    for a in range(64):
        lows = []
        for lo, hi in (v for k, v in gripper.boxes(widths[a]).items() if k != "closing"):
            for corner in product(*zip(lo, hi)):
                lows.append(up @ (centers[a] + R[a] @ np.array(corner)) + d)
        assert got[a] == pytest.approx(min(lows), abs=1e-12)
    # approach straight down onto the table 0.2 m below: the fingertips are the lowest point
    down = np.diag([1.0, -1.0, -1.0])[None]
    assert gripper.lowest_above_plane(down, np.array([[0, 0, 0.2]]), np.array([0.04]), np.array([0, 0, 1.0]), 0.0)[0] \
        == pytest.approx(0.2 - gripper.FINGER_Z[1])
