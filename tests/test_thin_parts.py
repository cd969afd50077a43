"""Thin and flat parts (issue 11, item 3): known geometry, judged against the true primitives, not the planner's
own filters. A bar lying flat is closed across, square to its sides, with the pads reaching down its sides; a
thin wall (a cup's rim) is straddled with the contacts on the rim; the support plane is refit to the millimetre."""
from __future__ import annotations

import math

import numpy as np
import pytest

from anypart.geometry import look_at
from anypart import gripper
from anypart.grasp.backends.antipodal import AntipodalBackend
from anypart.grasp.scene import prepare_scene, support_plane
from anypart.grasp.stage import predict_grasps
from anypart.synthetic import Box, render
from anypart.robot.depth_sensor import DepthNoise

EYE = (0.0, -0.35, 0.45)


def _corners_world(T_world_tcp, width):
    out = []
    for name, (lo, hi) in gripper.boxes(width).items():
        if name != "closing":
            out.append(np.array(np.meshgrid(*zip(lo, hi))).T.reshape(-1, 3))
    c = np.concatenate(out)
    return c @ T_world_tcp[:3, :3].T + T_world_tcp[:3, 3]


def _inside(p, box: Box, tol=1e-3):
    c, s = math.cos(box.yaw), math.sin(box.yaw)
    R = np.array([[c, -s, 0], [s, c, 0], [0, 0, 1]])
    local = (p - np.asarray(box.center)) @ R
    return np.all(np.abs(local) < np.asarray(box.size) / 2 - tol, axis=1)


def _fingertip_height(T_world_tcp, width):
    """Height above the table (z = 0) of the lowest point of the fingers, m."""
    lo, hi = gripper.boxes(width)["finger_pos"]
    lo2, hi2 = gripper.boxes(width)["finger_neg"]
    pts = np.concatenate([np.array(np.meshgrid(*zip(a, b))).T.reshape(-1, 3) for a, b in ((lo, hi), (lo2, hi2))])
    return float((pts @ T_world_tcp[:3, :3].T + T_world_tcp[:3, 3])[:, 2].min())


def _grasps(prims, label, noise: bool, seed=0, top_k=5, **backend_options):
    s = render(prims, look_at(EYE, (0.0, 0.0, 0.02)))
    depth = s.depth
    if noise:
        depth = DepthNoise.named("d435").apply(depth, s.K.fx, s.K.fy, np.random.default_rng(seed))
    scene = prepare_scene(depth, s.K)
    mask = s.mask(label) & (depth > 0)
    g = predict_grasps(AntipodalBackend(**backend_options), scene, mask, top_k=top_k, seed=seed, ranking="backend")
    return s, g


@pytest.mark.parametrize("yaw", [0.0, 0.7, 1.6])
@pytest.mark.parametrize("noise", [False, True])
def test_a_flat_bar_is_closed_across_its_width_with_the_pads_down_its_sides(yaw, noise):
    bar = Box((0.0, 0.0, 0.006), (0.10, 0.018, 0.012), yaw, "blade")  # 10 cm x 18 mm x 12 mm, lying flat
    s, g = _grasps([bar], "blade", noise)
    assert len(g) >= 3
    across = np.array([-math.sin(yaw), math.cos(yaw), 0.0])  # the bar's width axis, world
    for T_cam, w in zip(g.poses, g.widths):
        T = s.T_world_cam @ T_cam
        cos_closing = abs(float(T[:3, 1] @ across))
        assert cos_closing >= 0.8, f"closing {np.round(T[:3, 1], 2)} is {math.degrees(math.acos(cos_closing)):.0f} deg off the bar's width"
        tip = _fingertip_height(T, w)
        assert -0.001 < tip < 0.007, f"fingertips {tip * 1000:.1f} mm above the table: the pads miss a 12 mm bar's sides"
        assert not _inside(_corners_world(T, w), bar).any(), "a finger or palm corner lies inside the bar"


def _cup(r=0.033, wall=0.003, height=0.09, rim=0.01, n=24):
    """A thin-walled cup as n wall boxes: 'body' below, 'rim' the top ``rim`` metres (the trials' families)."""
    rc, chord = r - wall / 2, 2 * r * math.tan(math.pi / n) + 0.0005
    prims = []
    for k in range(n):
        a = 2 * math.pi * k / n
        xy = (rc * math.cos(a), rc * math.sin(a))
        prims.append(Box((*xy, (height - rim) / 2), (wall, chord, height - rim), a, "body"))
        prims.append(Box((*xy, height - rim / 2), (wall, chord, rim), a, "rim"))
    prims.append(Box((0.0, 0.0, 0.003), (1.4 * r, 1.4 * r, 0.006), 0.0, "body"))  # the bottom
    return prims


