"""The real cell's seams in simulation: the camera (sim and RealSense, the latter through pyrealsense2's own
playback of a recording written here), eye-in-hand calibration on a simulated ChArUco board, views reached by
checked motion, and trials that place frames by the robot's belief about its mount."""
from __future__ import annotations

import inspect
import json
import os
import subprocess
import sys

import numpy as np
import pytest

from anypart.geometry import Intrinsics
from anypart.robot import calibration as cal
from anypart.robot.cameras import CameraNotFound, RealSenseCamera, RealSenseCameraConfig, make_camera


def _random_pose(rng, scale=0.3):
    import cv2

    T = np.eye(4)
    T[:3, :3] = cv2.Rodrigues(rng.normal(size=3))[0]
    T[:3, 3] = rng.normal(size=3) * scale
    return T


def test_hand_eye_solver_recovers_a_mount_from_exact_poses():
    rng = np.random.default_rng(0)
    X = _random_pose(rng, 0.05)
    T_base_board = _random_pose(rng)
    hands = [_random_pose(rng) for _ in range(8)]
    boards = [np.linalg.inv(H @ X) @ T_base_board for H in hands]  # what the camera would see
    err = cal.errors_against(cal.solve_hand_eye(hands, boards), X)
    assert err["translation_error_mm"] < 1e-3 and err["rotation_error_deg"] < 1e-4
    spread = cal.board_spread(hands, boards, X)
    assert spread["board_translation_max_mm"] < 1e-6
    # the residuals tell a wrong mount: the board would be seen moving
    wrong = X.copy()
    wrong[:3, 3] += 0.005
    assert cal.board_spread(hands, boards, wrong)["board_translation_max_mm"] > 1.0


@pytest.fixture(scope="module")
def calibrated():
    cell = cal.SimCell(seed=3, mount_error_mm=2.0, mount_error_deg=0.5)
    try:
        yield cell, cal.calibrate(cell, seed=3)
    finally:
        cell.close()


def test_calibration_on_a_simulated_board_is_within_2_mm_and_0_3_deg_of_the_true_mount(calibrated):
    cell, result = calibrated
    err = cal.errors_against(result.T_hand_cam, cell.T_hand_cam_true)
    nominal = cal.errors_against(cell.T_hand_cam_nominal, cell.T_hand_cam_true)
    assert nominal["translation_error_mm"] > 1.9 and nominal["rotation_error_deg"] > 0.45  # a real error to find
    assert err["translation_error_mm"] < 2.0 and err["rotation_error_deg"] < 0.3, (err, result.residuals)
    assert result.n_views >= 6 and result.residuals["reprojection_rms_px"] < 1.0


def test_calibration_decides_from_the_robot_and_the_image_only():
    """The estimate reads the arm's joint state, its own model and the camera's pixels: never the simulator's
    mount, camera pose or world."""
    src = inspect.getsource(cal.calibrate)
    for forbidden in ("T_hand_cam_true", "cell.world", ".T_base_cam(", "link_pose", "T_base_board"):
        assert forbidden not in src, forbidden


class _CountingRobot:
    def __init__(self, robot):
        self.robot, self.executed = robot, 0

    def __getattr__(self, name):
        return getattr(self.robot, name)

    def execute(self, traj):
        self.executed += 1
        self.robot.execute(traj)


def test_views_are_reached_by_checked_motion_and_an_unsafe_view_is_skipped_and_recorded():
    cell = cal.SimCell(seed=1)
    try:
        cell.robot = _CountingRobot(cell.robot)
        cell.plane_z_m = 0.45  # a support plane the arm's paths would pass through: no view is safe
        with pytest.raises(cal.CalibrationError, match="not safe"):
            cal.calibrate(cell, views=cal.ViewPlanConfig(n_views=6), seed=1)
        assert cell.robot.executed == 0  # nothing moved
        cell.plane_z_m = 0.0
        q0 = cell.robot.q().copy()
        r = cal.calibrate(cell, views=cal.ViewPlanConfig(n_views=8), seed=1)
        assert cell.robot.executed >= r.n_views and np.abs(cell.robot.q() - q0).max() > 0.1
    finally:
        cell.close()


