"""One grasp-quality model for every backend's candidates, computed on the observed points only.

For a grasp (TCP pose, width, contact pair) on a prepared scene and the part's points:

- **force closure** (``fc``, 0, 0.5 or 1): at each contact, the observed points that face a finger; 1 when
  a normal there lies within the friction cone about the closing axis (half-angle atan(``friction``)),
  0 when the face is seen and every normal leaves the cone, 0.5 when the face was not seen; the
  grasp takes its worse contact;
- **pad contact** (``area``, 0-1): part points between the pads (the closing region), saturating at
  ``full_contact_points``;
- **clearance** (``clear``, 0-1): scene points in the closing region that are neither part points nor
  within 4 mm of one (another part or object the fingers would close on, such as a brush's bristles
  beside its handle) lower it;
- **gravity wrench** (``hold``, 0-1): the object's weight, acting at its centre of mass estimated from
  the object's observed points (the support-plane-free cloud component that holds the part), makes a
  torque about the closing axis that only the pads' torsional friction resists; ``hold`` =
  1 / (1 + (tau / tau_max)^2) with tau = |((c - p) x g) . y| m g (c the centre of mass, p the TCP,
  g the gravity direction, y the closing axis; c and m from the solid under the observed surface, see
  :func:`estimate_object`) and tau_max = mu F r_t at the lowest friction (``GripModel``, fitted to the
  simulated hand by `anypart bench hand`). A grasp on a heavy part is thus preferred near the object's centre
  of mass; tau / tau_max is each grasp's ``torque_ratio`` on the wire.

score = fc x (0.25 + 0.75 area) x clear x hold. ``GripModel`` holds the parameters (the Panda's 70 N
continuous grip force; the finger pad friction the simulator models).
"""
from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from anypart.geometry import perpendicular
from anypart import gripper
from anypart.grasp.scene import Scene
from anypart.grasps import GraspSet
from anypart.hand import GRIP_FORCE_N, LOWEST_OBJECT_FRICTION, PAD_TORSION_RADIUS_M

G_M_S2 = 9.81
CONTACT_RADIUS_M = 0.006  # observed points this near a contact belong to its face
FACE_MIN_COS = 0.3  # ... if their normal is within 72.5 degrees of the closing axis (they face a finger)
UNSEEN_FACE = 0.5  # force-closure term of a contact whose face the camera did not see


@dataclass(frozen=True)
class GripModel:
    grip_force_n: float = GRIP_FORCE_N  # Panda gripper, continuous grip force, N (both fingers together)
    friction: float = 0.6  # pad-object Coulomb friction used for the cone (the simulator: 1.0 x object 0.4-1.0)
    # the torque about the closing axis is judged at the lowest object friction the world has (0.4), not a guess
    hold_friction: float = LOWEST_OBJECT_FRICTION
    # effective radius of the pads' torsional friction, m: capacity = hold_friction x grip force x this, the torque
    # below which every lift of `anypart bench hand`'s rig held at the lowest friction (anypart.hand)
    torsion_radius_m: float = PAD_TORSION_RADIUS_M
    # the object's mass from the volume V of the solid under the observed surface: mass_1l_kg x (V / 1 litre) ^
    # mass_exponent. A power law below 1, not a density: large objects are mostly hollow (a vessel's shell grows with
    # its area, V^(2/3)), small ones mostly solid. Fitted (least squares on log mass) to the trained types' instances
    # of development seed 0 (scripts/mass_estimate.py --fit, docs/results/hand/mass_law_seed0_trained.json): true
    # over estimated mass p10-p90 0.41-2.0 against 0.39-3.6 for the one density (960 kg/m^3) before it; a steel head
    # still weighs what no view shows, so decisions on it keep a margin (anypart.robot.executor.MAX_TORQUE_RATIO)
    mass_1l_kg: float = 0.527
    mass_exponent: float = 0.538
    column_cell_m: float = 0.006  # the support-plane raster of that solid, m
    full_contact_points: int = 25  # part points between the pads that count as full pad contact
    object_radius_m: float = 0.006  # neighbour distance that joins observed points into one object, m

    def mass_of_volume(self, volume_m3: float) -> float:
        """The estimated mass (kg) of an object whose observed solid has ``volume_m3``."""
        return self.mass_1l_kg * (max(float(volume_m3), 0.0) / 1e-3) ** self.mass_exponent

    @property
    def torque_capacity_nm(self) -> float:
        """The largest torque about the closing axis the two pads hold at ``hold_friction``, N m (two pads, each
        pressing with half the grip force)."""
        return self.hold_friction * self.grip_force_n * self.torsion_radius_m