@pytest.mark.parametrize("noise", [False, True])
def test_a_thin_rim_is_straddled_with_the_contacts_on_the_rim(noise):
    height, rim, r, wall = 0.09, 0.01, 0.033, 0.003
    prims = _cup(r=r, wall=wall, height=height, rim=rim)
    s, g = _grasps(prims, "rim", noise)
    assert len(g) >= 3
    for T_cam, w, contacts in zip(g.poses[:3], g.widths[:3], g.contacts[:3]):
        T = s.T_world_cam @ T_cam
        corners = _corners_world(T, w)
        assert not any(_inside(corners, b).any() for b in prims), "a finger or palm corner lies inside the cup"
        # the contacts the planner reports lie on the rim's true geometry (its 10 mm band of the 3 mm wall)
        for c in contacts @ s.T_world_cam[:3, :3].T + s.T_world_cam[:3, 3]:
            assert height - rim - 0.004 <= c[2] <= height + 0.004, f"contact at {c[2]:.3f} m is not on the rim"
            assert abs(np.hypot(c[0], c[1]) - (r - wall / 2)) <= 0.006, "contact off the wall"
    widths = np.asarray(g.widths[:3])
    assert (widths < 0.025).any(), f"no grasp straddles the 3 mm wall (widths {np.round(widths, 3)})"


def test_the_support_plane_is_refit_to_a_millimetre():
    rng = np.random.default_rng(4)
    n_true = np.array([0.05, -0.6, -0.8])
    n_true /= np.linalg.norm(n_true)
    d_true = 0.55
    # 20k points on the plane n . p + d = 0 with 1.5 mm noise along the normal, and 3k off-plane clutter
    u = np.cross(n_true, [1.0, 0, 0])
    u /= np.linalg.norm(u)
    v = np.cross(n_true, u)
    a, b = rng.uniform(-0.3, 0.3, (2, 20000))
    pts = -d_true * n_true + a[:, None] * u + b[:, None] * v + rng.normal(0, 0.0015, 20000)[:, None] * n_true
    clutter = -d_true * n_true + rng.uniform(-0.1, 0.1, (3000, 3)) + 0.05 * n_true
    n, d, _ = support_plane(np.concatenate([pts, clutter]), np.random.default_rng(0))
    assert abs(d - d_true) < 0.0005 and float(n @ n_true) > math.cos(math.radians(0.3))


def test_a_steep_wall_is_approached_down_along_it_and_closed_across_it_and_a_level_surface_is_not():
    """The planner's fourth approach (a thin wall's geometry class): on a surface steeper than 30 degrees the fingers
    come down along the surface's steepest descending tangent, closing along its normal (one finger each side of a
    slanted wall: a bowl's); a level surface gets no such approach. Camera frame: z forward, `up` toward the camera."""
    up = np.array([0.0, 0.0, -1.0])
    p = np.array([[0.05, 0.0, 0.5]])
    b = AntipodalBackend()
    wall = np.array([[1.0, 0.0, -1.0]]) / math.sqrt(2)  # a wall 45 degrees steep, facing the camera
    R, _ = b.frames(p, wall, up)
    down_along = np.array([1.0, 0.0, 1.0]) / math.sqrt(2)  # tangent to the wall, descending (away from the camera)
    along = np.abs(R[:, :, 2] @ down_along) > 0.999
    assert along.any(), "no approach down along the wall"
    assert (np.abs(R[along][:, :, 1] @ wall[0]) > math.cos(math.radians(12))).any(), "none closes across the wall"
    level = np.array([[0.0, 0.0, -1.0]])  # a surface facing up
    R_level, _ = b.frames(p, level, up)
    horizontal = np.abs(R_level[:, :, 2] @ up) < 0.5
    assert not horizontal.any(), "a level surface got an approach along it"
    shallow = np.array([[math.sin(0.3), 0.0, -math.cos(0.3)]])  # 17 degrees steep: below the 30-degree threshold
    assert len(b.frames(p, shallow, up)[0]) < len(R)


