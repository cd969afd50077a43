"""See what the robot saw: one self-contained HTML file with an interactive 3D view of a request or a trial.

Drawn with plotly (its JavaScript bundled into the file: it opens offline): the coloured point cloud, the
part mask's points highlighted, the detector's box (its points' 3D extent), the top-k grasps as Panda
gripper wireframes coloured by score, the executed grasp and its finger contacts, the planned TCP path
and the support plane. Everything is drawn in the robot's base frame when ``T_base_cam`` is known,
else in the camera frame; metres.

    write_view("out/view.html", rgb, depth_m, K, mask=..., grasps=..., T_base_cam=...)
"""
from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from anypart.geometry import backproject, transform_points
from anypart.hand import FINGER_Z, PALM_Z

MAX_POINTS = 30000  # the cloud is subsampled to at most this many points (file size, browser speed)


@dataclass
class ViewExtras:
    """What a trial adds to a request's view (all in the base frame, metres)."""

    executed: int | None = None  # index into the grasps of the one executed
    contacts_m: np.ndarray | None = None  # (N, 3) where the fingers touched, as judged
    tcp_path_m: np.ndarray | None = None  # (N, 3) the planned TCP positions, pre-grasp to lift
    plane: tuple[np.ndarray, float] | None = None  # (unit normal up, offset d): up . p + d = 0
    notes: list[str] = field(default_factory=list)  # lines for the title (outcome, stage, ...)
    # the trial judge's free hand on the part (anypart.robot.feasibility: TCP pose 4 x 4, opening m), where it found one
    judge_hand: tuple[np.ndarray, float] | None = None


def gripper_lines(T: np.ndarray, width_m: float) -> np.ndarray:
    """The Panda gripper as a polyline in the frame of ``T`` (TCP pose, 4 x 4): left fingertip, left finger base,
    right finger base, right fingertip, then the stem back to the palm. (6, 3), with a NaN break."""
    h = width_m / 2.0
    tip, base = FINGER_Z[1], FINGER_Z[0]
    local = np.array([[0, -h, tip], [0, -h, base], [0, h, base], [0, h, tip],
                      [np.nan] * 3, [0, 0, base], [0, 0, PALM_Z[0]]])
    out = local.copy()
    ok = np.isfinite(local[:, 0])
    out[ok] = local[ok] @ T[:3, :3].T + T[:3, 3]
    return out


def _score_colour(s: float) -> str:
    """Viridis-like ramp, 0 (dark blue) to 1 (yellow)."""
    s = float(np.clip(s, 0.0, 1.0))
    stops = np.array([[68, 1, 84], [59, 82, 139], [33, 145, 140], [94, 201, 98], [253, 231, 37]], float)
    x = s * (len(stops) - 1)
    i = min(int(x), len(stops) - 2)
    c = stops[i] + (stops[i + 1] - stops[i]) * (x - i)
    return f"rgb({int(c[0])},{int(c[1])},{int(c[2])})"


def _plane_patch(plane, pts: np.ndarray, margin_m: float = 0.1):
    """A square of the support plane under the cloud: (x, y, z) of its 4 corners and its two triangles."""
    up, d = np.asarray(plane[0], float), float(plane[1])
    c = pts.mean(0)
    c = c - (up @ c + d) * up  # the cloud's centre projected onto the plane
    u = np.cross(up, [1.0, 0, 0] if abs(up[0]) < 0.9 else [0, 1.0, 0])
    u /= np.linalg.norm(u)
    v = np.cross(up, u)
    r = float(np.percentile(np.linalg.norm(pts - c, axis=1), 90)) + margin_m
    corners = np.array([c + r * (a * u + b * v) for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1))])
    return corners, ((0, 1, 2), (0, 2, 3))