@dataclass
class ObjectEstimate:
    com_m: np.ndarray  # (3,) centre of mass estimate, camera frame
    mass_kg: float
    n_points: int
    volume_m3: float = 0.0  # the observed solid's volume the mass was estimated from, m^3


def estimate_object(scene: Scene, part_points: np.ndarray, model: GripModel = GripModel(),
                    plane_band_m: float = 0.006) -> ObjectEstimate:
    """The object that holds the part, as a solid under what the camera saw of it: the coarse scene cloud above the
    support plane whose footprint joins the part's (through ``object_radius_m``), rasterised onto the plane in
    ``column_cell_m`` cells, each a column from the plane up to the highest point seen there. Its centre of mass
    is the columns' volume-weighted centroid (a tall head outweighs a low handle, as it does in the world: a point
    centroid counts seen area, not volume) and its mass follows from the columns' volume by the model's power law
    (``GripModel.mass_of_volume``: a bulk figure; a steel head weighs more than any volume's share)."""
    from scipy.sparse import coo_matrix
    from scipy.sparse.csgraph import connected_components
    from scipy.spatial import cKDTree

    pts = scene.coarse_points
    above = (pts @ scene.up + scene.plane_d) > plane_band_m
    idx = np.flatnonzero(above)
    if len(idx) == 0 or len(part_points) == 0:
        c = part_points.mean(0) if len(part_points) else np.zeros(3)
        return ObjectEstimate(c, 0.0, 0)
    sub = pts[idx]
    # one object: the points whose footprints on the support plane join within ``object_radius_m`` of each other
    # (the footprint, not the 3D cloud: a head's side face that the camera does not see would cut the cloud of a
    # hammer in two, its footprint stays whole)
    up = scene.up / np.linalg.norm(scene.up)
    a, b = (w[0] for w in perpendicular(up[None]))  # the plane's two axes
    foot = np.stack([sub @ a, sub @ b], 1)
    tree = cKDTree(foot)
    pairs = tree.query_pairs(model.object_radius_m + 0.006, output_type="ndarray")  # 8 mm voxels: diagonals join
    n = len(sub)
    graph = coo_matrix((np.ones(len(pairs)), (pairs[:, 0], pairs[:, 1])), shape=(n, n)) if len(pairs) else \
        coo_matrix((n, n))
    _, labels = connected_components(graph, directed=False)
    part_foot = np.stack([part_points @ a, part_points @ b], 1)
    _, near = tree.query(part_foot[:: max(1, len(part_points) // 200)], k=1)
    obj = sub[np.isin(labels, np.unique(labels[near]))]
    # columns on the support plane: plane coordinates (a, b), the highest observed point per cell
    heights = obj @ scene.up + scene.plane_d
    cell = model.column_cell_m
    ij = np.floor(np.stack([obj @ a, obj @ b], 1) / cell).astype(np.int64)
    keys, inv = np.unique(ij, axis=0, return_inverse=True)
    top = np.full(len(keys), -np.inf)
    np.maximum.at(top, inv.ravel(), heights)
    top = np.maximum(top, 0.0)
    vol = top * cell * cell
    total = float(vol.sum())
    if total <= 0:
        return ObjectEstimate(obj.mean(0), 0.0, len(obj))
    centre_ab = ((keys + 0.5) * cell * vol[:, None]).sum(0) / total
    h_c = float((vol * top / 2).sum() / total)  # a column's centroid is half its height up
    origin = -scene.plane_d * up  # the plane's point nearest the camera-frame origin (it lies along up)
    com = origin + centre_ab[0] * a + centre_ab[1] * b + h_c * up
    return ObjectEstimate(com, model.mass_of_volume(total), len(obj), total)


def torque_ratio(obj: ObjectEstimate, R: np.ndarray, centers: np.ndarray, up: np.ndarray,
                 model: GripModel = GripModel()) -> tuple[np.ndarray, np.ndarray]:
    """Grasps (rotations R (A, 3, 3), TCPs (A, 3), camera frame): the object's weight's torque about each closing
    axis over the pads' capacity (A,) (above 1 it is expected to turn in the grip), and the lever arms (A,), m."""
    rel = obj.com_m[None] - centers
    down = -up  # gravity, in the camera frame (the support plane's normal points up)
    d_axis = np.abs(np.einsum("nj,nj->n", np.cross(rel, down[None]), R[:, :, 1]))  # lever arm about y
    tau = obj.mass_kg * G_M_S2 * d_axis
    return tau / model.torque_capacity_nm, d_axis


def gravity_hold(obj: ObjectEstimate, R: np.ndarray, centers: np.ndarray, up: np.ndarray,
                 model: GripModel = GripModel(), with_lever: bool = False):
    """The gravity-wrench term (A,) of grasps: 1 / (1 + torque_ratio^2); with ``with_lever`` also the lever arms
    (A,), m."""
    ratio, d_axis = torque_ratio(obj, R, centers, up, model)
    hold = 1.0 / (1.0 + ratio ** 2)
    return (hold, d_axis) if with_lever else hold


def grasp_quality(scene: Scene, grasps: GraspSet, part_points: np.ndarray, model: GripModel = GripModel(),
                  obj: ObjectEstimate | None = None) -> tuple[np.ndarray, dict[str, np.ndarray]]:
    """Scores (N,) in [0, 1] and the terms (fc, area, clear, hold) of each grasp (see the module docstring)."""
    n = len(grasps)
    if n == 0:
        z = np.zeros(0)
        return z, {"fc": z, "area": z, "clear": z, "hold": z, "d_axis_m": z, "extent_m": z}
    from scipy.spatial import cKDTree

    y = grasps.poses[:, :3, 1]
    # force closure from the observed normals at the contacts: the contact face is the observed points within
    # CONTACT_RADIUS_M of a contact that face sideways (|n . y| >= FACE_MIN_COS); seen with every normal outside the
    # cone -> 0, a normal inside -> 1, not seen (a single view rarely sees both faces) -> UNSEEN_FACE
    cos_cone = np.cos(np.arctan(model.friction))
    per_contact = np.empty((n, 2))
    near = scene.tree.query_ball_point(grasps.contacts.reshape(-1, 3), r=CONTACT_RADIUS_M)
    for k, idx in enumerate(near):
        i = k // 2
        c = np.abs(scene.normals[idx] @ y[i]) if idx else np.zeros(0)
        face = c[c >= FACE_MIN_COS]
        per_contact[i, k % 2] = UNSEEN_FACE if len(face) == 0 else float((face >= cos_cone).any())
    fc = per_contact.min(axis=1)
    # pad contact and clearance in the closing region
    part_tree = cKDTree(part_points) if len(part_points) else None
    area = np.zeros(n)
    clear = np.ones(n)
    extent = np.zeros(n)  # the part's span along the closing axis between the fully open fingers, m
    lo_open, hi_open = gripper.boxes(gripper.MAX_WIDTH_M)["closing"]
    for i in range(n):
        T, w = grasps.poses[i], grasps.widths[i]
        lo, hi = gripper.boxes(w)["closing"]
        if len(part_points):
            local = (part_points - T[:3, 3]) @ T[:3, :3]
            area[i] = min(1.0, gripper.in_box(local, lo, hi).sum() / model.full_contact_points)
            between = local[gripper.in_box(local, lo_open, hi_open), 1]
            extent[i] = float(between.max() - between.min()) if len(between) else 0.0
        idx = scene.tree.query_ball_point(T[:3, 3], r=float(np.linalg.norm(np.maximum(np.abs(lo), np.abs(hi)))))
        if idx:
            cand = scene.points[idx]
            inside = gripper.in_box((cand - T[:3, 3]) @ T[:3, :3], lo, hi)
            if inside.any() and part_tree is not None:
                d, _ = part_tree.query(cand[inside], k=1)
                foreign = int((d > 0.004).sum())
                clear[i] = float(np.exp(-foreign / 8.0))
    # the gravity wrench about the closing axis
    obj = obj if obj is not None else estimate_object(scene, part_points, model)
    hold, d_axis = gravity_hold(obj, grasps.poses[:, :3, :3], grasps.poses[:, :3, 3], scene.up, model,
                                with_lever=True)
    score = fc * (0.25 + 0.75 * area) * clear * hold
    return score, {"fc": fc, "area": area, "clear": clear, "hold": hold, "d_axis_m": d_axis, "extent_m": extent}