def _ring(r: float, wall: float, z0: float, height: float, label: str, n: int = 24) -> list:
    """A thin ring wall of n boxes standing on z0 (a foot ring, a lid's edge)."""
    rc, chord = r - wall / 2, 2 * r * math.tan(math.pi / n) + 0.0005
    return [Box((rc * math.cos(a), rc * math.sin(a), z0 + height / 2), (wall, chord, height), a, label)
            for a in (2 * math.pi * k / n for k in range(n))]


def test_a_short_ring_on_a_wide_body_is_pinched_with_the_fingertips():
    """A foot ring 8 mm tall on a body too wide for the hand: at the usual depths a finger reaches past the ring
    into the body; the fingertip pass (``FINGERTIP_DEPTHS_M``) pinches the ring at its top, and no finger or palm
    enters a true body."""
    from tests.true_geometry import check_grasps

    prims = [Box((0.0, 0.0, 0.02), (0.13, 0.13, 0.04), 0.0, "body")] + _ring(0.03, 0.004, 0.04, 0.008, "base")
    s, g = _grasps(prims, "base", noise=False)
    assert len(g) >= 1
    check_grasps(s, g, "base")
    for T_cam in g.poses:
        assert (s.T_world_cam @ T_cam)[2, 3] > 0.04, "the TCP lies below the ring's foot: the fingers would be in the body"



def test_a_bar_under_a_low_roof_is_reached_from_its_open_end_by_a_hand_tilted_about_its_closing_axis(monkeypatch):
    """A bar lying under a plate that covers it but for its ends (a stapler's base under its arm): every top-down,
    normal, ray and along-the-wall hand puts a finger or the palm into the plate, and so does the fingertip pass.
    The last pass turns each hand about its own closing axis (``TILTS_RAD``): the pads keep their contacts across
    the bar and the fingers come in under the plate from the open end. Judged against the true primitives."""
    from anypart.grasp.backends import antipodal
    from tests.true_geometry import check_grasps

    bar = Box((0.0, 0.0, 0.0125), (0.10, 0.02, 0.025), 0.0, "base")  # 10 cm x 2 cm x 2.5 cm on the table
    roof = Box((-0.005, 0.0, 0.05), (0.11, 0.07, 0.01), 0.0, "arm")  # 7 cm wide, 4.5-5.5 cm up, open at x > 5 cm
    s = render([bar, roof], look_at((0.25, -0.3, 0.4), (0.03, 0.0, 0.02)))
    scene = prepare_scene(s.depth, s.K)
    mask = s.mask("base") & (s.depth > 0)
    monkeypatch.setattr(antipodal, "TILTS_RAD", np.zeros(0))
    assert len(predict_grasps(AntipodalBackend(), scene, mask, top_k=5, seed=0, ranking="backend")) == 0, \
        "an untilted hand fits: the scene no longer tests the tilted pass"
    monkeypatch.undo()
    g = predict_grasps(AntipodalBackend(), scene, mask, top_k=5, seed=0, ranking="backend")
    assert len(g) >= 1
    check_grasps(s, g, "base")
    for T_cam in g.poses:
        T = s.T_world_cam @ T_cam
        assert abs(T[1, 1]) > 0.95, f"closing {np.round(T[:3, 1], 2)} is not across the bar"
        assert T[0, 2] < -0.3, f"approach {np.round(T[:3, 2], 2)} does not come in from the open end"


def test_a_tilted_hand_keeps_its_closing_axis_and_never_comes_from_behind_or_from_below():
    up = np.array([0.0, 0.0, -1.0])  # camera frame: the table's normal points at the camera
    p = np.array([[0.0, 0.0, 0.5]])
    R0, owner0 = AntipodalBackend().frames(p, np.array([[0.0, 0.0, -1.0]]), up)  # a level surface: top-down hands
    for tilt in np.deg2rad([30.0, -60.0]):
        R, owner = AntipodalBackend.tilted(R0, owner0, tilt, p, up)
        assert len(R) == len(R0)  # turned 30 or 60 degrees off vertical, every one still looks down and away
        assert np.allclose(R[:, :, 1], R0[:, :, 1])
        assert np.allclose(np.einsum("ij,ij->i", R[:, :, 2], R0[:, :, 2]), np.cos(tilt))
        assert np.allclose(np.linalg.det(R), 1.0)
    R, _ = AntipodalBackend.tilted(R0, owner0, np.deg2rad(120.0), p, up)  # 30 degrees above level: from below
    assert len(R) == 0


