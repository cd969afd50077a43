"""Eye-in-hand calibration: ``T_hand_cam`` from a ChArUco board seen from arm poses the robot plans and reaches.

The board lies still in the workspace; the robot reaches each of a set of views (``plan_views``: around the
board, tilted, rolled about the optical axis, each reached by a Ruckig trajectory checked against the support
plane and the arm itself, never by teleport), captures a frame, finds the board's corners (OpenCV's
``CharucoDetector``) and its pose in the camera (``solvePnP`` on the matched corners), and reads its own hand
pose from its joint encoders and its kinematic model. OpenCV's ``calibrateHandEye`` solves AX = XB for the
camera's mount on the hand; the residuals say how well the views agree: the board's pose in the base frame
as each view sees it through the estimate (its spread, mm and degrees) and the corners' reprojection error.

    result = calibrate(SimCell(seed=0))       # the simulated cell: a board on the table, the true mount known
    result.T_hand_cam, result.residuals        # save with result.save("hand_eye.json")

In simulation ``anypart calibrate hand-eye --sim --json`` prints the estimate's error against the simulator's
true mount (``translation_error_mm``, ``rotation_error_deg``); nothing in the estimate reads that truth.
"""
from __future__ import annotations

import json
import os
from dataclasses import asdict, dataclass, field

import numpy as np

from anypart.geometry import look_at
from anypart.robot.errors import RobotError
from anypart.robot.world_model import MAX_CHECK_STEP_RAD, check_samples, path_is_clear  # noqa: F401 (re-exported)

HAND_FRAME = "panda_hand"  # the frame T_hand_cam is relative to (the Panda's flange-mounted hand)
HAND_EYE_METHODS = ("TSAI", "PARK", "HORAUD", "ANDREFF", "DANIILIDIS")


class CalibrationError(RobotError):
    """Too few usable views, a board that is never found, or a solution the views disagree with (``result``:
    the refused solution with its residuals, when there is one)."""

    def __init__(self, message: str, result=None):
        super().__init__(message)
        self.result = result


@dataclass(frozen=True)
class AcceptConfig:
    """When a calibration is refused: the residuals a still, flat, correctly measured board stays within."""

    max_reprojection_px: float = 1.5  # RMS reprojection of every corner through the solution, px
    max_board_spread_mm: float = 2.0  # RMS of the board's base-frame position across views, mm
    max_board_spread_deg: float = 0.5  # RMS of its orientation across views, degrees
    max_refinement_shift_mm: float = 20.0  # the refinement moving the closed form's mount further: a bad start


@dataclass(frozen=True)
class CharucoBoardSpec:
    """A ChArUco calibration board (print it flat; measure the square after printing)."""

    squares_x: int = 7  # chessboard squares along the board's x (its long side)
    squares_y: int = 5  # ... along its y
    square_m: float = 0.03  # side of one square, m
    marker_m: float = 0.022  # side of the ArUco marker inside each white square, m
    dictionary: str = "DICT_5X5_100"  # OpenCV's predefined ArUco dictionary

    def board(self):
        import cv2

        d = cv2.aruco.getPredefinedDictionary(getattr(cv2.aruco, self.dictionary))
        return cv2.aruco.CharucoBoard((self.squares_x, self.squares_y), self.square_m, self.marker_m, d)

    @property
    def size_m(self) -> tuple[float, float]:
        return self.squares_x * self.square_m, self.squares_y * self.square_m

    def image(self, px_per_square: int = 120) -> np.ndarray:
        """The board as an 8-bit grey image, no margin: pixel (u, v) is board point (u, v) / px_per_square *
        square_m (x right, y down, z into the board)."""
        return self.board().generateImage((self.squares_x * px_per_square, self.squares_y * px_per_square),
                                          marginSize=0, borderBits=1)


@dataclass
class BoardObservation:
    T_cam_board: np.ndarray  # the board's pose in the camera (OpenCV axes), m
    n_corners: int  # ChArUco corners used
    reprojection_px: float  # RMS reprojection error of those corners, px
    object_points: np.ndarray | None = None  # (N, 3) the corners on the board, board frame, m
    image_points: np.ndarray | None = None  # (N, 2) where they were found, px
    K: np.ndarray | None = None  # 3 x 3 intrinsics of the frame


