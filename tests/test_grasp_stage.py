"""The grasp stage on synthetic depth of known geometry: grasps on the part, no penetration, limits."""
from __future__ import annotations

import numpy as np
import pytest

from anypart.errors import InvalidArgument
from anypart import gripper
from anypart.grasp.backends.antipodal import AntipodalBackend
from anypart.grasp.scene import prepare_scene
from anypart.grasp.stage import Mode, predict_grasps
from anypart.geometry import look_at
from anypart.synthetic import Box, default_scene, mug, render
from tests.true_geometry import check_grasps


SCENES = [("mug", 0.0, "handle"), ("mug", 0.9, "handle"), ("mug", -0.6, "body"), ("box", 0.4, "box")]


@pytest.mark.parametrize("kind,yaw,part", SCENES)
@pytest.mark.parametrize("mode", [Mode.MASK, Mode.POST_FILTER])
def test_grasps_lie_on_the_part_and_penetrate_nothing(kind, yaw, part, mode):
    s = default_scene(kind, yaw=yaw)
    scene = prepare_scene(s.depth, s.K)
    mask = s.mask(part)
    g = predict_grasps(AntipodalBackend(), scene, mask, mode, top_k=8, seed=1)
    assert len(g) >= 1, f"no grasp on {kind}/{part}"
    assert np.all((g.widths > 0) & (g.widths <= gripper.MAX_WIDTH_M))
    check_grasps(s, g, part)  # against the true primitives, not the observed points the stage filtered on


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
    assert len(g) >= 1
    check_grasps(s, g, "handle", [p for p in prims[:4] if p.label == "handle"])  # the neighbours are true bodies too


def test_hand_height_above_the_table_is_exact_for_the_box_model():
    """The analytic lowest point of palm and fingers equals the lowest box corner, over random poses."""
    from itertools import product

    from scipy.spatial.transform import Rotation

    from anypart import gripper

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


def test_a_grasp_that_spans_a_loop_touches_the_part_by_its_contacts():
    """on_mask: a grasp whose contacts both reproject onto the part counts though its midpoint (a loop's hole) does
    not; one with a contact off the part and its midpoint off it does not."""
    from anypart.geometry import Intrinsics
    from anypart.grasp.stage import on_mask
    from anypart.grasps import GraspSet

    K = Intrinsics(500.0, 500.0, 50.0, 50.0)
    scene = type("S", (), {"K": K})()
    mask = np.zeros((100, 100), bool)
    mask[40:60, 20:26] = mask[40:60, 74:80] = True  # the loop's two arms, its hole between
    z = 0.5
    at = lambda u, v: [(u - 50) * z / 500, (v - 50) * z / 500, z]  # noqa: E731
    spans = [at(23, 50), at(77, 50)]
    half = [at(23, 50), at(50, 90)]
    g = GraspSet(np.tile(np.eye(4), (2, 1, 1)), np.full(2, 0.05), np.ones(2), np.array([spans, half]))
    assert on_mask(scene, g, mask).tolist() == [True, False]


def test_the_fingers_taper_as_their_collision_mesh_does():
    """A point 18 mm outside a finger's inner face is inside the finger near the palm and free beside its tip
    (the mesh: 26.4 mm thick at the root, 14.3 mm at the tip)."""
    import os

    import pybullet_data
    import trimesh

    from anypart import gripper
    from anypart.hand import FINGER_Z, finger_thickness_y

    w = np.array([0.03])
    root, tip = FINGER_Z[0] + 0.005, FINGER_Z[1] - 0.002
    y = w[0] / 2 + 0.018
    x = np.zeros((1, 2))
    assert list(gripper.collision_counts_xyz(x[:, :1], np.full((1, 1), y), np.full((1, 1), root), w)) == [1]
    assert list(gripper.collision_counts_xyz(x[:, :1], np.full((1, 1), y), np.full((1, 1), tip), w)) == [0]
    # the model against the mesh's own sections (finger frame: z from the root, y outward from the pad)
    mesh = trimesh.load(os.path.join(pybullet_data.getDataPath(), "franka_panda/meshes/collision/finger.obj"),
                        force="mesh")
    for z_local in (0.01, 0.03, 0.05):
        outer = mesh.section(plane_origin=[0, 0, z_local], plane_normal=[0, 0, 1]).vertices[:, 1].max()
        assert abs(finger_thickness_y(FINGER_Z[0] + z_local) - outer) < 1.5e-3, (z_local, outer)
    s = gripper.finger_samples(w, n_y=3)
    assert np.all(np.abs(s[..., 1]) <= w[0] / 2 + finger_thickness_y(s[..., 2]) + 1e-12)


def test_the_palm_keeps_its_clearance_from_what_was_observed():
    """A top-down grasp on a box whose top lies 3 mm from the palm's plate is free of the points themselves, not of
    the palm's clearance (PALM_CLEARANCE_M, 5 mm): the final check backs it off 4 mm along its approach, the box still
    between the fingers; with no clearance asked it stays where it was."""
    from anypart.grasp.collision import PALM_CLEARANCE_M, collision_free
    from anypart.grasp.stage import back_off
    from anypart.grasps import GraspSet
    from anypart.hand import PALM_PLATE_Z

    top = 0.08
    s = render([Box((0.0, 0.0, top / 2), (0.03, 0.03, top), 0.0, "box")], look_at((0.0, -0.25, 0.45), (0, 0, 0.02)))
    scene = prepare_scene(s.depth, s.K)
    T_world_tcp = np.eye(4)
    T_world_tcp[:3, :3] = np.array([[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]])  # down, closing along x
    gap = 0.003
    T_world_tcp[:3, 3] = (0.0, 0.0, top + gap + PALM_PLATE_Z[1])  # the plate's face 3 mm above the box's top
    T = np.linalg.inv(s.T_world_cam) @ T_world_tcp
    g = GraspSet(T[None], np.array([0.05]), np.ones(1), np.zeros((1, 2, 3)))
    assert PALM_CLEARANCE_M > gap
    assert collision_free(scene, g).tolist() == [True]
    assert collision_free(scene, g, palm_margin=PALM_CLEARANCE_M).tolist() == [False]
    part = scene.region_points(s.labels == 1)
    kept = back_off(scene, g, part)
    assert len(kept) == 1
    moved = (np.linalg.inv(T) @ kept.poses[0])[:3, 3]
    np.testing.assert_allclose(moved, [0.0, 0.0, -0.004], atol=1e-9)  # 4 mm back along its own approach
    assert np.allclose(back_off(scene, g, part, palm_clearance_m=0.0).poses, g.poses)
