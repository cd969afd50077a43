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


def _box_points(lo, hi, step=0.004):
    """The visible surface of an axis-aligned box on the z = 0 plane seen from above: its top and four sides."""
    lo, hi = np.asarray(lo, float), np.asarray(hi, float)
    xs, ys, zs = (np.arange(lo[i], hi[i] + 1e-9, step) for i in range(3))
    X, Y = np.meshgrid(xs, ys)
    top = np.stack([X.ravel(), Y.ravel(), np.full(X.size, hi[2])], 1)
    sides = []
    for x in (lo[0], hi[0]):
        Yy, Z = np.meshgrid(ys, zs)
        sides.append(np.stack([np.full(Yy.size, x), Yy.ravel(), Z.ravel()], 1))
    for y in (lo[1], hi[1]):
        Xx, Z = np.meshgrid(xs, zs)
        sides.append(np.stack([Xx.ravel(), np.full(Xx.size, y), Z.ravel()], 1))
    return np.concatenate([top] + sides)


def test_the_centre_of_mass_estimate_weighs_volume_not_seen_area():
    """A hammer-like object: a 6 x 6 x 6 cm head at x = 0 and a 2 x 2 cm bar 20 cm long along +x. Its solid's centroid
    lies at x = 2.8 cm; the centroid of its seen points (most of them on the long bar) lies far out along the bar."""
    from anypart.grasp.quality import estimate_object

    head = _box_points((-0.03, -0.03, 0.0), (0.03, 0.03, 0.06))
    bar = _box_points((0.03, -0.01, 0.0), (0.23, 0.01, 0.02))
    pts = np.concatenate([head, bar])
    scene = _scene(pts, np.tile(UP, (len(pts), 1)))
    est = estimate_object(scene, bar, GripModel())
    v_head, v_bar = 0.06 ** 3, 0.2 * 0.02 * 0.02
    true_x = (v_bar * 0.13) / (v_head + v_bar)  # the head's centroid at 0, the bar's at 0.13
    assert abs(est.com_m[0] - true_x) < 0.006, est.com_m
    assert pts[:, 0].mean() > true_x + 0.02  # what a point centroid says (2.2 cm out along the bar)
    assert abs(est.com_m[1]) < 0.004 and 0.01 < est.com_m[2] < 0.04
    # the mass: the solid's volume (within its raster's resolution) through the model's power law
    assert est.volume_m3 == pytest.approx(v_head + v_bar, rel=0.25)
    assert est.mass_kg == pytest.approx(GripModel().mass_of_volume(est.volume_m3))


def test_the_mass_grows_slower_than_the_volume():
    """The power law: a litre weighs mass_1l_kg, eight litres less than eight times that (large objects are mostly
    hollow), a tenth of a litre more than a tenth of it; nothing for no volume."""
    m = GripModel()
    assert m.mass_of_volume(1e-3) == pytest.approx(m.mass_1l_kg)
    assert m.mass_of_volume(8e-3) == pytest.approx(m.mass_1l_kg * 8 ** m.mass_exponent)
    assert m.mass_1l_kg < m.mass_of_volume(8e-3) < 8 * m.mass_1l_kg
    assert m.mass_of_volume(1e-4) > 0.1 * m.mass_1l_kg and m.mass_of_volume(0.0) == 0.0


