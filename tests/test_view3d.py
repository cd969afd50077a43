"""The interactive 3D view: the layers it must draw, the gripper's geometry, and a real headless browser that
opens the file offline and draws the cloud (Debian's chromium; the test says so when it is not installed)."""
from __future__ import annotations

import os
import shutil
import subprocess

import numpy as np
import pytest

from anypart.grasp.backends.antipodal import AntipodalBackend
from anypart.grasp.scene import prepare_scene
from anypart.grasp.stage import predict_grasps
from anypart.hand import FINGER_Z, PALM_Z
from anypart.view3d import ViewExtras, build_figure, gripper_lines, write_view


@pytest.fixture(scope="module")
def view_inputs(mug_scene):
    s = mug_scene
    g = predict_grasps(AntipodalBackend(), prepare_scene(s.depth, s.K), s.mask("handle"), top_k=4, seed=0)
    extras = ViewExtras(executed=1, contacts_m=np.array([[0.05, 0.02, 0.08], [0.06, 0.02, 0.08]]),
                        tcp_path_m=np.array([[0.05, 0.02, 0.2], [0.05, 0.02, 0.09]]),
                        plane=(np.array([0.0, 0.0, 1.0]), 0.0), notes=["success"],
                        judge_hand=(np.diag([1.0, -1.0, -1.0, 1.0]) + np.pad([[0.05], [0.02], [0.1]], ((0, 1), (3, 0))),
                                    0.03))
    return s, g, extras


def test_gripper_wireframe_known_answer():
    L = gripper_lines(np.eye(4), 0.06)
    assert np.allclose(L[0], [0, -0.03, FINGER_Z[1]]) and np.allclose(L[3], [0, 0.03, FINGER_Z[1]])
    assert np.allclose(L[1], [0, -0.03, FINGER_Z[0]]) and np.allclose(L[-1], [0, 0, PALM_Z[0]])
    T = np.eye(4)
    T[:3, :3] = [[1, 0, 0], [0, -1, 0], [0, 0, -1]]  # approach straight down in the world
    T[:3, 3] = [0.5, 0.0, 0.1]
    tips = gripper_lines(T, 0.06)[[0, 3]]
    assert np.allclose(tips[:, 2], 0.1 - FINGER_Z[1])  # fingertips below the TCP, along the approach


def test_the_view_has_every_layer(view_inputs):
    s, g, extras = view_inputs
    fig = build_figure(s.rgb, s.depth, s.K, mask=s.mask("handle"), box=(300, 150, 420, 300), grasps=g,
                       T_base_cam=s.T_world_cam, extras=extras, title="mug, handle")
    names = [t.name for t in fig.data]
    for layer in ("scene points", "part mask", "object box", "finger contacts", "planned TCP path", "support plane",
                  "the judge's hand (a free grasp on the true geometry)"):
        assert layer in names, names
    judge = next(t for t in fig.data if t.name.startswith("the judge's hand"))
    assert np.allclose(np.array(judge.x, dtype=float)[[0, 3]], 0.05)  # its fingertips where its pose puts them
    assert np.allclose(np.array(judge.z, dtype=float)[[0, 3]], 0.1 - FINGER_Z[1])
    grasp_traces = [n for n in names if n.startswith("grasp #")]
    assert len(grasp_traces) == len(g) and "(executed)" in grasp_traces[1]
    part = next(t for t in fig.data if t.name == "part mask")
    assert len(part.x) == int((s.mask("handle") & (s.depth > 0)).sum())  # every part point is drawn
    # drawn in the base frame: the part's points lie above the table (z > 0)
    assert np.min(part.z) > -0.005 and "base frame" in fig.layout.title.text


def _screenshot(chromium, url, path):
    subprocess.run([chromium, "--headless", "--no-sandbox", "--disable-gpu", "--enable-unsafe-swiftshader",
                    "--use-angle=swiftshader", "--hide-scrollbars", "--window-size=900,700",
                    "--proxy-server=127.0.0.1:9", "--virtual-time-budget=15000",  # no network: loopback, closed
                    f"--screenshot={path}", url], capture_output=True, timeout=120, check=True)
    import cv2

    img = cv2.imread(str(path))
    assert img is not None
    return img