def observe_board(rgb: np.ndarray, K, spec: CharucoBoardSpec, dist: np.ndarray | None = None,
                  min_corners: int = 8) -> BoardObservation | None:
    """The board's pose in one frame (None when fewer than ``min_corners`` corners are found)."""
    import cv2

    board = spec.board()
    gray = cv2.cvtColor(np.ascontiguousarray(rgb), cv2.COLOR_RGB2GRAY)
    corners, ids, _, _ = cv2.aruco.CharucoDetector(board).detectBoard(gray)
    if ids is None or len(ids) < min_corners:
        return None
    obj, img = board.matchImagePoints(corners, ids)
    Kmat = np.array([[K.fx, 0, K.cx], [0, K.fy, K.cy], [0, 0, 1]], np.float64)
    dist = np.zeros(5) if dist is None else np.asarray(dist, np.float64)
    ok, rvec, tvec = cv2.solvePnP(obj, img, Kmat, dist, flags=cv2.SOLVEPNP_IPPE)
    if not ok:
        return None
    rvec, tvec = cv2.solvePnPRefineLM(obj, img, Kmat, dist, rvec, tvec)
    proj, _ = cv2.projectPoints(obj, rvec, tvec, Kmat, dist)
    err = float(np.sqrt(np.mean(np.sum((proj.reshape(-1, 2) - img.reshape(-1, 2)) ** 2, axis=1))))
    T = np.eye(4)
    T[:3, :3] = cv2.Rodrigues(rvec)[0]
    T[:3, 3] = tvec.ravel()
    return BoardObservation(T, len(ids), err, obj.reshape(-1, 3).astype(np.float64), img.reshape(-1, 2).astype(np.float64),
                            Kmat)


def rotation_deg(R: np.ndarray) -> float:
    """The angle of a rotation matrix, degrees."""
    return float(np.degrees(np.arccos(np.clip((np.trace(R) - 1) / 2, -1.0, 1.0))))


def rot(axis: str, angle_rad: float) -> np.ndarray:
    c, s = np.cos(angle_rad), np.sin(angle_rad)
    i = "xyz".index(axis)
    R = np.eye(3)
    a, b = [k for k in range(3) if k != i]
    R[a, a], R[a, b], R[b, a], R[b, b] = c, -s, s, c
    return R


def solve_hand_eye(T_base_hand: list[np.ndarray], T_cam_board: list[np.ndarray], method: str = "PARK") -> np.ndarray:
    """T_hand_cam from pairs of hand poses (base frame) and board poses (camera frame): OpenCV's
    calibrateHandEye (``method`` one of HAND_EYE_METHODS)."""
    import cv2

    if method not in HAND_EYE_METHODS:
        raise CalibrationError(f"method must be one of {HAND_EYE_METHODS}, got {method!r}")
    R, t = cv2.calibrateHandEye([T[:3, :3] for T in T_base_hand], [T[:3, 3] for T in T_base_hand],
                                [T[:3, :3] for T in T_cam_board], [T[:3, 3] for T in T_cam_board],
                                method=getattr(cv2, f"CALIB_HAND_EYE_{method}"))
    X = np.eye(4)
    X[:3, :3], X[:3, 3] = R, np.asarray(t).ravel()
    return X