def test_each_grasp_carries_its_torque_ratio_and_a_stronger_grip_lowers_it():
    from anypart.grasp.quality import ObjectEstimate, torque_ratio

    obj = ObjectEstimate(np.array([0.0, 0.0, 0.03]), 0.5, 100)
    near, far = _grasp((0.02, 0, 0.01), (0, 0, -1), (0, 1, 0)), _grasp((0.15, 0, 0.01), (0, 0, -1), (0, 1, 0))
    g = _set([near, far])
    ratio, lever = torque_ratio(obj, g.poses[:, :3, :3], g.poses[:, :3, 3], UP, GripModel())
    np.testing.assert_allclose(lever, [0.02, 0.15], atol=1e-9)
    cap = GripModel().torque_capacity_nm
    np.testing.assert_allclose(ratio, 0.5 * 9.81 * lever / cap, rtol=1e-9)
    strong, _ = torque_ratio(obj, g.poses[:, :3, :3], g.poses[:, :3, 3], UP, GripModel(grip_force_n=140.0))
    np.testing.assert_allclose(strong, ratio / 2, rtol=1e-9)
    # a closing axis along the lever (the weight's torque lies across it): no torque about the closing axis
    along = _grasp((0.15, 0, 0.01), (0, 0, -1), (1, 0, 0))
    g2 = _set([along])
    r2, _ = torque_ratio(obj, g2.poses[:, :3, :3], g2.poses[:, :3, 3], UP, GripModel())
    assert r2[0] == pytest.approx(0.0, abs=1e-9)


@pytest.mark.slow
def test_the_hold_model_s_capacity_is_what_the_simulated_hand_holds_at_the_lowest_friction():
    """The rig of `anypart bench hand` (a bar with a heavy head, grasped 8 cm from the head's centre of mass) at the
    world's lowest object friction: a torque 10 % under the model's capacity is held, 40 % over it slips."""
    from anypart.bench.hand import HANDLE_M, HEAD_M, WOOD_KG_M3, hold_trial
    from anypart.robot.outcomes import SLIPPED, SUCCESS

    model = GripModel()
    lever = 0.08
    bar_kg = np.prod(HANDLE_M) * WOOD_KG_M3
    bar_torque = 9.81 * bar_kg * (HEAD_M[0] / 2 + HANDLE_M[0] / 2 - lever)  # the bar turns the other way

    def head_kg(torque_nm):
        return (torque_nm / 9.81 + bar_torque / 9.81) / lever

    cap = model.torque_capacity_nm
    assert hold_trial(head_kg(0.9 * cap), model.hold_friction, lever) == SUCCESS
    assert hold_trial(head_kg(1.4 * cap), model.hold_friction, lever) == SLIPPED


class _Scripted:
    """A grasp backend double: returns a fixed candidate set and counts its calls."""

    def __init__(self, name, grasps):
        self.name, self.grasps, self.calls = name, grasps, 0

    def predict(self, scene, region, rng, max_grasps):
        self.calls += 1
        return self.grasps


def test_cascade_asks_the_next_planner_only_where_the_first_has_no_grasp(mug_scene):
    """The stage answers a cascade with the first part whose final grasps are not empty: the second part is never
    asked where the first has grasps, and answers where the first has none (its grasps, post-processed as alone)."""
    from anypart.grasp.backends.antipodal import AntipodalBackend
    from anypart.grasp.scene import prepare_scene
    from anypart.grasp.stage import on_mask, predict_grasps

    scene = prepare_scene(mug_scene.depth, mug_scene.K)
    mask = mug_scene.mask("handle")
    planned = predict_grasps(AntipodalBackend(), scene, mask, top_k=5, seed=0, ranking="backend")
    assert len(planned) >= 1
    raw = AntipodalBackend().predict(scene, mask, np.random.default_rng(0), 200)

    class Cascade:
        def __init__(self, parts):
            self.cascade = parts

    empty, full = _Scripted("empty", GraspSet()), _Scripted("full", raw)
    got = predict_grasps(Cascade([full, empty]), scene, mask, top_k=5, seed=0, ranking="backend")
    assert full.calls == 1 and empty.calls == 0 and np.allclose(got.poses, planned.poses)
    full.calls = 0
    got = predict_grasps(Cascade([empty, full]), scene, mask, top_k=5, seed=0, ranking="backend")
    assert empty.calls == 1 and full.calls == 1 and np.allclose(got.poses, planned.poses)
    assert on_mask(scene, got, mask).all()
    nothing = predict_grasps(Cascade([empty, _Scripted("also empty", GraspSet())]), scene, mask, top_k=5)
    assert len(nothing) == 0


