"""Resting orientations of any object file, found by physics and checked before any trial.

An object rests on the table in a few stable orientations (a mug upright or on its side, a bottle
standing or lying). :func:`rest_poses` finds them for any URDF, whatever its frame: the object is
dropped onto the table from ``drops`` fixed random orientations in a robot-less world, each settled
orientation is reduced to the object's up direction (world z in the object's frame), directions
within ``CLUSTER_DEG`` are one pose, and a pose that at least ``MIN_SHARE`` of the drops reached is
kept if the object, placed in it by its lowest point at each of ``CHECK_YAWS_RAD``, stays put for
``SETTLE_STEPS`` (:meth:`SimWorld.settle_objects`; trials settle as long).
The file's own orientation (its frame's z up) comes first when it rests. An object with no resting
orientation is an :class:`~anypart.robot.sim.ObjectRestError` naming it.

Results (and an object's failure to rest) are cached on disk by the content of the URDF, every file it
names and every constant of the search and the rest check.
"""
from __future__ import annotations

import hashlib
import json
import os
import pathlib
from dataclasses import asdict, dataclass

import numpy as np

DROPS = 16  # drop orientations per object
CLUSTER_DEG = 15.0  # up directions closer than this are one resting pose
MIN_SHARE = 0.12  # a pose reached by fewer of the drops is not kept
SETTLE_STEPS = 480  # 2 s at 240 Hz
CACHE_VERSION = 5
CHECK_YAWS_RAD = (0.0, 2.1, 4.2)  # a kept pose must rest at each of these yaws
CACHE_DIR = pathlib.Path(os.environ.get("ANYPART_CACHE", pathlib.Path.home() / ".cache" / "anypart")) / "rest"


@dataclass(frozen=True)
class RestPose:
    quat_xyzw: tuple[float, float, float, float]  # turns the object's frame into this resting orientation
    share: float  # of the drops that ended in it (1.0 for the file's own orientation when nothing else)
    up_in_object: tuple[float, float, float]  # world up, in the object's frame
    footprint_m: float = 0.0  # radius of the circle around the object's footprint in this pose, m ...
    footprint_center_m: tuple[float, float] = (0.0, 0.0)  # ... centred here from where it is placed (at yaw 0), m


def _align(u: np.ndarray) -> np.ndarray:
    """The shortest rotation taking unit vector u (object frame) to world +z."""
    from scipy.spatial.transform import Rotation

    z = np.array([0.0, 0.0, 1.0])
    axis = np.cross(u, z)
    s, c = np.linalg.norm(axis), float(u @ z)
    if s < 1e-9:
        return np.eye(3) if c > 0 else Rotation.from_rotvec([np.pi, 0, 0]).as_matrix()
    return Rotation.from_rotvec(axis / s * np.arctan2(s, c)).as_matrix()


def _footprint(world, body: int, xy) -> tuple[float, tuple[float, float]]:
    """The circle around the posed body's horizontal bounds: (radius, centre relative to ``xy``), m."""
    p = world.p
    los, his = [], []
    for link in range(-1, p.getNumJoints(body, physicsClientId=world.cid)):
        lo, hi = p.getAABB(body, link, physicsClientId=world.cid)
        los.append(lo[:2])
        his.append(hi[:2])
    lo, hi = np.min(los, axis=0), np.max(his, axis=0)
    c = (lo + hi) / 2
    return round(float(np.linalg.norm(hi - lo) / 2), 4), (round(float(c[0] - xy[0]), 4), round(float(c[1] - xy[1]), 4))


def _file_key(path: str) -> str:
    """The URDF, every file it names, and every constant the search and the rest check use."""
    import xml.etree.ElementTree as ET

    from anypart.robot import sim

    consts = (CACHE_VERSION, DROPS, CLUSTER_DEG, MIN_SHARE, SETTLE_STEPS, CHECK_YAWS_RAD, sim.REST_CLEARANCE_M,
              sim.REST_MAX_TILT_DEG, sim.REST_MAX_SHIFT_M, sim.REST_WINDOW_STEPS, sim.REST_MAX_DRIFT_M,
              sim.REST_MAX_TURN_DEG, sim.TABLE_SPINNING_FRICTION_M, sim.TABLE_ROLLING_FRICTION_M, sim.FRICTION)
    h = hashlib.sha256(repr(consts).encode())
    p = pathlib.Path(path)
    h.update(p.read_bytes())
    try:
        names = sorted({e.get("filename") for e in ET.parse(p).getroot().iter() if e.get("filename")})
    except ET.ParseError:
        names = []
    for n in names:  # meshes and textures, wherever they lie
        f = (p.parent / n)
        if f.is_file():
            h.update(n.encode() + f.read_bytes())
    return h.hexdigest()[:24]


