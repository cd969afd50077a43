"""The Panda hand as boxes in the TCP frame (``panda_grasptarget``): the dimensions of :mod:`anypart.hand`
turned into the boxes, lowest points and point samples that the planners, the stage and the trials' judge
(``anypart.robot.feasibility``) check. The collision
counts and samples follow the fingers' taper; ``boxes`` and ``lowest_above_plane`` keep the full-thickness box
(an outer bound)."""
from __future__ import annotations

import numpy as np

from anypart.hand import (FINGER_HALF_X, FINGER_THICK_Y, FINGER_Z, PALM_HALF_X, PALM_HALF_Y,  # noqa: F401
                          PALM_PLATE_HALF_X, PALM_PLATE_Z, PALM_Z, MAX_OPENING_M as MAX_WIDTH_M, finger_thickness_y)

# distance from the TCP to the farthest point of the hand, for neighbourhood queries
REACH_M = float(np.linalg.norm([PALM_HALF_X, PALM_HALF_Y, PALM_Z[0]]))


def boxes(width: float, margin: float = 0.0) -> dict[str, tuple[np.ndarray, np.ndarray]]:
    """Axis-aligned boxes (lo, hi) in the TCP frame: palm, the plate on its face, the two fingers, the closing
    region."""
    h = width / 2.0
    m = margin
    return {
        "palm": (np.array([-PALM_HALF_X - m, -PALM_HALF_Y - m, PALM_Z[0] - m]),
                 np.array([PALM_HALF_X + m, PALM_HALF_Y + m, PALM_Z[1]])),
        "plate": (np.array([-PALM_PLATE_HALF_X - m, -PALM_HALF_Y - m, PALM_PLATE_Z[0]]),
                  np.array([PALM_PLATE_HALF_X + m, PALM_HALF_Y + m, PALM_PLATE_Z[1] + m])),
        "finger_pos": (np.array([-FINGER_HALF_X - m, h, FINGER_Z[0]]),
                       np.array([FINGER_HALF_X + m, h + FINGER_THICK_Y + m, FINGER_Z[1] + m])),
        "finger_neg": (np.array([-FINGER_HALF_X - m, -h - FINGER_THICK_Y - m, FINGER_Z[0]]),
                       np.array([FINGER_HALF_X + m, -h, FINGER_Z[1] + m])),
        "closing": (np.array([-FINGER_HALF_X, -h, FINGER_Z[0]]), np.array([FINGER_HALF_X, h, FINGER_Z[1]])),
    }


def lowest_above_plane(R: np.ndarray, centers: np.ndarray, widths: np.ndarray, up: np.ndarray,
                       plane_d: float) -> np.ndarray:
    """Signed height (m) of each candidate hand's lowest point above the plane ``up . p + plane_d = 0``.

    Exact for the box model: the lowest corner of a box (lo, hi) along ``u = R^T up`` is
    ``sum_j min(u_j lo_j, u_j hi_j)``; palm and both fingers, (A,) metres.
    """
    u = np.einsum("aij,i->aj", R, up)  # the plane normal in each TCP frame
    base = centers @ up + plane_d
    h = np.asarray(widths) / 2.0

    def box_min(lo, hi):
        return np.minimum(u * lo, u * hi).sum(axis=1)

    fx = np.full(len(R), FINGER_HALF_X)
    z0, z1 = np.full(len(R), FINGER_Z[0]), np.full(len(R), FINGER_Z[1])
    palm = box_min(np.array([-PALM_HALF_X, -PALM_HALF_Y, PALM_Z[0]]), np.array([PALM_HALF_X, PALM_HALF_Y, PALM_Z[1]]))
    palm = np.minimum(palm, box_min(np.array([-PALM_PLATE_HALF_X, -PALM_HALF_Y, PALM_PLATE_Z[0]]),
                                    np.array([PALM_PLATE_HALF_X, PALM_HALF_Y, PALM_PLATE_Z[1]])))
    pos = box_min(np.stack([-fx, h, z0], 1), np.stack([fx, h + FINGER_THICK_Y, z1], 1))
    neg = box_min(np.stack([-fx, -h - FINGER_THICK_Y, z0], 1), np.stack([fx, -h, z1], 1))
    return base + np.minimum(palm, np.minimum(pos, neg))