@pytest.mark.slow
def test_cascade_backend_is_antipodal_then_contact_graspnet():
    from anypart.grasp.registry import GRASP_BACKENDS

    b = GRASP_BACKENDS.create("cascade")
    b.threads = 1  # as the server sets its thread budget: every part loads with it
    b.load()
    assert [p.name for p in b.cascade] == ["antipodal", "contact-graspnet"]
    assert [p.threads for p in b.cascade] == [1, 1] and b.loaded and not b.message


def _side_handle_scene(eye):
    """A heavy body (a 14 cm cylinder of 7 cm radius, about 0.8 kg by the mass law) with a bar handle (10 x 2 x 2 cm)
    standing out from its top along +x, 5-15 cm from its axis; rendered noise-free from ``eye``."""
    from anypart.geometry import look_at
    from anypart.synthetic import Box, Cylinder, render

    prims = [Cylinder((0.0, 0.0, 0.07), 0.07, 0.14, "body"), Box((0.12, 0.0, 0.125), (0.10, 0.02, 0.02), 0.0, "handle")]
    return render(prims, look_at(eye, (0.05, 0.0, 0.06)))


@pytest.mark.parametrize("eye", [(0.0, 0.0, 0.6), (-0.1, 0.0, 0.5)])
def test_the_roll_pass_leans_the_closing_axis_where_every_level_grasp_would_turn(eye):
    """Seen from above, the bar's sides are not seen and every grasp found closes level across it: the weight's
    torque lies about that axis, above the robot's gate (1.5). The roll pass turns those hands about the bar: the
    best found leans its closing axis out of the level and its torque ratio falls at least 40 % (under the gate)."""
    from anypart.grasp.backends.antipodal import AntipodalBackend
    from anypart.grasp.scene import prepare_scene
    from anypart.grasp.stage import on_mask, predict_grasps

    s = _side_handle_scene(eye)
    scene, mask = prepare_scene(s.depth, s.K), s.mask("handle")
    level = predict_grasps(AntipodalBackend(), scene, mask, top_k=10, seed=0, ranking="backend")  # off by default
    rolled = predict_grasps(AntipodalBackend(roll="on"), scene, mask, top_k=10, seed=0, ranking="backend")
    assert len(level) and len(rolled) and on_mask(scene, rolled, mask).all()
    assert level.torque_ratio.min() > 1.5 > rolled.torque_ratio.min()
    assert rolled.torque_ratio.min() <= 0.6 * level.torque_ratio.min()
    best = rolled.poses[int(np.argmin(rolled.torque_ratio))]
    lean_deg = np.degrees(np.arcsin(abs(best[:3, 1] @ scene.up)))
    assert lean_deg >= 30.0, lean_deg


def test_the_roll_pass_leaves_grasps_that_hold_alone():
    """Where the sides are seen and a grasp found closes across the bar upright (its torque ratio under
    ROLL_IF_RATIO), the roll pass does not run: the same grasps with it on and off."""
    from anypart.grasp.backends.antipodal import ROLL_IF_RATIO, AntipodalBackend
    from anypart.grasp.scene import prepare_scene
    from anypart.grasp.stage import predict_grasps

    s = _side_handle_scene((-0.05, 0.1, 0.5))
    scene, mask = prepare_scene(s.depth, s.K), s.mask("handle")
    on = predict_grasps(AntipodalBackend(roll="on"), scene, mask, top_k=10, seed=0, ranking="backend")
    off = predict_grasps(AntipodalBackend(roll="off"), scene, mask, top_k=10, seed=0, ranking="backend")
    assert len(on) and on.torque_ratio.min() <= ROLL_IF_RATIO
    assert not AntipodalBackend().roll  # off by default: its rule on seed 43 was not met (docs/benchmarks.md)
    np.testing.assert_array_equal(on.poses, off.poses)