def refine_hand_eye(T_base_hand: list[np.ndarray], observations: list[BoardObservation], T_hand_cam0: np.ndarray
                    ) -> tuple[np.ndarray, np.ndarray, float]:
    """The mount and the board's base-frame pose that best reproject every corner of every view (least
    squares over 12 parameters, from calibrateHandEye's solution): (T_hand_cam, T_base_board, RMS px). The
    closed-form solvers weigh each view's board pose as a whole; this weighs each corner as measured."""
    import cv2
    from scipy.optimize import least_squares

    def to_T(x6):
        T = np.eye(4)
        T[:3, :3] = cv2.Rodrigues(x6[:3])[0]
        T[:3, 3] = x6[3:]
        return T

    def to_x(T):
        return np.concatenate([cv2.Rodrigues(T[:3, :3])[0].ravel(), T[:3, 3]])

    T_base_board0 = np.mean([Th @ T_hand_cam0 @ o.T_cam_board for Th, o in zip(T_base_hand, observations)], axis=0)
    U, _, Vt = np.linalg.svd(T_base_board0[:3, :3])
    T_base_board0[:3, :3] = U @ Vt
    hands_inv = [np.linalg.inv(T) for T in T_base_hand]

    def residual(x):
        X_inv = np.linalg.inv(to_T(x[:6]))
        B = to_T(x[6:])
        out = []
        for Hi, o in zip(hands_inv, observations):
            T_cam_board = X_inv @ Hi @ B
            P = o.object_points @ T_cam_board[:3, :3].T + T_cam_board[:3, 3]
            uv = P[:, :2] / P[:, 2:3] * [o.K[0, 0], o.K[1, 1]] + [o.K[0, 2], o.K[1, 2]]
            out.append((uv - o.image_points).ravel())
        return np.concatenate(out)

    sol = least_squares(residual, np.concatenate([to_x(T_hand_cam0), to_x(T_base_board0)]), method="lm")
    rms = float(np.sqrt(np.mean(sol.fun ** 2)) * np.sqrt(2))  # per corner (two coordinates)
    return to_T(sol.x[:6]), to_T(sol.x[6:]), rms


def board_spread(T_base_hand: list[np.ndarray], T_cam_board: list[np.ndarray], T_hand_cam: np.ndarray) -> dict:
    """How far the views disagree about the (still) board through ``T_hand_cam``: the board's base-frame pose
    from each view against their mean, mm and degrees (RMS and worst)."""
    poses = [Th @ T_hand_cam @ Tb for Th, Tb in zip(T_base_hand, T_cam_board)]
    t = np.array([P[:3, 3] for P in poses])
    dt = np.linalg.norm(t - t.mean(0), axis=1) * 1000.0
    U, _, Vt = np.linalg.svd(sum(P[:3, :3] for P in poses))
    R_mean = U @ np.diag([1, 1, np.sign(np.linalg.det(U @ Vt))]) @ Vt
    dr = np.array([rotation_deg(R_mean.T @ P[:3, :3]) for P in poses])
    return {"board_translation_rms_mm": float(np.sqrt(np.mean(dt ** 2))), "board_translation_max_mm": float(dt.max()),
            "board_rotation_rms_deg": float(np.sqrt(np.mean(dr ** 2))), "board_rotation_max_deg": float(dr.max())}


@dataclass
class ViewPlanConfig:
    """Where the calibration views are: around the board's centre, each looking at it."""

    n_views: int = 16  # views planned (unreachable ones are skipped and recorded)
    distance_m: tuple[float, float] = (0.32, 0.45)  # camera to board centre, m
    tilt_deg: tuple[float, float] = (12.0, 35.0)  # optical axis from the board's normal, degrees
    roll_deg: float = 35.0  # turn about the optical axis, at most, degrees (rotation diversity for AX = XB)
    plane_margin_m: float = 0.02  # every arm link stays this far above the support plane on the way, m
    joint_margin_rad: float = 0.05  # a view whose configuration comes closer to a joint limit is skipped, rad
    dynamics_factor: float = 0.2  # of the Panda's velocity / acceleration / jerk limits


def plan_views(board_center_base: np.ndarray, board_normal_base: np.ndarray, T_hand_cam_nominal: np.ndarray,
               config: ViewPlanConfig, rng: np.random.Generator) -> list[np.ndarray]:
    """T_base_cam of each view: azimuths spread around the board, tilts, distances and rolls drawn from
    ``rng`` within the config's ranges (the nominal mount only aims them; the estimate does not read it)."""
    n = config.n_views
    normal = board_normal_base / np.linalg.norm(board_normal_base)
    ref = np.array([1.0, 0, 0]) if abs(normal[0]) < 0.9 else np.array([0, 1.0, 0])
    u = np.cross(normal, ref)
    u /= np.linalg.norm(u)
    v = np.cross(normal, u)
    out = []
    for i in range(n):
        az = 2 * np.pi * (i + rng.uniform(0.1, 0.9)) / n
        tilt = np.radians(rng.uniform(*config.tilt_deg))
        d = rng.uniform(*config.distance_m)
        eye = board_center_base + d * (np.cos(tilt) * normal + np.sin(tilt) * (np.cos(az) * u + np.sin(az) * v))
        aim = board_center_base + rng.uniform(-0.02, 0.02, 3) * np.array([1, 1, 0])
        T = look_at(eye, aim)
        R = np.eye(4)
        R[:3, :3] = rot("z", np.radians(rng.uniform(-config.roll_deg, config.roll_deg)))
        out.append(T @ R)
    return out


