"""The world of objects: any file rests on the table, meshes collide as they look, seeds vary what should vary,
runs resume only with their own options, objects from outside are validated."""
from __future__ import annotations

import json
import pathlib

import numpy as np
import pytest

from anypart.robot.objects import ObjectSpec, load_library, read_object


def _centred_urdf(path: pathlib.Path) -> pathlib.Path:
    """A two-part object whose URDF frame is at its centre (as many object sets are authored)."""
    path.write_text("""<?xml version="1.0"?>
<robot name="green block">
  <link name="body"><inertial><mass value="0.3"/><inertia ixx="1e-4" ixy="0" ixz="0" iyy="1e-4" iyz="0" izz="1e-4"/></inertial>
    <visual><geometry><box size="0.06 0.06 0.10"/></geometry></visual>
    <collision><geometry><box size="0.06 0.06 0.10"/></geometry></collision></link>
  <link name="knob"><inertial><mass value="0.02"/><inertia ixx="1e-6" ixy="0" ixz="0" iyy="1e-6" iyz="0" izz="1e-6"/></inertial>
    <visual><origin xyz="0 0 0.06"/><geometry><cylinder radius="0.012" length="0.02"/></geometry></visual>
    <collision><origin xyz="0 0 0.06"/><geometry><cylinder radius="0.012" length="0.02"/></geometry></collision></link>
  <joint name="j" type="fixed"><parent link="body"/><child link="knob"/></joint>
</robot>
""")
    return path


def test_an_object_with_its_frame_at_its_centre_rests_on_the_table_and_keeps_its_parts(tmp_path):
    from anypart.robot.sim import SimWorld

    spec = read_object(_centred_urdf(tmp_path / "block.urdf"))
    w = SimWorld(robot=False)
    try:
        obj = w.add_object(spec, (0.5, 0.0), 0.3)
        assert abs(w.lowest_point(obj.body) - 0.001) < 1e-4  # by its lowest point, not its frame
        poses = w.settle_objects(240)
        assert abs(w.lowest_point(obj.body)) < 0.003  # on the table, not half inside it or thrown off
        assert abs(poses[0]["position_m"][2] - 0.05) < 0.003  # its centre frame settles 5 cm up
        assert np.hypot(poses[0]["position_m"][0] - 0.5, poses[0]["position_m"][1]) < 0.005
        f = w.render(_look_down(0.5, 0.0), __import__("anypart.robot.camera", fromlist=["D435"]).D435[(640, 480)], 640, 480)
        assert w.part_mask(f, obj, "knob").sum() > 50 and w.part_mask(f, obj, "body").sum() > 500
    finally:
        w.close()


def _look_down(x, y, z=0.5):
    from anypart.geometry import look_at

    return look_at((x - 0.05, y, z), (x, y, 0.0))


def test_an_object_that_does_not_rest_is_an_error_naming_it(tmp_path):
    from anypart.robot.sim import ObjectRestError, SimWorld

    spec = read_object(_centred_urdf(tmp_path / "block.urdf"))
    w = SimWorld(robot=False)
    try:
        # upside down on its small knob, a little off balance: it falls over
        from scipy.spatial.transform import Rotation

        w.add_object(spec, (0.5, 0.0), 0.0, tuple(Rotation.from_euler("xy", [180, 12], degrees=True).as_quat()))
        with pytest.raises(ObjectRestError, match="green block.*fell over"):
            w.settle_objects(480)
    finally:
        w.close()


def test_the_library_is_a_world_of_many_types_and_parts_with_one_held_out_split():
    from typer.testing import CliRunner

    from anypart.cli import app
    from anypart.robot.objects.families import FAMILIES
    from anypart.robot.objects.split import HELD_OUT_PART_WORDS, HELD_OUT_TYPES, check_split, trained_types

    check_split()
    res = CliRunner().invoke(app, ["sim", "objects", "--json"])
    assert res.exit_code == 0, res.output
    out = json.loads(res.output.strip().splitlines()[-1])
    assert out["n_types"] == len(FAMILIES) >= 40 and out["n_part_names"] >= 30
    assert out["n_held_out"] >= 0.25 * out["n_types"]
    assert {t for t, v in out["types"].items() if v["held_out"]} == set(HELD_OUT_TYPES)
    trained_words = {p for t in trained_types() for p in FAMILIES[t].parts}
    assert not trained_words & set(HELD_OUT_PART_WORDS) and set(out["held_out_part_words"]) == set(HELD_OUT_PART_WORDS)
    # the first 16 types stay
    assert {"mug", "cup", "knife", "hammer", "screwdriver", "spatula", "frying pan", "bottle", "wrench", "spoon",
            "spray bottle", "scissors", "toothbrush", "paint brush", "ladle", "pliers"} <= set(FAMILIES)