def in_box(local: np.ndarray, lo: np.ndarray, hi: np.ndarray) -> np.ndarray:
    """Which of the points (..., 3) lie inside the box."""
    return np.all((local >= lo) & (local <= hi), axis=-1)


def collision_counts(local: np.ndarray, widths: np.ndarray, margin: float = 0.0,
                     palm_margin: float = 0.0) -> np.ndarray:
    """Scene points inside the palm or either finger, for grasp candidates.

    ``local``: (A, K, 3) scene points in each candidate's TCP frame; ``widths``: (A,) m; ``margin`` (m) pads the
    hand's outer faces and the plate's face (not the fingers' inner faces, nor the palm body's face beside the
    plate); ``palm_margin`` (m)
    pads the palm and its plate on every side, the faces toward the fingers included: a clearance the palm keeps
    from what was observed.
    """
    return collision_counts_xyz(local[..., 0], local[..., 1], local[..., 2], widths, margin, palm_margin)


def collision_counts_xyz(x: np.ndarray, y: np.ndarray, z: np.ndarray, widths: np.ndarray,
                         margin: float = 0.0, palm_margin: float = 0.0) -> np.ndarray:
    """``collision_counts`` with the TCP-frame coordinates given as three (A, K) arrays."""
    h = (np.asarray(widths) / 2.0)[:, None]
    m = max(margin, palm_margin)
    palm = (np.abs(x) <= PALM_HALF_X + m) & (np.abs(y) <= PALM_HALF_Y + m) & \
           (z >= PALM_Z[0] - m) & (z <= PALM_Z[1] + palm_margin)
    palm |= (np.abs(x) <= PALM_PLATE_HALF_X + m) & (np.abs(y) <= PALM_HALF_Y + m) & \
            (z >= PALM_PLATE_Z[0]) & (z <= PALM_PLATE_Z[1] + m)  # the plate on its face
    fz = (z >= FINGER_Z[0]) & (z <= FINGER_Z[1] + margin) & (np.abs(x) <= FINGER_HALF_X + margin)
    ay = np.abs(y)
    fingers = fz & (ay >= h) & (ay <= h + finger_thickness_y(z) + margin)  # the tapered outer face
    return (palm | fingers).sum(axis=-1)


def finger_samples(widths: np.ndarray, n_x: int = 2, n_y: int = 2, n_z: int = 4) -> np.ndarray:
    """Points sampled in both fingers (tapered), (A, 2 * n_x * n_y * n_z, 3), TCP frame, for free-space checks."""
    xs = np.linspace(-FINGER_HALF_X, FINGER_HALF_X, n_x)
    ys = np.linspace(0.0, 1.0, n_y)  # a share of the thickness at each height
    zs = np.linspace(FINGER_Z[0], FINGER_Z[1], n_z)
    g = np.array(np.meshgrid(xs, ys, zs, indexing="ij")).reshape(3, -1).T  # (m, 3), inner face at y = 0
    g[:, 1] *= finger_thickness_y(g[:, 2])
    h = (np.asarray(widths) / 2.0)[:, None]
    pos = np.broadcast_to(g, (len(h),) + g.shape).copy()
    pos[..., 1] += h
    neg = pos.copy()
    neg[..., 1] *= -1
    return np.concatenate([pos, neg], axis=1)


def palm_samples(n_y: int = 9) -> np.ndarray:
    """Points on the palm's faces toward the fingers (its plate's at ``PALM_PLATE_Z[1]``, x = 0; the body's beside
    it at ``PALM_Z[1]``, its two long edges), (3 * n_y, 3), TCP frame, for free-space checks."""
    ys = np.linspace(-PALM_HALF_Y, PALM_HALF_Y, n_y)
    rows = [(0.0, PALM_PLATE_Z[1]), (-PALM_HALF_X, PALM_Z[1]), (PALM_HALF_X, PALM_Z[1])]
    return np.array([(x, y, z) for x, z in rows for y in ys])
