"""An analytic antipodal grasp planner: no weights, numpy + scipy, CPU.

For seed points on the part (drawn at random, plus those nearest the object's estimated centre of mass) it builds
Panda TCP frames that approach top-down onto the support plane, against the surface normal, along the camera
ray and, on surfaces steeper than 30 degrees, down along the surface (a slanted thin wall straddled); turns the
closing axis through 0..180 degrees and tries several depths (downward approaches retreat until the open hand
clears the support plane, so parts lying flat stay graspable with the fingertips just above the table); where none
survives, it tries once more with only the fingertips past the surface (``FINGERTIP_DEPTHS_M``), and where that finds
nothing either, with every hand turned about its own closing axis (``TILTS_RAD``: the same contacts, the fingers
coming in from a side under a body that covers the part from above). Where every grasp the first passes find is
estimated to turn in the pads under the object's weight (its torque ratio above ``ROLL_IF_RATIO``: a bar held far
from the mass, closed across level), the same candidates rolled about their own x axis (``ROLLS_RAD``) join them: the
closing axis leans toward the vertical in the plane across the part, and the weight's torque moves off it. For each candidate
the part points between the fingers give the contact pair and the width (<= 0.08 m). A candidate is kept when

- each contact's observed face (band points whose normal points at that finger; the other face of a thin
  wall and the top are not it) lies within the friction cone, and, where the face is unseen (a flat part
  seen from above), the part's outline across the pad is square to the closing axis within 37 degrees (a
  bar is not closed on along its diagonal); the fingers open by the outline's lean so no corner cuts in;
- no observed point that is not the part lies in a pad's footprint beyond the part's extreme toward that pad
  (``FIRST_TOUCH_M``: closing would meet it first, a cap above a neck, and never touch the part);
- neither finger nor the palm contains a point of the whole scene cloud (the support plane analytically,
  then point by point, best-scored first).

The score weighs contact quality, support (points between the pads), the view (approach along the camera
ray), how far the pads reach past the contact surface, and observed points between the pads that are not
the part (the body under a mug's rim, bristles beside a brush's handle). All candidates of all seeds are
evaluated in one batch.
"""
from __future__ import annotations

import numpy as np

from anypart import gripper
from anypart.grasp.base import GraspBackend
from anypart.grasp.quality import GripModel, ObjectEstimate, estimate_object, gravity_hold, torque_ratio
from anypart.geometry import perpendicular
from anypart.grasp.scene import Scene, estimate_normals, voxel_downsample
from anypart.grasp.collision import in_free_space
from anypart.grasps import GraspSet, stack_poses
from anypart.torch_utils import ieee_denormals