def test_shipped_objects_pass_validation_and_have_real_masses():
    from anypart.robot.objects.external import validate_object
    from anypart.robot.objects.families import FAMILIES, default_variant

    for spec in load_library():
        validate_object(spec, check_rest=False)
    masses = {t: default_variant(t).mass_kg() for t in FAMILIES}
    assert 0.15 < masses["mug"] < 0.45 and 0.6 < masses["hammer"] < 1.3 and masses["comb"] < 0.05
    frictions = [f for t in FAMILIES for _, f in default_variant(t).materials.values()]
    assert min(frictions) <= 0.55  # steel and glass parts: friction as low as real objects have it


def test_a_mesh_vessel_collides_as_it_looks(tmp_path):
    """A bowl's body is a revolved thin wall: its collision pieces lie on its visual surface, and a ball dropped
    into it lands inside (a single convex hull would hold it above the rim)."""
    from scipy.spatial import cKDTree

    from anypart.robot.objects.families import default_variant
    from anypart.robot.objects.shapes import read_obj_groups
    from anypart.robot.sim import SimWorld

    v = default_variant("bowl")
    path = pathlib.Path(v.write(tmp_path / "bowl.urdf"))
    vis = np.array([[float(x) for x in ln.split()[1:4]] for ln in (tmp_path / "bowl__body_0.obj").read_text().splitlines()
                    if ln.startswith("v ")])
    col = np.concatenate(read_obj_groups(tmp_path / "bowl__body_0_collision.obj"))
    # every collision vertex within 1.5 mm of the visual surface's vertices (same sections)
    d, _ = cKDTree(vis).query(col)
    assert d.max() < 0.0015, d.max()
    h = v.params["h"]
    w = SimWorld(robot=False)
    try:
        obj = w.add_object(read_object(path), (0.5, 0.0), 0.0)
        w.settle_objects(120)
        p = w.p
        ball = p.createMultiBody(0.01, p.createCollisionShape(p.GEOM_SPHERE, radius=0.01, physicsClientId=w.cid),
                                 basePosition=[0.5, 0.0, h + 0.1], physicsClientId=w.cid)
        w.settle(480)
        z = p.getBasePositionAndOrientation(ball, physicsClientId=w.cid)[0][2]
        assert z < 0.035, z  # on the bowl's bottom, not on a hull's top
        assert obj.body != ball
    finally:
        w.close()


def test_rest_poses_of_a_long_tool_include_its_own_and_are_cached(tmp_path, monkeypatch):
    from anypart.robot.objects import rest
    from anypart.robot.objects.families import default_variant

    monkeypatch.setattr(rest, "CACHE_DIR", tmp_path / "cache")
    spec = read_object(default_variant("hammer").write(tmp_path / "hammer.urdf"))
    poses = rest.rest_poses(spec)
    assert poses[0].up_in_object == (0.0, 0.0, 1.0) and len(poses) >= 2
    assert len(list((tmp_path / "cache").glob("*.json"))) == 1
    assert rest.rest_poses(spec) == poses


# ------------------------------------------------------------------------------------------ seeds and resume
@pytest.fixture(scope="module")
def small_lib(tmp_path_factory):
    from anypart.robot.objects.families import generate_variants

    d = tmp_path_factory.mktemp("lib")
    generate_variants(1, 3, d, types=["mug", "hammer", "pot", "spatula", "bottle"])
    return load_library(d)