@dataclass
class CalibrationResult:
    T_hand_cam: np.ndarray  # the camera's mount on the hand (HAND_FRAME), m
    method: str  # calibrateHandEye's method
    n_views: int  # views that saw the board and went into the solution
    residuals: dict  # board_spread (mm, deg) and the corners' reprojection (px)
    skipped: list = field(default_factory=list)  # [{"view": i, "why": ...}] views not reached or the board not seen

    def to_json(self) -> dict:
        d = asdict(self)
        d["T_hand_cam"] = np.round(self.T_hand_cam, 8).tolist()
        d["frame"] = HAND_FRAME
        return d

    def save(self, path: str) -> None:
        os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
        with open(path, "w") as f:
            json.dump(self.to_json(), f, indent=1)


def load_hand_eye(path: str) -> np.ndarray:
    """T_hand_cam from a file :meth:`CalibrationResult.save` wrote (checked: a finite rigid transform)."""
    from anypart.robot.panda import validate_pose

    with open(path) as f:
        d = json.load(f)
    if d.get("frame", HAND_FRAME) != HAND_FRAME:
        raise CalibrationError(f"{path}: T_hand_cam relative to {d.get('frame')!r}, expected {HAND_FRAME!r}")
    try:
        return validate_pose(np.asarray(d["T_hand_cam"], np.float64))
    except (KeyError, ValueError, TypeError, RobotError) as e:  # missing, not numbers, not a rigid transform
        raise CalibrationError(f"{path}: not a hand-eye calibration ({e})") from None