def build_figure(rgb: np.ndarray, depth: np.ndarray, K, mask: np.ndarray | None = None, box=None, grasps=None,
                 T_base_cam: np.ndarray | None = None, extras: ViewExtras | None = None, title: str = "",
                 rng: np.random.Generator | None = None, crop_m: float = 0.2):
    """The plotly figure of a view (see the module docstring). ``grasps``: a GraspSet in the camera frame;
    ``crop_m``: with a mask, only the cloud within this distance of the part is drawn (0: all of it)."""
    import plotly.graph_objects as go

    rng = rng or np.random.default_rng(0)
    extras = extras or ViewExtras()
    T = np.eye(4) if T_base_cam is None else np.asarray(T_base_cam, float)
    frame = "base" if T_base_cam is not None else "camera"
    valid = depth > 0
    pts, rc = backproject(depth, K, valid)
    rows, cols = rc[:, 0], rc[:, 1]
    colours = rgb[rows, cols]
    part = mask[rows, cols] if mask is not None and mask.shape == depth.shape else np.zeros(len(pts), bool)
    keep = np.arange(len(pts))
    if part.any() and crop_m:  # focus on the part: the cloud within crop_m of its centroid
        keep = np.flatnonzero(np.linalg.norm(pts - pts[part].mean(0), axis=1) <= crop_m)
    if len(keep) > MAX_POINTS:  # every part point stays; the rest is subsampled
        rest = keep[~part[keep]]
        n_rest = max(0, MAX_POINTS - int(part.sum()))
        keep = np.concatenate([np.flatnonzero(part), rng.choice(rest, size=min(n_rest, len(rest)), replace=False)])
    P = np.round(transform_points(T, pts[keep]), 4)  # 0.1 mm: the file carries text
    C, M = colours[keep], part[keep]
    fig = go.Figure()
    fig.add_trace(go.Scatter3d(x=P[~M, 0], y=P[~M, 1], z=P[~M, 2], mode="markers", name="scene points",
                               # hex colours: plotly validates each element, "#rrggbb" about twice as fast as "rgb()"
                               marker=dict(size=1.5, color=[f"#{r:02x}{g:02x}{b:02x}" for r, g, b in C[~M].tolist()])))
    if M.any():
        fig.add_trace(go.Scatter3d(x=P[M, 0], y=P[M, 1], z=P[M, 2], mode="markers", name="part mask",
                                   marker=dict(size=2.5, color="rgb(255,40,200)")))
    if box is not None:  # the detector's box: the 3D extent of its valid pixels
        x0, y0, x1, y1 = (int(round(v)) for v in box)
        inb = valid.copy()
        inb[:, :max(0, x0)] = inb[:, max(0, x1):] = False
        inb[:max(0, y0)] = inb[max(0, y1):] = False
        bp, _ = backproject(depth, K, inb)
        if len(bp):
            bp = transform_points(T, bp)
            lo, hi = np.percentile(bp, 2, axis=0), np.percentile(bp, 98, axis=0)
            e = [(0, 1), (1, 3), (3, 2), (2, 0), (4, 5), (5, 7), (7, 6), (6, 4), (0, 4), (1, 5), (2, 6), (3, 7)]
            corners = np.array([[(lo, hi)[i >> 0 & 1][0], (lo, hi)[i >> 1 & 1][1], (lo, hi)[i >> 2 & 1][2]]
                                for i in range(8)])
            seg = np.concatenate([np.vstack([corners[a], corners[b], [np.nan] * 3]) for a, b in e])
            fig.add_trace(go.Scatter3d(x=seg[:, 0], y=seg[:, 1], z=seg[:, 2], mode="lines", name="object box",
                                       line=dict(color="orange", width=3)))
    if grasps is not None and len(grasps):
        gb = grasps.transformed(T)
        for i in range(len(gb)):
            L = gripper_lines(gb.poses[i], float(gb.widths[i]))
            executed = extras.executed == i
            fig.add_trace(go.Scatter3d(
                x=L[:, 0], y=L[:, 1], z=L[:, 2], mode="lines",
                name=f"grasp #{i} score {gb.scores[i]:.2f}{' (executed)' if executed else ''}",
                line=dict(color="red" if executed else _score_colour(gb.scores[i]), width=8 if executed else 4)))
    if extras.contacts_m is not None and len(extras.contacts_m):
        c = np.asarray(extras.contacts_m)
        fig.add_trace(go.Scatter3d(x=c[:, 0], y=c[:, 1], z=c[:, 2], mode="markers", name="finger contacts",
                                   marker=dict(size=5, color="red", symbol="diamond")))
    if extras.judge_hand is not None:
        L = gripper_lines(np.asarray(extras.judge_hand[0], dtype=np.float64), float(extras.judge_hand[1]))
        fig.add_trace(go.Scatter3d(x=L[:, 0], y=L[:, 1], z=L[:, 2], mode="lines",
                                   name="the judge's hand (a free grasp on the true geometry)",
                                   line=dict(color="limegreen", width=6, dash="dot")))
    if extras.tcp_path_m is not None and len(extras.tcp_path_m):
        t = np.asarray(extras.tcp_path_m)
        fig.add_trace(go.Scatter3d(x=t[:, 0], y=t[:, 1], z=t[:, 2], mode="lines", name="planned TCP path",
                                   line=dict(color="black", width=3, dash="dash")))
    if extras.plane is not None and len(P):
        corners, _ = _plane_patch(extras.plane, P)
        fig.add_trace(go.Mesh3d(x=corners[:, 0], y=corners[:, 1], z=corners[:, 2], i=[0, 0], j=[1, 2], k=[2, 3],
                                color="lightgrey", opacity=0.35, name="support plane", showlegend=True))
    head = " | ".join([title] + list(extras.notes)) if extras.notes else title
    fig.update_layout(title=f"{head}  ({frame} frame, metres)", scene=dict(aspectmode="data"),
                      margin=dict(l=0, r=0, t=40, b=0), legend=dict(itemsizing="constant"))
    return fig


def write_view(path: str, rgb: np.ndarray, depth: np.ndarray, K, shared_js: bool = False, **kw) -> str:
    """Write the view as an HTML file that opens offline; returns the path.

    ``shared_js``: plotly.js is written once as ``plotly.min.js`` beside the file and referenced by it (many
    views in one folder, such as a trial run's); otherwise it is bundled into the file (one file to send).
    """
    import os

    fig = build_figure(rgb, depth, K, **kw)
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    fig.write_html(path, include_plotlyjs="directory" if shared_js else True, full_html=True, auto_open=False)
    return path