def test_a_palm_behind_an_observed_surface_lies_in_unseen_space_and_one_in_front_does_not():
    """The free-space check covers the palm's face toward the fingers, not only the fingers' inner faces: a hand
    whose fingers close over open space while the palm's flank reaches behind a thick surface the camera sees (the
    body beside a handle approached across the view) is not in free space."""
    from anypart.geometry import Intrinsics
    from anypart.grasp.collision import in_free_space

    K = Intrinsics(500.0, 500.0, 159.5, 119.5)
    depth = np.full((240, 320), 0.8, np.float32)  # the far scene, 0.8 m away
    depth[:120] = 0.45  # a thick surface over the image's top half (y < 0 in the camera frame)
    scene = prepare_scene(depth, K)

    def hand(y_m, z_m):  # approach along the camera's +z (from the camera side), closing along its y
        T = np.eye(4)
        T[:3, 3] = (0.0, y_m, z_m)
        return T[None]

    width = np.array([0.03])
    assert in_free_space(scene, hand(0.06, 0.60), width).tolist() == [False]  # the palm's flank behind it
    assert in_free_space(scene, hand(0.12, 0.60), width).tolist() == [True]  # the whole palm over open space
    assert in_free_space(scene, hand(0.06, 0.40), width).tolist() == [True]  # in front of the surface
    fingers_only = gripper.finger_samples(width, n_y=1)[0] + np.array([0.0, 0.06, 0.60])
    v = np.round(K.fy * fingers_only[:, 1] / fingers_only[:, 2] + K.cy)
    assert (v >= 120).all(), "a finger reaches the surface: the scene no longer tests the palm"


def _bottle(cap_m):
    return [Box((0.0, 0.0, 0.04), (0.05, 0.05, 0.08), 0.3, "body"),
            Box((0.0, 0.0, 0.095), (0.02, 0.02, 0.03), 0.3, "neck"),
            Box((0.0, 0.0, 0.1175), (cap_m, cap_m, 0.015), 0.3, "cap")]


def test_the_pads_meet_the_part_first_not_a_wider_neighbour_within_the_opening():
    """A neck 20 mm wide under a cap 25 mm wide: a cap 2.5 mm proud of the neck on each side lies inside the open
    fingers (they open 4 mm beyond the part), so nothing collides, yet closing meets the cap first and the neck is
    never touched. With the first-touch check (``FIRST_TOUCH_M``) every grasp's pads meet the neck first (judged on the
    true boxes); without it (the backend option ``first_touch_m=inf``) some meet the cap."""
    from tests.true_geometry import first_surfaces

    prims = _bottle(0.025)
    s, g = _grasps(prims, "neck", noise=False, top_k=10)
    assert len(g) >= 1
    for T_cam, w in zip(g.poses, g.widths):
        first = first_surfaces(s, T_cam, w)
        assert first == ("neck", "neck"), f"the pads meet {first} first"
    s, g = _grasps(prims, "neck", noise=False, top_k=10, first_touch_m="inf")
    firsts = [first_surfaces(s, T, w) for T, w in zip(g.poses, g.widths)]
    assert any(f != ("neck", "neck") for f in firsts), "without the check no grasp met the cap first: the case tests nothing"


@pytest.mark.parametrize("clearance_m", [0.004, 0.002])
def test_the_open_hand_keeps_the_table_clearance_it_is_given(clearance_m):
    """A blade 5 mm thick lying flat: downward approaches retreat until the open hand's lowest point is the backend's
    ``table_clearance_m`` above the refit support plane (within the plane's 1 mm refit), never lower, and the fingertips
    come down to it; an out-of-range clearance is refused before anything runs."""
    blade = Box((0.0, 0.0, 0.0025), (0.10, 0.024, 0.005), 0.4, "blade")
    s, g = _grasps([blade], "blade", noise=False, table_clearance_m=clearance_m)
    assert len(g) >= 1
    tips = [_fingertip_height(s.T_world_cam @ T, w) for T, w in zip(g.poses, g.widths)]
    assert min(tips) >= clearance_m - 0.001, f"fingertips {min(tips) * 1000:.1f} mm above the table"
    assert min(tips) <= clearance_m + 0.001, f"the lowest fingertips {min(tips) * 1000:.1f} mm: not down to the clearance"
    with pytest.raises(ValueError, match="table_clearance_m"):
        AntipodalBackend(table_clearance_m=0.5)