BIN_M = 0.004  # closing-axis histogram bin, metres
HALF_SPAN_M = 0.06  # how far along the closing axis to look for the part's extent
CLEARANCE_M = 0.004  # extra opening on each side, metres
FRICTION_COEF = 0.6  # friction cone half-angle atan(0.6) = 31 degrees
PART_VOXEL_M = 0.004  # part cloud resolution for candidate evaluation
MAX_PART_POINTS = 600
TABLE_CLEARANCE_M = 0.004  # the open hand's lowest point stays this far above the support plane
PAD_FULL_OVERLAP_M = 0.02  # pads reaching this far past the contact surface score full marks, metres
# a contact's face: points whose normal is within 45 degrees of pointing at its finger (an edge between a top and
# a side, whose estimated normals lie between the two, is neither)
FACE_MIN_COS = 0.7
FOREIGN_GAP_M = 0.005  # a scene point this far from every part point is not the part, metres
CONTACT_BAND_M = 0.004  # the pads touch the closing region's points this far inward of the part's extremes, m
WEDGE_LOOK_M = 0.012  # how far past the fingertips to look for the part widening, metres
WEDGE_MARGIN_M = 0.003  # ... by more than this beyond the contacts, metres
# a pad meets what lies nearest it in its footprint first: observed points that are not the part and stand more than
# this beyond the part's extreme toward a pad (a cap above a bottle's neck, a brush's head beside its bristles) are
# touched before the part, which the pads then never reach; such candidates are dropped, metres
FIRST_TOUCH_M = 0.002
# ... where "not the part" is an observed point this far from every voxel of the part's mask: farther than the open
# fingers' 4 mm beyond the part, so that a mask stopping short of its part's edge (a rim the segmenter missed, within
# the clearance the fingers open by) is not taken for something else, metres
FIRST_GAP_M = 0.006
COM_SEEDS = 8  # seeds on the part points nearest the object's estimated centre of mass
HOLD_WEIGHT = 0.6  # share of the score scaled by the gravity-wrench term (a heavy part is held near the mass)
EDGE_BAND_M = 0.004  # the outline's two sample bands lie beyond +-this across the finger width, metres
WALL_MIN_SIN = 0.5  # surfaces steeper than 30 degrees get the approach down along them
EDGE_MIN_COS = 0.8  # outline normal within 37 degrees of the closing axis (the 0.6 friction cone + 6 deg for voxels)
# where no candidate survives at the usual depths: the TCP this far *before* the surface point (negative), so only the
# fingertips' last 3 mm reach past it: a thin wall or lip whose far side has more of the part a finger length below it
# (a foot ring, a lid's edge) is pinched at its top
FINGERTIP_DEPTHS_M = np.array([-0.004])
# and where nothing survives either: every candidate turned about its own closing axis by these angles (the pads on
# the same contacts, the palm swung off a body beside or above the part), all depths, the best of all tilts kept
TILTS_RAD = np.deg2rad([30.0, -30.0, 60.0, -60.0])
MAX_TILTED_RISE = 0.26  # a tilted approach rises at most this much against gravity (15 degrees above level)
# where every grasp found is estimated to turn in the pads (its torque ratio, anypart.grasp.quality.torque_ratio, above
# ROLL_IF_RATIO): every candidate also rolled about its own x axis (the fingers' width, along a bar closed across) by
# these angles, so the closing axis leans out of the horizontal toward the vertical in the plane across the part: the
# weight's torque about a bar held far from the mass then loads the pads' tangential friction across their width more
# and their torsion less (the pads on the same cross-section of the part, the hand coming in from a side)
ROLL_IF_RATIO = 1.0
ROLL_DEFAULT = "off"  # option roll's default (the pass's rule, docs/benchmarks.md "A roll pass": not met on seed 43)
ROLLS_RAD = np.deg2rad([35.0, -35.0, 60.0, -60.0])


def _unit(v: np.ndarray) -> np.ndarray:
    return v / np.linalg.norm(v, axis=-1, keepdims=True)