def test_a_board_that_moves_during_calibration_is_refused_with_the_residuals():
    cell = cal.SimCell(seed=2)
    p, captured = cell.world.p, []
    inner = cell.camera.capture

    def capture():
        captured.append(1)
        if len(captured) == 5:  # someone nudges the board 1 cm mid-run
            pos, orn = p.getBasePositionAndOrientation(cell.board_body, physicsClientId=cell.world.cid)
            p.resetBasePositionAndOrientation(cell.board_body, [pos[0] + 0.01, pos[1], pos[2]], orn,
                                              physicsClientId=cell.world.cid)
        return inner()

    cell.camera.capture = capture
    try:
        with pytest.raises(cal.CalibrationError, match="disagree") as e:
            cal.calibrate(cell, seed=2)
        assert e.value.result is not None and e.value.result.residuals["board_translation_rms_mm"] > 2.0
    finally:
        cell.close()


def test_paths_are_checked_at_most_a_hundredth_of_a_radian_apart():
    q = np.linspace(np.zeros(7), np.full(7, 1.3), 500)
    q[:, 3] = np.linspace(-2.0, -0.5, 500)
    idx = cal.check_samples(q)
    assert idx[0] == 0 and idx[-1] == len(q) - 1
    assert np.abs(np.diff(q[idx], axis=0)).max() <= cal.MAX_CHECK_STEP_RAD + 1e-12
    spike = np.array([[0.0], [0.005], [0.1], [0.005], [0.0]])  # out and back in one sample: both ends checked
    assert cal.check_samples(spike) == [0, 1, 2, 3, 4]


def test_a_hand_eye_file_round_trips_and_a_wrong_one_is_refused(tmp_path, calibrated):
    _, result = calibrated
    path = tmp_path / "hand_eye.json"
    result.save(str(path))
    assert np.allclose(cal.load_hand_eye(str(path)), result.T_hand_cam, atol=1e-7)
    doc = json.loads(path.read_text())
    doc["T_hand_cam"][0][0] = float("nan")
    path.write_text(json.dumps(doc))
    with pytest.raises(cal.CalibrationError):
        cal.load_hand_eye(str(path))


def test_calibrate_cli_prints_the_error_against_the_true_mount():
    out = subprocess.run([sys.executable, "-m", "anypart", "calibrate", "hand-eye", "--sim", "--json", "--views", "10",
                          "--mount-error-mm", "2", "--mount-error-deg", "0.5"],
                         capture_output=True, text=True, timeout=300, env={**os.environ, "PYTHONPATH": os.getcwd()})
    assert out.returncode == 0, out.stderr[-2000:]
    doc = json.loads(out.stdout.strip().splitlines()[-1])
    assert doc["translation_error_mm"] < 2.0 and doc["rotation_error_deg"] < 0.3 and doc["runs"][0]["n_views"] >= 6


def test_no_realsense_is_a_clear_error_naming_what_was_looked_for(tmp_path):
    with pytest.raises(CameraNotFound, match="no RealSense camera is connected|pyrealsense2 is not installed|pyrealsense2 does not load"):
        RealSenseCamera(RealSenseCameraConfig())
    with pytest.raises(CameraNotFound, match="no RealSense recording"):
        make_camera(RealSenseCameraConfig(playback_file=str(tmp_path / "missing.db3")))