def test_the_trial_seed_draws_placements_poses_and_clutter(small_lib):
    from anypart.robot.trial_specs import SINGLE_X_M, SINGLE_Y_M, distractor_library, multi_object_trials, single_object_trials

    a, b, c = (single_object_trials(small_lib, s) for s in (5, 5, 6))
    assert [t.objects for t in a] == [t.objects for t in b]
    assert [t.trial_id for t in a] == [t.trial_id for t in c]
    moved = [np.hypot(x.objects[0][1] - y.objects[0][1], x.objects[0][2] - y.objects[0][2]) for x, y in zip(a, c)]
    assert np.median(moved) > 0.02
    xs = np.array([t.objects[0][1] for t in a])
    ys = np.array([t.objects[0][2] for t in a])
    assert xs.min() >= SINGLE_X_M[0] and xs.max() <= SINGLE_X_M[1] and ys.min() >= SINGLE_Y_M[0] and ys.max() <= SINGLE_Y_M[1]
    assert xs.std() > 0.03 and ys.std() > 0.05
    assert len({t.objects[0][4] for t in a}) >= 2  # resting poses other than the file's own are drawn
    dis = distractor_library(4, 5)
    m5, m5b, m6 = (multi_object_trials(small_lib, 4, seed=s, distractors=dis) for s in (5, 5, 6))
    assert [t.objects for t in m5] == [t.objects for t in m5b]
    assert [t.objects for t in m5] != [t.objects for t in m6]
    assert sum(any(o[0].startswith("distractor ") for o in t.objects) for t in m5[::3]) >= 3  # where it fits
    assert not any(t.target.startswith("distractor ") for t in m5)


def test_a_resumed_run_with_another_option_is_refused(tmp_path):
    from anypart.robot.trial_records import append_record, load_done
    from anypart.robot.trial_specs import TrialConfigError, TrialRecord

    path = str(tmp_path / "t.jsonl")
    opts = {"seed": 3, "views": [[[0.3, 0, 0.5], [0.5, 0, 0]]], "unobserved": "free", "multi_scenes": 10}
    assert load_done(path, opts) == {}
    append_record(path, TrialRecord("single/a", "single", "red mug", "handle", "success", "gt", "antipodal"))
    assert set(load_done(path, dict(opts))) == {"single/a"}
    with pytest.raises(TrialConfigError, match="seed 3 there, 4 now"):
        load_done(path, {**opts, "seed": 4})
    with pytest.raises(TrialConfigError, match="multi_scenes.*unobserved"):
        load_done(path, {**opts, "multi_scenes": 5, "unobserved": "occupied"})
    legacy = tmp_path / "old.jsonl"
    legacy.write_text(json.dumps({"trial_id": "single/a", "outcome": "success"}) + "\n")
    with pytest.raises(TrialConfigError, match="not recorded"):
        load_done(str(legacy), opts)


def test_summaries_report_trained_and_held_out_types_apart():
    from anypart.robot.trial_records import summarise

    recs = [{"trial_id": f"t{k}", "scene": "single", "target": name, "part": "handle", "outcome": out, "stage": "none"}
            for k, (name, out) in enumerate([("red mug", "success"), ("red mug", "grippers slipped"),
                                             ("blue kettle", "success")])]
    s = summarise(recs)
    assert s["by_group"]["trained"]["trials"] == 2 and s["by_group"]["trained"]["success_rate"] == 0.5
    assert s["by_group"]["held-out"]["trials"] == 1 and s["by_group"]["held-out"]["success_rate"] == 1.0


# ------------------------------------------------------------------------------------------ objects from outside
def _write_parts(d: pathlib.Path, cfg: dict, meshes: dict) -> pathlib.Path:
    import trimesh

    for name, m in meshes.items():
        m.export(d / name)
    p = d / "thing.parts.json"
    p.write_text(json.dumps(cfg))
    return p


def test_a_mesh_object_from_outside_loads_with_coacd_collision_and_validates(tmp_path, monkeypatch):
    import trimesh

    from anypart.robot.objects import external, shapes

    monkeypatch.setattr(external, "CACHE_DIR", tmp_path / "imported")
    monkeypatch.setattr(shapes, "CACHE_DIR", tmp_path / "coacd")
    d = tmp_path / "objs"
    d.mkdir()
    body = trimesh.creation.box((60, 60, 90))  # millimetres, centred on its frame
    handle = trimesh.creation.box((15, 15, 60))
    handle.apply_translation((40, 0, 0))
    _write_parts(d, {"name": "white block", "units": "mm", "parts": {"body": "b.stl", "handle": "h.stl"},
                     "material": {"body": "ceramic", "handle": "plastic"}, "mass_kg": 0.5},
                 {"b.stl": body, "h.stl": handle})
    lib = load_library(d, validate=True)
    assert [(o.name, o.parts) for o in lib] == [("white block", ("body", "handle"))]
    pieces = external.collision_pieces(lib[0].path)
    pts = np.concatenate(pieces["body"])
    assert np.allclose(pts.min(axis=0), [-0.03, -0.03, -0.045], atol=0.004)
    assert np.allclose(pts.max(axis=0), [0.03, 0.03, 0.045], atol=0.004)