def calibrate(cell, board: CharucoBoardSpec | None = None, views: ViewPlanConfig | None = None,
              method: str = "PARK", seed: int = 0, min_views: int = 6, refine: bool = True,
              accept: AcceptConfig = AcceptConfig()) -> CalibrationResult:
    """Eye-in-hand calibration in ``cell`` (:class:`SimCell`, or any object with ``robot`` (a
    :class:`anypart.robot.robot.Robot`), ``camera`` (capture -> a frame with rgb and K), ``board_center_m``,
    ``board_normal`` and ``plane_z_m``, where the operator put the board and the table: base frame, m)."""
    from anypart.robot.motion import plan
    from anypart.robot.panda import Q_MAX, Q_MIN, Q_READY, PandaKinematics
    from anypart.robot.world_model import PandaBody

    board = board or CharucoBoardSpec()
    views = views or ViewPlanConfig()
    kin, body = PandaKinematics(), PandaBody()
    rng = np.random.default_rng(seed)
    targets = plan_views(np.asarray(cell.board_center_m, float), np.asarray(cell.board_normal, float),
                         cell.T_hand_cam_nominal, views, rng)
    hands, seen, skipped = [], [], []
    for i, T_base_cam in enumerate(targets):
        q_now = cell.robot.q()
        try:
            q_goal = kin.ik_camera(T_base_cam, cell.T_hand_cam_nominal, q_now)
            near = np.minimum(q_goal - Q_MIN, Q_MAX - q_goal).min()
            if near < views.joint_margin_rad:
                raise RobotError(f"its configuration comes within {near:.3f} rad of a joint limit")
            # straight there, or (when that path cannot be planned or is not clear) back through the ready pose
            routes = [[q_now, q_goal], [q_now, Q_READY, q_goal]]
            why, trajs = "", []
            for route in routes:
                try:
                    trajs = [plan(a, b, views.dynamics_factor) for a, b in zip(route[:-1], route[1:])
                             if np.abs(b - a).max() > 1e-6]
                except RobotError as e:
                    why = f"{type(e).__name__}: {e}"
                    continue
                why = next((w for w in (path_is_clear(body, t, cell.plane_z_m, views.plane_margin_m) for t in trajs)
                            if w), "")
                if not why:
                    break
        except RobotError as e:
            skipped.append({"view": i, "why": f"not reachable: {e}"})
            continue
        if why:
            skipped.append({"view": i, "why": f"not safe: {why}"})
            continue
        for traj in trajs:
            cell.robot.execute(traj)
        cell.robot.hold(0.25)
        frame = cell.camera.capture()
        obs = observe_board(frame["rgb"], frame["K"], board)
        if obs is None:
            skipped.append({"view": i, "why": "the board was not found"})
            continue
        hands.append(kin.frame_pose(cell.robot.q(), HAND_FRAME))  # the encoders and the model, not the simulator
        seen.append(obs)
    if len(hands) < min_views:
        raise CalibrationError(f"only {len(hands)} views saw the board (at least {min_views} needed): "
                               + "; ".join(f"view {s['view']}: {s['why']}" for s in skipped[:6]))
    boards = [o.T_cam_board for o in seen]
    X0 = solve_hand_eye(hands, boards, method)
    X, _, rms = refine_hand_eye(hands, seen, X0) if refine else (X0, None, float("nan"))
    residuals = board_spread(hands, boards, X)
    residuals["reprojection_rms_px"] = rms if refine else float(np.sqrt(np.mean([o.reprojection_px ** 2 for o in seen])))
    residuals["refinement_shift_mm"] = float(np.linalg.norm(X[:3, 3] - X0[:3, 3]) * 1000.0)
    residuals["refinement_turn_deg"] = rotation_deg(X0[:3, :3].T @ X[:3, :3])
    result = CalibrationResult(X, method + ("+refined" if refine else ""), len(hands), residuals, skipped)
    bad = [f"{name} {residuals[key]:.2f} > {limit}" for key, name, limit in (
        ("reprojection_rms_px", "corner reprojection RMS px", accept.max_reprojection_px),
        ("board_translation_rms_mm", "board spread RMS mm", accept.max_board_spread_mm),
        ("board_rotation_rms_deg", "board spread RMS deg", accept.max_board_spread_deg),
        ("refinement_shift_mm", "refinement shift mm", accept.max_refinement_shift_mm))
        if not residuals[key] <= limit]  # NaN fails too
    if not np.isfinite(X).all() or bad:
        raise CalibrationError("the views disagree with the solution (did the board move, is square_m the "
                               "printed size?): " + ", ".join(bad or ["a non-finite solution"]), result=result)
    return result


# ---------------------------------------------------------------------------------------------- the simulated cell
class SimCell:
    """The simulator as a calibration cell: the Panda, its wrist camera on a mount the robot does not know
    exactly (``mount_error``), and a ChArUco board lying on the table at a seeded place."""

    def __init__(self, seed: int = 0, board: CharucoBoardSpec | None = None, mount_error_mm: float = 0.0,
                 mount_error_deg: float = 0.0, T_hand_cam_true: np.ndarray | None = None, mount_seed: int = 0):
        from anypart.robot.camera import CameraSpec, default_T_hand_cam
        from anypart.robot.robot import SimRobot
        from anypart.robot.sim import SimWorld

        rng = np.random.default_rng(20_000 + seed)
        self.board = board or CharucoBoardSpec()
        self.T_hand_cam_nominal = default_T_hand_cam()  # the drawing's mount: what the robot assumes to aim
        true = (mounted_with_error(mount_error_mm, mount_error_deg, mount_seed) if T_hand_cam_true is None
                else np.asarray(T_hand_cam_true, float))
        self.T_hand_cam_true = true  # the simulator renders from here; used only to judge the estimate
        self.world = SimWorld(camera=CameraSpec(T_hand_cam=true), seed=seed)
        self.robot = SimRobot(self.world)
        from anypart.robot.cameras import SimCamera

        self.camera = SimCamera(self.world)  # renders at the true mount; its frames carry no pose
        w, h = self.board.size_m
        cx, cy, yaw = rng.uniform(0.45, 0.55), rng.uniform(-0.08, 0.08), rng.uniform(-0.5, 0.5)
        self.board_center_m = np.array([cx, cy, 0.0])
        self.board_normal = np.array([0.0, 0.0, 1.0])
        self.plane_z_m = 0.0
        self.T_base_board, self.board_body = add_board(self.world, self.board, self.board_center_m, yaw)

    def close(self) -> None:
        self.world.close()