def test_a_recording_plays_back_through_the_realsense_pipeline(tmp_path):
    """Frames written as a librealsense recording by a software device come back through the same pipeline a
    connected camera uses (device, align to colour, intrinsics and depth scale from the streams)."""
    pytest.importorskip("pyrealsense2", exc_type=ImportError)  # `make test` installs libusb-1.0, which it links
    from anypart.robot.cameras import record_frames_for_playback

    K = Intrinsics(60.0, 61.0, 31.5, 23.0)
    rng = np.random.default_rng(0)
    frames = [{"rgb": rng.integers(0, 255, (48, 64, 3), dtype=np.uint8),
               "depth": (0.4 + 0.05 * i + 0.0002 * np.arange(64)[None] + np.zeros((48, 1))).astype(np.float32), "K": K}
              for i in range(6)]  # smooth depth: the SDK's alignment may move a pixel by one
    path = str(tmp_path / "run.db3")
    record_frames_for_playback(path, frames)
    cam = make_camera(RealSenseCameraConfig(playback_file=path, timeout_ms=3000))
    got = []
    try:
        with pytest.raises(CameraNotFound, match="has ended"):
            for _ in range(20):
                got.append(cam.capture())
    finally:
        cam.close()
    # each recorded set at most once, in order, to the last (the SDK may lose the very first when playing starts)
    numbers = [g["frame_number"] for g in got]
    assert numbers == list(range(numbers[0], len(frames))) and numbers[0] <= 1, numbers
    for g in got:
        f = frames[g["frame_number"]]
        valid = g["depth"] > 0
        assert np.array_equal(g["rgb"], f["rgb"]) and valid.mean() > 0.9
        assert np.abs(g["depth"][valid] - f["depth"][valid]).max() <= 0.0012  # millimetre depth units
        assert (g["K"].fx, g["K"].fy, g["K"].cx, g["K"].cy) == (60.0, 61.0, 31.5, 23.0)
    assert all(b["timestamp_s"] > a["timestamp_s"] for a, b in zip(got, got[1:]))


def test_trials_place_frames_by_the_robots_belief_not_the_simulators_mount():
    from anypart.robot.sim import SimWorld
    from anypart.robot.trials import TrialConfig, TrialRunner

    belief = cal.mounted_with_error(3.0, 1.0, seed=5)
    runner = TrialRunner(None, [], config=TrialConfig(T_hand_cam=belief, mount_error_mm=2.0, mount_error_deg=0.5))
    world = SimWorld(seed=0, camera=__import__("anypart.robot.camera", fromlist=["CameraSpec"]).CameraSpec(
        T_hand_cam=runner._true_T_hand_cam))
    try:
        frames = runner.capture_views(world, np.random.default_rng(0))
        for f in frames:
            expected = runner.kin.frame_pose(f["q"], "panda_hand") @ belief
            assert np.allclose(f["T_base_cam"], expected, atol=1e-9)
        true = runner.kin.frame_pose(frames[-1]["q"], "panda_hand") @ runner._true_T_hand_cam
        assert np.allclose(world.T_base_cam(), true, atol=1e-4)  # the simulator renders from its own mount ...
        assert np.linalg.norm(frames[-1]["T_base_cam"][:3, 3] - true[:3, 3]) > 1e-3  # ... which the robot never reads
    finally:
        world.close()


def test_trial_views_can_be_reached_by_checked_motion_instead_of_a_reset():
    from anypart.robot.camera import CameraSpec
    from anypart.robot.sim import SimWorld
    from anypart.robot.trials import TrialConfig, TrialRunner

    runner = TrialRunner(None, [], config=TrialConfig(view_motion="planned"))
    world = SimWorld(seed=0, camera=CameraSpec(T_hand_cam=runner._true_T_hand_cam))
    try:
        world.reset_arm = lambda *a, **k: (_ for _ in ()).throw(AssertionError("teleported"))
        frames = runner.capture_views(world, np.random.default_rng(0))
        assert len(frames) == len(runner.view_qs) and not runner.views_skipped
        for f, q in zip(frames, runner.view_qs):
            assert np.abs(f["q"] - q).max() < 0.02  # it went there
    finally:
        world.close()