@pytest.mark.parametrize("cfg,meshes,match", [
    ({"name": "x"}, {}, "no parts"),
    ({"name": "x", "parts": {"Handle_2": "a.stl"}}, {"a.stl": "small"}, "not a word"),
    ({"name": "x", "mesh": "a.stl", "face_labels": "a.txt", "part_names": ["body"]}, {"a.stl": "small"},
     "unknown part names"),
    ({"name": "x", "parts": {"body": "a.stl"}}, {"a.stl": "wide"}, "cannot be spanned"),
])
def test_objects_from_outside_that_cannot_be_used_are_clear_errors(tmp_path, monkeypatch, cfg, meshes, match):
    import trimesh

    from anypart.robot.objects import external, shapes

    monkeypatch.setattr(external, "CACHE_DIR", tmp_path / "imported")
    monkeypatch.setattr(shapes, "CACHE_DIR", tmp_path / "coacd")
    built = {k: trimesh.creation.box((0.04, 0.04, 0.04) if v == "small" else (0.12, 0.12, 0.12)) for k, v in meshes.items()}
    if "face_labels" in cfg:
        (tmp_path / "a.txt").write_text("\n".join(["body"] * 6 + ["lid"] * 6) + "\n")
    _write_parts(tmp_path, cfg, built)
    with pytest.raises(external.ObjectFileError, match=match):
        load_library(tmp_path, validate=True)


def test_object_types_are_read_from_names():
    assert ObjectSpec("red milk jug", ("body",), "").type == "milk jug"
    assert ObjectSpec("green bottle", ("body",), "").type == "bottle"
    assert ObjectSpec("grey toaster", ("body",), "").type == "toaster"
    assert ObjectSpec("grey toaster", ("body",), "").group == "held-out"
    assert ObjectSpec("red mug", ("body",), "").group == "trained"


def test_the_summary_sets_the_robots_hold_verdict_against_the_judge_and_reports_torque_ratios():
    from anypart.robot import outcomes
    from anypart.robot.trial_records import summarise

    def rec(i, outcome, holding, ratio, first=None, first_try=None):
        r = {"trial_id": f"t{i}", "scene": "single", "target": "blue mug", "part": "handle", "outcome": outcome,
             "stage": "", "timings_ms": {}, "torque_ratio": ratio,
             "hold": {"holding": holding, "fell_share": None if holding is None else 0.1}}
        if first:
            r.update(first_outcome=first, regrasp="left behind", first_try=first_try or {})
        return r

    rs = [rec(0, outcomes.SUCCESS, True, 0.2), rec(1, outcomes.SLIPPED, True, 2.5),
          rec(2, outcomes.WRONG_PART, True, 0.3),  # held something up: a held lift, believed
          rec(3, outcomes.SUCCESS, False, 0.4, first=outcomes.SLIPPED, first_try={"torque_ratio": 1.8}),
          rec(4, outcomes.SLIPPED, False, 0.5, first=outcomes.SUCCESS, first_try={"torque_ratio": 0.6})]
    s = summarise(rs)
    h = s["hold_check"]
    assert (h["lifts"], h["held_and_believed"], h["held_but_doubted"], h["lost_and_noticed"], h["lost_unnoticed"]) == \
        (5, 2, 1, 1, 1), h
    t = s["torque_ratio"]  # the first tries' ratios: held 0.2 and 0.6, slipped 2.5 and 1.8
    assert t["held_median"] == pytest.approx(0.4) and t["slipped_median"] == pytest.approx(2.15)
    assert (t["slipped_above_1"], t["held_above_1"]) == (2, 0)