def rest_poses(spec, cache: bool = True) -> list[RestPose]:
    """The resting orientations of an object (an ``ObjectSpec``), most likely first; the file's own first."""
    from anypart.robot.sim import ObjectRestError

    key = _file_key(spec.path)
    hit = CACHE_DIR / f"{key}.json"
    if cache and hit.exists():
        got = json.loads(hit.read_text())
        if isinstance(got, dict):  # an object that rests in no orientation: the same error, not the search again
            raise ObjectRestError(got["error"])
        return [RestPose(tuple(r["quat_xyzw"]), r["share"], tuple(r["up_in_object"]), r["footprint_m"],
                         tuple(r["footprint_center_m"])) for r in got]
    try:
        poses = _find(spec)
        out = [asdict(r) for r in poses]
    except ObjectRestError as e:
        poses, out = e, {"error": str(e)}
    if cache:
        CACHE_DIR.mkdir(parents=True, exist_ok=True)
        tmp = CACHE_DIR / f"{key}.{os.getpid()}.tmp"
        tmp.write_text(json.dumps(out))
        os.replace(tmp, hit)
    if isinstance(poses, ObjectRestError):
        raise poses
    return poses


def _find(spec) -> list[RestPose]:
    from scipy.spatial.transform import Rotation

    from anypart.robot.sim import ObjectRestError, SimWorld

    world = SimWorld(robot=False)
    p = world.p
    try:
        ups = []
        for R0 in Rotation.random(DROPS, random_state=7).as_matrix():
            obj = world.add_object(spec, (0.45, 0.0), 0.0, tuple(Rotation.from_matrix(R0).as_quat()))
            # a drop: from 5 cm up, so it turns onto a face it would reach
            pos, orn = p.getBasePositionAndOrientation(obj.body, physicsClientId=world.cid)
            p.resetBasePositionAndOrientation(obj.body, [pos[0], pos[1], pos[2] + 0.05], orn, physicsClientId=world.cid)
            world.settle(SETTLE_STEPS)
            R = world.base_frame(obj)[:3, :3]
            if world.lowest_point(obj.body) > -0.01:
                ups.append(R.T @ np.array([0.0, 0.0, 1.0]))
            p.removeBody(obj.body, physicsClientId=world.cid)
            world.objects.clear()
        clusters: list[list[np.ndarray]] = []
        cos_lim = np.cos(np.radians(CLUSTER_DEG))
        for u in ups:
            for c in clusters:
                if float(np.mean(c, axis=0) @ u) / np.linalg.norm(np.mean(c, axis=0)) > cos_lim:
                    c.append(u)
                    break
            else:
                clusters.append([u])
        candidates = [(np.array([0.0, 0.0, 1.0]), None)]  # the file's own orientation first
        for c in sorted(clusters, key=len, reverse=True):
            if len(c) / DROPS >= MIN_SHARE:
                m = np.mean(c, axis=0)
                candidates.append((m / np.linalg.norm(m), len(c) / DROPS))
        kept: list[RestPose] = []
        for u, share in candidates:
            if any(float(np.asarray(k.up_in_object) @ u) > cos_lim for k in kept):
                continue
            R = _align(u)
            ok, circle = True, (0.0, (0.0, 0.0))
            for yaw in CHECK_YAWS_RAD:
                obj = world.add_object(spec, (0.45, 0.0), yaw, tuple(Rotation.from_matrix(R).as_quat()))
                try:
                    world.settle_objects(SETTLE_STEPS, [obj])
                    if yaw == 0.0:
                        circle = _footprint(world, obj.body, (0.45, 0.0))
                except ObjectRestError:
                    ok = False
                p.removeBody(obj.body, physicsClientId=world.cid)
                world.objects.clear()
                if not ok:
                    break
            if ok:
                if share is None:  # the file's orientation: its share is that of the drops that found it
                    share = sum(1 for c in clusters for v in c if float(v @ u) > cos_lim) / max(DROPS, 1)
                kept.append(RestPose(tuple(float(v) for v in Rotation.from_matrix(R).as_quat()), float(share),
                                     tuple(float(v) for v in u), circle[0], circle[1]))
        if not kept:
            raise ObjectRestError(f"{spec.name!r} ({spec.path}) rests in no orientation: it rolls, falls over or "
                                  f"leaves the table from every one of {DROPS} drops")
        return kept
    finally:
        world.close()