def test_the_view_is_written_whole_for_offline_use(view_inputs, tmp_path):
    s, g, extras = view_inputs
    page = write_view(str(tmp_path / "view.html"), s.rgb, s.depth, s.K, mask=s.mask("handle"), grasps=g,
                      T_base_cam=s.T_world_cam, extras=extras, title="mug, handle")
    text = open(page).read()
    assert "cdn.plot.ly" not in text[:2000] and len(text) > 3_000_000  # plotly.js (3.5 MB) inside, not fetched
    # the part's points are in the page: drawn by the browser in the demo's test below (one chromium run, not two)
    assert text.count("part mask") >= 1


def _rec(tid, outcome, stage, images=None, scene="single"):
    return {"trial_id": tid, "scene": scene, "target": "red mug", "part": "handle", "outcome": outcome,
            "stage": stage, "perception": "gt", "grasp_backend": "antipodal", "protocol": "robust",
            "depth_noise": "d435", "timings_ms": {"client_roundtrip": 300.0, "motion_planning": 200.0},
            "images": images or {}}


def test_the_trial_report_links_every_failure_to_its_view(tmp_path):
    import re

    from anypart.robot import outcomes
    from anypart.robot.report import outcome_flow, write_report

    (tmp_path / "images").mkdir()
    (tmp_path / "views").mkdir()
    ov, view = tmp_path / "images" / "t2_overlay.png", tmp_path / "views" / "t2.html"
    import cv2

    cv2.imwrite(str(ov), np.zeros((8, 8, 3), np.uint8))
    view.write_text("<html></html>")
    recs = [_rec("t1", outcomes.SUCCESS, "none"), _rec("t2", outcomes.SLIPPED, "execution", {"overlay": str(ov), "view3d": str(view)}),
            _rec("t3", outcomes.NO_GRASP, "perception"), _rec("t4", outcomes.KINEMATICS, "planning", scene="multi")]
    flow = outcome_flow(recs)
    assert flow[("trials", "perception ok")] == 3 and flow[("trials", "perception failed")] == 1
    assert flow[("grasp found", "kinematics issue")] == 1 and flow[("executed", "slipped")] == 1
    assert flow[("executed", "held (success)")] == 1
    page = open(write_report(recs, str(tmp_path), "test")).read()
    links = re.findall(r'(?:href|src)="([^"]+)"', page) + re.findall(r"src='([^']+)'", page)
    assert "views/t2.html" in links and "images/t2_overlay.png" in links
    assert all((tmp_path / l).exists() for l in links)
    assert "<h2>Failed trials (3)" in page and "25.0 %" in page  # 1 of 4 succeeded


@pytest.mark.slow
def test_the_demo_prints_its_3d_view_and_the_view_opens_offline(tmp_path):
    import io

    from rich.console import Console

    from anypart.robot.demo import run_demo

    buf = io.StringIO()
    res = run_demo(str(tmp_path / "demo"), console=Console(file=buf, width=200))
    view = res["images"].get("view3d")
    assert view and os.path.exists(view) and f"3D view: {view}" in buf.getvalue()
    assert (tmp_path / "demo" / "views" / "plotly.min.js").exists()  # beside it: the page needs no network
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if chromium is None:
        pytest.skip("Debian's chromium is not installed (make test installs it where apt can)")
    assert "cdn.plot.ly" not in open(view).read()[:2000]  # the bundle is beside it or inside, not fetched
    shot = _screenshot(chromium, f"file://{os.path.abspath(view)}", tmp_path / "demo.png")
    # a blank page is white in headless chromium: at least 5 % of the window drawn
    assert (np.abs(shot.astype(int) - 255).sum(axis=2) > 30).mean() > 0.05
    # the WebGL canvas drew the cloud: the handle's points in the part mask's magenta (255, 40, 200), more than a
    # legend's (measured: 293; the legend's dot and one point: 109)
    b, g, r = (shot[..., i].astype(int) for i in range(3))
    assert ((r > 200) & (g < 110) & (b > 150)).sum() > 180