def mounted_with_error(mm: float, deg: float, seed: int = 0) -> np.ndarray:
    """The simulated camera's true mount: the nominal one (``anypart.robot.camera.default_T_hand_cam``) moved
    by ``mm`` and turned by ``deg``, in directions drawn from ``seed`` (the same for calibration and trials)."""
    from anypart.robot.camera import default_T_hand_cam

    T = default_T_hand_cam()
    return perturb(T, mm, deg, np.random.default_rng(10_000 + seed)) if (mm or deg) else T


def perturb(T: np.ndarray, mm: float, deg: float, rng: np.random.Generator) -> np.ndarray:
    """``T`` moved by ``mm`` in a random direction and turned by ``deg`` about a random axis."""
    import cv2

    d = rng.normal(size=3)
    a = rng.normal(size=3)
    out = T.copy()
    out[:3, 3] += d / np.linalg.norm(d) * mm / 1000.0
    out[:3, :3] = T[:3, :3] @ cv2.Rodrigues(a / np.linalg.norm(a) * np.radians(deg))[0]
    return out


def add_board(world, spec: CharucoBoardSpec, center_m: np.ndarray, yaw_rad: float, cache_dir: str | None = None
              ) -> tuple[np.ndarray, int]:
    """A flat textured quad of the board lying face up on the table (visual only, 1 mm above it); returns
    (T_base_board, its body): OpenCV's board frame, origin at the top-left corner, x along the squares_x side,
    z into the board, i.e. down."""
    import tempfile

    import cv2

    p = world.p
    w, h = spec.size_m
    cache_dir = cache_dir or os.path.join(tempfile.gettempdir(), "anypart-boards")
    os.makedirs(cache_dir, exist_ok=True)
    tag = f"{spec.squares_x}x{spec.squares_y}_{spec.square_m:g}_{spec.marker_m:g}_{spec.dictionary}"
    png, obj = os.path.join(cache_dir, tag + ".png"), os.path.join(cache_dir, tag + ".obj")
    if not (os.path.exists(png) and os.path.exists(obj)):
        cv2.imwrite(png, cv2.cvtColor(spec.image(), cv2.COLOR_GRAY2BGR))
        # board frame: x right along the image's columns, y down its rows, the face seen from -z (above)
        with open(obj, "w") as f:
            f.write(f"v 0 0 0\nv {w} 0 0\nv {w} {h} 0\nv 0 {h} 0\n"
                    "vt 0 1\nvt 1 1\nvt 1 0\nvt 0 0\nvn 0 0 -1\n"
                    "f 1/1/1 3/3/1 2/2/1\nf 1/1/1 4/4/1 3/3/1\n")
    R = rot("z", yaw_rad) @ np.diag([1.0, -1.0, -1.0])  # board z down into the table, its face up
    T = np.eye(4)
    T[:3, :3] = R
    T[:3, 3] = np.asarray(center_m, float) + [0, 0, 0.001] - R @ np.array([w / 2, h / 2, 0.0])
    vis = p.createVisualShape(p.GEOM_MESH, fileName=obj, meshScale=[1, 1, 1], physicsClientId=world.cid)
    from anypart.grasps import quat_from_matrix

    body = p.createMultiBody(0, -1, vis, T[:3, 3].tolist(), list(quat_from_matrix(R)), physicsClientId=world.cid)
    tex = p.loadTexture(png, physicsClientId=world.cid)
    p.changeVisualShape(body, -1, textureUniqueId=tex, rgbaColor=[1, 1, 1, 1], physicsClientId=world.cid)
    return T, body


def errors_against(T_est: np.ndarray, T_true: np.ndarray) -> dict:
    """translation_error_mm and rotation_error_deg of an estimate against the truth."""
    return {"translation_error_mm": float(np.linalg.norm(T_est[:3, 3] - T_true[:3, 3]) * 1000.0),
            "rotation_error_deg": rotation_deg(T_true[:3, :3].T @ T_est[:3, :3])}