class AntipodalBackend(GraspBackend):
    default_model_id = "analytic"

    def __init__(self, name: str = "antipodal", model_id: str | None = None, device: str | None = None,
                 num_seeds: int = 32, num_angles: int = 8, depths: tuple[float, ...] = (0.002, 0.012, 0.022, 0.032),
                 first_touch_m: float = FIRST_TOUCH_M, table_clearance_m: float = TABLE_CLEARANCE_M, **options):
        super().__init__(name, model_id, device or "cpu", **options)
        # the first-touch check's margin, m (FIRST_TOUCH_M; option first_touch_m, inf turns the check off)
        self.first_touch_m = float(first_touch_m)
        if not self.first_touch_m >= 0:
            raise ValueError(f"first_touch_m must be >= 0 metres (inf: off), got {first_touch_m!r}")
        # how far above the support plane downward approaches keep the open hand, m (TABLE_CLEARANCE_M; option)
        self.table_clearance_m = float(table_clearance_m)
        if not 0.0 <= self.table_clearance_m <= 0.02:
            raise ValueError(f"table_clearance_m must be in [0, 0.02] metres, got {table_clearance_m!r}")
        # the roll pass (ROLLS_RAD) where every grasp found would turn in the pads (option roll: on; off, the default:
        # on seed 43 it held no more trials than without, against the rule written before the run, docs/benchmarks.md)
        roll = str(options.get("roll", ROLL_DEFAULT)).lower()
        if roll not in ("on", "off"):
            raise ValueError(f"roll must be on or off, got {options.get('roll')!r}")
        self.roll = roll == "on"
        self.num_seeds = int(num_seeds)
        self.num_angles = int(num_angles)
        self.depths = np.array(depths, dtype=np.float64)
        self.grip = GripModel()  # the gripper and the object's assumed density, for the gravity-wrench term
        # a list to which each candidate batch appends how many candidates survive each check (None: not kept);
        # for development (scripts/dev_replay_planner.py --tallies): why a request found no grasp
        self.tallies: list[dict] | None = None

    def frames(self, p: np.ndarray, n: np.ndarray, up: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """Candidate rotations (A, 3, 3) (columns x, y, z) and the seed index of each."""
        ray = _unit(p)
        # top-down first: on a surface facing up it stands in for the (noisy) normal's approach, whose few
        # degrees of tilt would lift the lower finger off a flat part; then against the normal, along the ray;
        # last down along a steep surface (its steepest descending tangent): the fingers straddle a slanted thin
        # wall, one each side, where a vertical finger would run into the wall below the contact
        t = (n @ up)[:, None] * n - up  # -up less its part along the normal
        tn = np.linalg.norm(t, axis=1, keepdims=True)
        along_wall = np.where(tn > WALL_MIN_SIN, t / np.maximum(tn, 1e-9), 0.0)
        cands = [np.broadcast_to(-up, n.shape), -n, ray, along_wall]
        Rs, owners = [], []
        th = np.arange(self.num_angles) * np.pi / self.num_angles
        for k, a in enumerate(cands):
            a = np.ascontiguousarray(a)
            ok = np.einsum("ij,ij->i", a, ray) >= 0.0  # never approach from behind the observed surface
            ok &= np.einsum("ij,ij->i", a, a) > 0.5  # (no tangent on a level surface)
            for prev in cands[:k]:  # skip approaches that duplicate an earlier one
                ok &= np.einsum("ij,ij->i", a, prev) < 0.97
            idx = np.nonzero(ok)[0]
            if len(idx) == 0:
                continue
            z = a[idx]
            u, v = perpendicular(z)
            y = np.cos(th)[None, :, None] * u[:, None] + np.sin(th)[None, :, None] * v[:, None]  # (s, n, 3)
            zz = np.broadcast_to(z[:, None], y.shape)
            x = np.cross(y, zz)
            Rs.append(np.stack([x, y, zz], axis=-1).reshape(-1, 3, 3))
            owners.append(np.repeat(idx, len(th)))
        if not Rs:
            return np.zeros((0, 3, 3)), np.zeros(0, dtype=np.int64)
        return np.concatenate(Rs), np.concatenate(owners)

    def predict(self, scene: Scene, region: np.ndarray, rng: np.random.Generator, max_grasps: int) -> GraspSet:
        pts = voxel_downsample(scene.region_points(region), PART_VOXEL_M)
        off_plane = np.abs(pts @ scene.up + scene.plane_d) > 0.006  # the table itself is not a grasp target
        if off_plane.sum() >= 5:
            pts = pts[off_plane]
        if len(pts) < 5:
            return GraspSet()
        full = pts  # every voxel of the part: what is not near one of them is not the part (the first-touch check)
        if len(pts) > MAX_PART_POINTS:
            pts = pts[rng.choice(len(pts), MAX_PART_POINTS, replace=False)]
        normals = estimate_normals(scene.points, scene.tree, query=pts)
        with ieee_denormals():  # scipy KD-trees (see ieee_denormals)
            obj = estimate_object(scene, pts, self.grip)
        # more seeds for larger regions (the post-filter mode sees the scene around the part)
        n_seeds = int(min(len(pts), self.num_seeds * np.clip(len(pts) / 300.0, 1.0, 3.0)))
        seeds = rng.choice(len(pts), size=n_seeds, replace=False)
        # and the part's points nearest the object's estimated centre of mass across the vertical (where a heavy
        # object's weight turns least about the pads), wherever the random draw fell
        rel = pts - obj.com_m
        across = np.linalg.norm(rel - np.outer(rel @ scene.up, scene.up), axis=1)
        seeds = np.unique(np.concatenate([seeds, np.argsort(across, kind="stable")[:COM_SEEDS]]))
        R0, owner0 = self.frames(pts[seeds], normals[seeds], scene.up)
        if len(R0) == 0:
            return GraspSet()
        def run(R0: np.ndarray, owner0: np.ndarray, depths: np.ndarray) -> GraspSet:
            nd = len(depths)
            R = np.repeat(R0, nd, axis=0)
            owner = np.repeat(owner0, nd)
            depth = np.tile(depths, len(R0))
            centers = pts[seeds][owner] + R[:, :, 2] * depth[:, None]  # the TCP lies `depth` beyond the surface point
            centers = self._above_table(scene, R, centers, self.table_clearance_m)
            return self._evaluate(scene, pts, normals, R, centers, max_grasps, obj, full)

        for depths in (self.depths, FINGERTIP_DEPTHS_M):  # the fingertip pinch only where nothing else is found
            found = run(R0, owner0, depths)
            if len(found):
                return self._rolled(found, scene, obj, R0, owner0, pts[seeds], run, max_grasps)
        # nothing survived: every candidate's palm or fingers met the scene (a body beside or above the part);
        # swing each hand about its own closing axis, so the pads meet the same contacts from a side
        tilted = []
        for tilt in TILTS_RAD:
            Rt, owner_t = self.tilted(R0, owner0, tilt, pts[seeds], scene.up)
            if len(Rt):
                tilted.append(run(Rt, owner_t, self.depths))
        found = GraspSet.concat(tilted)
        return found.sorted().take(np.arange(min(len(found), max_grasps))) if len(found) else found

    def _rolled(self, found: GraspSet, scene: Scene, obj: ObjectEstimate, R0: np.ndarray, owner0: np.ndarray,
                seed_pts: np.ndarray, run, max_grasps: int) -> GraspSet:
        """``found``, or where every grasp in it is estimated to turn in the pads (ROLL_IF_RATIO), ``found`` with the
        rolled candidates (ROLLS_RAD) beside it, the best-scored kept (the score weighs the hold)."""
        if not self.roll or float(torque_ratio(obj, found.poses[:, :3, :3], found.poses[:, :3, 3], scene.up,
                                               self.grip)[0].min()) <= ROLL_IF_RATIO:
            return found
        rolled = [found]
        for roll in ROLLS_RAD:
            Rr, owner_r = self.tilted(R0, owner0, roll, seed_pts, scene.up, axis=0)
            if len(Rr):
                rolled.append(run(Rr, owner_r, self.depths))
        out = GraspSet.concat(rolled).sorted()
        return out.take(np.arange(min(len(out), max_grasps)))

    @staticmethod
    def tilted(R0: np.ndarray, owner0: np.ndarray, tilt_rad: float, seed_pts: np.ndarray,
               up: np.ndarray, axis: int = 1) -> tuple[np.ndarray, np.ndarray]:
        """The candidates ``R0`` (columns x, y, z) turned by ``tilt_rad`` about their own closing axis (``axis`` 1,
        y; 0: about x, a roll), kept where the approach still looks away from the camera and does not come up from
        under the support plane."""
        c, s = np.cos(tilt_rad), np.sin(tilt_rad)
        if axis == 1:
            Ry = np.array([[c, 0.0, s], [0.0, 1.0, 0.0], [-s, 0.0, c]])
        else:
            Ry = np.array([[1.0, 0.0, 0.0], [0.0, c, -s], [0.0, s, c]])
        R = R0 @ Ry
        z = R[:, :, 2]
        ok = (np.einsum("ij,ij->i", z, _unit(seed_pts[owner0])) >= 0.0) & (z @ up <= MAX_TILTED_RISE)
        return R[ok], owner0[ok]

    @staticmethod
    def _above_table(scene: Scene, R: np.ndarray, centers: np.ndarray,
                     clearance_m: float = TABLE_CLEARANCE_M) -> np.ndarray:
        """Retreat downward approaches along their axis until the open hand clears the support plane.

        Thin parts lying on the table (a knife blade, a brush, pliers) are only graspable from above
        with the fingertips just over the table: a fixed depth past the top surface would put them
        through it (the trials that showed it: docs/benchmarks.md).
        """
        h = gripper.lowest_above_plane(R, centers, np.full(len(R), gripper.MAX_WIDTH_M), scene.up, scene.plane_d)
        down = -(R[:, :, 2] @ scene.up)  # how much of the approach points into the table
        lift = np.where((h < clearance_m) & (down > 0.2), (clearance_m - h) / np.maximum(down, 0.2), 0.0)
        return centers - R[:, :, 2] * lift[:, None]

    def _evaluate(self, scene: Scene, P: np.ndarray, Np: np.ndarray, R: np.ndarray, centers: np.ndarray,
                  max_grasps: int = 200, obj: ObjectEstimate | None = None,
                  part_full: np.ndarray | None = None) -> GraspSet:
        """Geometry of every candidate, then the friction cone on the survivors, then the collision check
        on the best-scored first until ``max_grasps`` are collision-free.

        Float32 throughout the (candidates x part points) work: the 4 mm bins and the 3 mm contact bands
        are far above its precision. Each coordinate is one GEMM: (A, 3) @ (3, K).
        """
        f32 = np.float32
        P32, R32, c32 = P.astype(f32), R.astype(f32), centers.astype(f32)
        off = np.einsum("ai,aij->aj", c32, R32)  # R^T c

        def coord(j):  # (A, K): the part points' j-th coordinate in each candidate's TCP frame
            return R32[:, :, j] @ P32.T - off[:, j:j + 1]

        y = coord(1)
        slab = (np.abs(y) <= HALF_SPAN_M) & (np.abs(coord(0)) <= gripper.FINGER_HALF_X)
        z = coord(2)
        slab &= (z >= gripper.FINGER_Z[0]) & (z <= gripper.FINGER_Z[1])
        del z
        nb = int(round(2 * HALF_SPAN_M / BIN_M))
        c = nb // 2
        ai, ki = np.nonzero(slab)
        occ = np.zeros((len(R), nb), dtype=bool)
        occ[ai, np.clip(((y[ai, ki] + HALF_SPAN_M) / BIN_M).astype(np.int64), 0, nb - 1)] = True
        # the contiguous run of occupied bins around the centre (one-bin gaps bridged)
        filled = occ | (np.roll(occ, 1, axis=1) & np.roll(occ, -1, axis=1))
        has_center = filled[:, c - 1:c + 1].any(axis=1)
        right_empty, left_empty = ~filled[:, c:], ~filled[:, :c][:, ::-1]
        r_stop = np.where(right_empty.any(1), right_empty.argmax(1), nb - c)
        l_stop = np.where(left_empty.any(1), left_empty.argmax(1), c)
        g = np.nonzero(has_center & (r_stop < nb - c) & (l_stop < c))[0]  # the run ends on both sides
        tally = {"candidates": len(R), "part between the pads": len(g)}
        if self.tallies is not None:
            self.tallies.append(tally)
        if len(g) == 0:
            return GraspSet()
        y, slab = y[g], slab[g]
        y_hi_b = ((c + r_stop[g]) * BIN_M - HALF_SPAN_M).astype(f32)
        y_lo_b = ((c - l_stop[g]) * BIN_M - HALF_SPAN_M).astype(f32)
        inrun = slab & (y >= y_lo_b[:, None]) & (y <= y_hi_b[:, None])
        count = inrun.sum(1)
        y_min = np.where(inrun, y, np.inf).min(1)
        y_max = np.where(inrun, y, -np.inf).max(1)
        width = (y_max - y_min).astype(np.float64) + 2 * CLEARANCE_M
        ok = (count >= 4) & (width <= gripper.MAX_WIDTH_M)
        h = np.nonzero(ok)[0]
        tally["fits the opening"] = len(h)
        if len(h) == 0:
            return GraspSet()
        g, y, inrun, count, y_min, y_max, width = g[h], y[h], inrun[h], count[h], y_min[h], y_max[h], width[h]
        # friction cone on the observed contact normals at both extremes
        N32 = Np.astype(f32)
        Ny = R32[g, :, 1] @ N32.T
        cos_cone = 1.0 / np.sqrt(1.0 + FRICTION_COEF ** 2)
        quality, cone_ok = np.zeros(len(g)), np.ones(len(g), dtype=bool)
        zc = R32[g, :, 2] @ P32.T - off[g, 2:3]
        overlap = np.full(len(g), np.inf)
        seen: list[np.ndarray] = []
        contact_pts: list[np.ndarray] = []
        for sel, sign in ((inrun & (y <= y_min[:, None] + 0.003), -1.0), (inrun & (y >= y_max[:, None] - 0.003), 1.0)):
            # how far each pad reaches past the part's first observed surface at its contact
            overlap = np.minimum(overlap, gripper.FINGER_Z[1] - np.where(sel, zc, np.inf).min(1))
            contact_pts.append((sel.astype(f32) @ P32) / np.maximum(sel.sum(1), 1)[:, None])  # the band's mean point
            # the contact's face: the band's points whose normal points out toward this finger (a thin wall puts
            # both of its faces in the band; the face toward the other finger and the top are not this contact)
            outward = sign * Ny
            face = sel & (outward >= FACE_MIN_COS)
            n_face = face.sum(1)
            along = np.where(face, outward, 0.0).sum(1) / np.maximum(n_face, 1)
            observed = n_face >= 1  # one 4 mm voxel of a seen face decides (a curved side shows few)
            seen.append(observed)
            cone_ok &= ~observed | (along >= cos_cone)
            quality += np.where(observed, along, 0.5) / 2
        # unseen side faces (a flat part seen from above): the part's outline across the pads stands in
        # for their normals, so a rectangle is not closed on along its diagonal
        x = (R32[g, :, 0] @ P32.T - off[g, 0:1])
        outline = self._edge_alignment(x, y, inrun)
        edge = np.where(np.stack(seen, 1), 1.0, outline).min(1)
        # an outline that meets a pad at an angle reaches past its extreme sample toward the pad's far corner:
        # open that much more on each side (tan of the angle times the pad's half width)
        lean = np.where(outline > 0, np.sqrt(np.maximum(1.0 / np.maximum(outline, 1e-6) ** 2 - 1.0, 0.0)), 0.0)
        lean = np.minimum(lean, 1.0) * gripper.FINGER_HALF_X
        tally["friction cone"] = int(cone_ok.sum())
        cone_ok &= edge >= EDGE_MIN_COS
        tally["outline square"] = int(cone_ok.sum())
        # a part that widens just past the fingertips (a cylinder's front taken at a shallow depth) meets the pads
        # on a surface that tapers toward the palm: closing squeezes it out of the hand
        beyond = (zc > gripper.FINGER_Z[1]) & (zc <= gripper.FINGER_Z[1] + WEDGE_LOOK_M) & \
            (np.abs(x) <= gripper.FINGER_HALF_X)
        wider = beyond & ((y < y_min[:, None] - WEDGE_MARGIN_M) | (y > y_max[:, None] + WEDGE_MARGIN_M)) & \
            (np.abs(y) <= HALF_SPAN_M)
        cone_ok &= wider.sum(1) < 2
        keep = np.nonzero(cone_ok)[0]
        tally["no wedge"] = len(keep)
        if len(keep) == 0:
            return GraspSet()
        quality = quality * edge
        overlap = overlap[keep]
        contacts = np.stack(contact_pts, axis=1)[keep].astype(np.float64)  # (A, 2, 3): -y and +y contacts
        g = g[keep]
        R, centers = R[g], centers[g]
        count, quality, lean = count[keep], quality[keep], lean[keep]
        # the span the open fingers must clear
        y_min, y_max = y_min[keep].astype(np.float64) - lean[:, 0], y_max[keep].astype(np.float64) + lean[:, 1]
        width = y_max - y_min + 2 * CLEARANCE_M
        fits = width <= gripper.MAX_WIDTH_M
        tally["fits with the lean"] = int(fits.sum())
        if not fits.all():
            f = np.nonzero(fits)[0]
            if len(f) == 0:
                return GraspSet()
            R, centers, count, quality = R[f], centers[f], count[f], quality[f]
            y_min, y_max, width, overlap, contacts = y_min[f], y_max[f], width[f], overlap[f], contacts[f]
        shift = (y_min + y_max) / 2
        centers = centers + R[:, :, 1] * shift[:, None]  # centre the fingers on the part
        ray = _unit(centers)
        view = np.einsum("aj,aj->a", R[:, :, 2], ray)
        support = np.minimum(count / 30.0, 1.0)
        pads = np.clip(overlap / PAD_FULL_OVERLAP_M, 0.0, 1.0)
        with ieee_denormals():  # scipy KD-trees (see ieee_denormals)
            foreign, first = self._foreign_share(scene, P, R, centers, width, part_full, self.first_touch_m)
            obj = obj if obj is not None else estimate_object(scene, P, self.grip)
        hold = gravity_hold(obj, R, centers, scene.up, self.grip)
        score = (0.35 * quality + 0.25 * support + 0.2 * view + 0.2 * pads) * (1.0 - foreign) * \
            (1.0 - HOLD_WEIGHT + HOLD_WEIGHT * hold)
        # the support plane analytically first (exact for the box model, and right where the table is
        # occluded), then the point check on the best-scored first (stable: ties keep candidate order)
        above = gripper.lowest_above_plane(R, centers, width, scene.up, scene.plane_d) > 0.001
        tally["above the table"] = int(above.sum())
        above &= ~first  # the pads would meet something else before the part
        tally["touches the part first"] = int(above.sum())
        order = np.argsort(-np.where(above, score, -np.inf), kind="stable")[:int(above.sum())]
        free_idx: list[np.ndarray] = []
        n_free = 0
        chunk = 256
        for start in range(0, len(order), chunk):
            sl = order[start:start + chunk]
            f = sl[self._collision_free(scene, R[sl], centers[sl], width[sl])]
            free_idx.append(f)
            n_free += len(f)
            if n_free >= max_grasps:
                break
        g = np.concatenate(free_idx)[:max_grasps] if free_idx else np.zeros(0, dtype=np.int64)
        tally["collision-free"] = len(g)
        if len(g) == 0:
            return GraspSet()
        R, centers, width, score = R[g], centers[g], width[g], score[g]
        poses = stack_poses(R, centers)
        return GraspSet(poses, width, score, contacts[g])

    @staticmethod
    def _foreign_share(scene: Scene, P: np.ndarray, R: np.ndarray, centers: np.ndarray, width: np.ndarray,
                       part_full: np.ndarray | None = None,
                       first_touch_m: float = FIRST_TOUCH_M) -> tuple[np.ndarray, np.ndarray]:
        """The share of what each candidate's pads would touch that is not the part, (A,) in [0, 1]; and whether a
        pad would touch something else first (A,) bool: a foreign point in its footprint more than ``first_touch_m``
        beyond the part's extreme toward it, where not the part is farther than FIRST_GAP_M from every voxel of the
        part (``part_full``; default ``P``).

        The pads touch what lies in the closing region next to them: from each pad inward to CONTACT_BAND_M
        past the part's extreme there. Observed scene points (4 mm cloud) farther than FOREIGN_GAP_M from
        every part point and from the support plane are foreign (the body under a mug's 1 cm rim when the
        pads reach deep, bristles beside a brush's handle); the share is foreign / (foreign + part) points.
        """
        from scipy.spatial import cKDTree

        lo, hi = P.min(0) - gripper.REACH_M, P.max(0) + gripper.REACH_M
        S = scene.points[np.all((scene.points >= lo) & (scene.points <= hi), axis=1)]
        S = S[(S @ scene.up + scene.plane_d) > FOREIGN_GAP_M]
        if len(S):
            d, _ = cKDTree(P).query(S, k=1, distance_upper_bound=FOREIGN_GAP_M)
            other = np.zeros(len(S), dtype=bool)  # not the part, for the first-touch check (none where it is off)
            if np.isfinite(first_touch_m):
                full = P if part_full is None else part_full
                other = ~np.isfinite(cKDTree(full).query(S, k=1, distance_upper_bound=FIRST_GAP_M)[0])
            keep = ~np.isfinite(d) | other
            S, is_foreign, other = S[keep], ~np.isfinite(d[keep]), other[keep]
        if len(S) == 0:
            return np.zeros(len(R)), np.zeros(len(R), dtype=bool)
        R32, half = R.astype(np.float32), (width / 2)[:, None]
        off = np.einsum("ai,aij->aj", centers.astype(np.float32), R32)

        def local(Q):
            Q32 = Q.astype(np.float32).T
            x, y, z = (R32[:, :, j] @ Q32 - off[:, j:j + 1] for j in range(3))
            return y, (np.abs(x) <= gripper.FINGER_HALF_X) & (np.abs(y) <= half) & \
                (z >= gripper.FINGER_Z[0]) & (z <= gripper.FINGER_Z[1])

        yp, inp = local(P)
        y_lo = np.where(inp, yp, np.inf).min(1)[:, None]
        y_hi = np.where(inp, yp, -np.inf).max(1)[:, None]

        def touched(y, inside):
            return (inside & ((y <= y_lo + CONTACT_BAND_M) | (y >= y_hi - CONTACT_BAND_M))).sum(1)

        n_part = touched(yp, inp)
        ys, ins = local(S)
        n_foreign = touched(ys, ins & is_foreign[None])
        ins &= other[None]
        first = (np.where(ins, ys, np.inf).min(1) < y_lo[:, 0] - first_touch_m) | \
            (np.where(ins, ys, -np.inf).max(1) > y_hi[:, 0] + first_touch_m)
        return n_foreign / np.maximum(n_foreign + n_part, 1), first

    @staticmethod
    def _edge_alignment(x: np.ndarray, y: np.ndarray, inrun: np.ndarray) -> np.ndarray:
        """How square each pad meets the part's outline: cos of the angle between the closing axis and the
        outline's normal at the (-y, +y) contacts, (A, 2).

        Per contact, the part's extreme along the closing axis (y) is taken in two bands across the finger
        width (x < -EDGE_BAND_M and x > EDGE_BAND_M, TCP frame); the outline's slope is their difference over
        their distance. A band the part does not reach means its outline crosses the pad (a bar closed on
        along its diagonal touches a pad with one corner): 0. Exact side normals are not observable from
        one view; this is the silhouette's, within the 4 mm voxel resolution.
        """
        bands = (inrun & (x < -EDGE_BAND_M), inrun & (x > EDGE_BAND_M))
        n0, n1 = bands[0].sum(1), bands[1].sum(1)
        covered = (n0 >= 2) & (n1 >= 2)
        dx = np.where(bands[1], x, 0).sum(1) / np.maximum(n1, 1) - np.where(bands[0], x, 0).sum(1) / np.maximum(n0, 1)
        out = np.zeros((len(y), 2))
        for k, sign in enumerate((-1.0, 1.0)):
            e0, e1 = (np.where(b, sign * y, -1.0).max(1) for b in bands)  # sign * y >= -HALF_SPAN_M > -1 in a band
            slope = np.where(covered, (e1 - e0) / np.maximum(dx, EDGE_BAND_M), np.inf)
            out[:, k] = 1.0 / np.sqrt(1.0 + slope.astype(np.float64) ** 2)
        return out

    @staticmethod
    def _collision_free(scene: Scene, R: np.ndarray, centers: np.ndarray, width: np.ndarray) -> np.ndarray:
        """Coarse check against the 8 mm scene cloud (the stage re-checks the winners at 4 mm)."""
        mid = centers.mean(axis=0)
        spread = float(np.linalg.norm(centers - mid, axis=1).max())
        S = scene.coarse_points[scene.coarse_tree.query_ball_point(mid, r=spread + gripper.REACH_M + 0.01)]
        S32, R32 = S.astype(np.float32).T, R.astype(np.float32)
        off = np.einsum("ai,aij->aj", centers.astype(np.float32), R32)
        x, y, z = (R32[:, :, j] @ S32 - off[:, j:j + 1] for j in range(3))  # (A, |S|) each, one GEMM
        hits = gripper.collision_counts_xyz(x, y, z, width.astype(np.float32), margin=0.002)
        return (hits == 0) & in_free_space(scene, stack_poses(R, centers), width)
