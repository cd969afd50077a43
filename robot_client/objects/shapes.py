"""Meshes for object parts where boxes and cylinders are a poor likeness: revolved profiles and swept tubes.

Every builder returns a :class:`MeshGeom`: the visual surface (a closed triangle mesh, metres, with
cylindrical texture coordinates) and its collision shape as a list of convex pieces built with it (each
wall segment of a revolved shell between two profile points and two of its sections is convex; so is
each segment of a tube between two of its rings; wall pieces may overlap the bottom disc), so collision
lies on the visual surface, to the sagitta of one section (under 1 mm for the sizes used here).
Meshes from outside (``--objects DIR``) have no such structure and are decomposed with CoACD
(:func:`convex_decomposition`).

The files pybullet reads: one OBJ per visual (``v``, ``vt``, ``f``) and one OBJ per collision whose
``o`` groups are the convex pieces (pybullet builds a compound of convex hulls from them).
"""
from __future__ import annotations

import hashlib
import math
import os
import pathlib
from dataclasses import dataclass

import numpy as np


@dataclass
class MeshGeom:
    vertices: np.ndarray  # (V, 3) visual surface, part frame, m
    faces: np.ndarray  # (F, 3) int, outward normals (counter-clockwise)
    hulls: list  # [(P, 3) points]: convex collision pieces, part frame, m
    solid: bool = True  # a closed solid (its volume is its material's); False: thin sheet given by ``hulls``

    @property
    def volume_m3(self) -> float:
        """Volume of the collision pieces (what the material fills), m^3."""
        from scipy.spatial import ConvexHull

        return float(sum(ConvexHull(h).volume for h in self.hulls))

    @property
    def centroid_m(self) -> np.ndarray:
        from scipy.spatial import ConvexHull

        vols, cents = [], []
        for h in self.hulls:
            hull = ConvexHull(h)
            vols.append(hull.volume)
            cents.append(h[hull.vertices].mean(axis=0))  # close enough for the small pieces used here
        w = np.asarray(vols)
        return (np.asarray(cents) * w[:, None]).sum(axis=0) / max(w.sum(), 1e-12)

    def transformed(self, R: np.ndarray | None = None, t=(0.0, 0.0, 0.0)) -> "MeshGeom":
        R = np.eye(3) if R is None else np.asarray(R, float)
        t = np.asarray(t, float)
        return MeshGeom(self.vertices @ R.T + t, self.faces.copy(), [h @ R.T + t for h in self.hulls], self.solid)


def _hull_faces(points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The convex hull's vertices and outward triangles."""
    from scipy.spatial import ConvexHull

    hull = ConvexHull(points)
    idx = hull.vertices
    remap = {int(v): k for k, v in enumerate(idx)}
    faces = []
    for simplex, eq in zip(hull.simplices, hull.equations):
        a, b, d = (points[i] for i in simplex)
        f = [remap[int(i)] for i in simplex]
        if np.dot(np.cross(b - a, d - a), eq[:3]) < 0:
            f = [f[0], f[2], f[1]]
        faces.append(f)
    return points[idx], np.asarray(faces, np.int64)


# ------------------------------------------------------------------------------------------ builders
def _ring_points(center, radius: float, u: np.ndarray, v: np.ndarray, n: int) -> np.ndarray:
    a = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
    return center + radius * (np.cos(a)[:, None] * u + np.sin(a)[:, None] * v)


def revolve(profile, sections: int = 32, wall_m: float | None = None, bottom_m: float | None = None) -> MeshGeom:
    """A body of revolution about z from its outer profile [(r, z)] (z increasing, r > 0, m).

    Without ``wall_m`` a solid (a frustum per profile segment); with it a thin-walled open vessel: the
    wall ``wall_m`` thick inside the profile and a bottom ``bottom_m`` thick (default: the wall).
    """
    prof = np.asarray(profile, float)
    if prof.ndim != 2 or prof.shape[1] != 2 or len(prof) < 2 or (prof[:, 0] <= 0).any() or (np.diff(prof[:, 1]) <= 0).any():
        raise ValueError("a profile is at least two (r, z) points with r > 0 and z increasing")
    n = sections
    ang = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
    cs, sn = np.cos(ang), np.sin(ang)
    if wall_m is None:
        loop = [(0.0, prof[0, 1])] + [tuple(p) for p in prof] + [(0.0, prof[-1, 1])]
        hulls = []
        for (r0, z0), (r1, z1) in zip(prof[:-1], prof[1:]):
            hulls.append(np.concatenate([np.c_[r0 * cs, r0 * sn, np.full(n, z0)], np.c_[r1 * cs, r1 * sn, np.full(n, z1)]]))
        solid = True
    else:
        bottom = wall_m if bottom_m is None else bottom_m
        inner = [(max(r - wall_m, 0.002), max(z, prof[0, 1] + bottom)) for r, z in prof]
        inner = [p for k, p in enumerate(inner) if k == 0 or p[1] > inner[k - 1][1]]
        loop = [(0.0, prof[0, 1])] + [tuple(p) for p in prof] + inner[::-1] + [(0.0, inner[0][1])]
        hulls = []
        # the bottom: one convex disc
        r_b = prof[0, 0]
        hulls.append(np.concatenate([np.c_[r_b * cs, r_b * sn, np.full(n, prof[0, 1])],
                                     np.c_[inner[0][0] * cs, inner[0][0] * sn, np.full(n, inner[0][1])]]))
        # the wall: one convex piece per profile segment and section
        outer = [tuple(p) for p in prof]
        for k in range(len(outer) - 1):
            (ro0, zo0), (ro1, zo1) = outer[k], outer[k + 1]
            ri0, ri1 = max(ro0 - wall_m, 0.002), max(ro1 - wall_m, 0.002)
            zi0 = max(zo0, prof[0, 1] + bottom)
            zi1 = max(zo1, zi0 + 1e-4)
            for j in range(n):
                a0, a1 = ang[j], ang[j] + 2 * np.pi / n
                pts = []
                for r, z in ((ro0, zo0), (ro1, zo1), (ri0, zi0), (ri1, zi1)):
                    for a in (a0, a1):
                        pts.append((r * math.cos(a), r * math.sin(a), z))
                hulls.append(np.asarray(pts))
        solid = False
    verts, faces = _revolve_loop(loop, n)
    return MeshGeom(verts, faces, hulls, solid)


def _revolve_loop(loop, n: int) -> tuple[np.ndarray, np.ndarray]:
    """Revolve a closed (r, z) loop that starts and ends on the axis into a closed triangle mesh."""
    ang = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
    verts = [(0.0, 0.0, loop[0][1])]
    rows = []
    for r, z in loop[1:-1]:
        rows.append(len(verts))
        verts += [(r * math.cos(a), r * math.sin(a), z) for a in ang]
    verts.append((0.0, 0.0, loop[-1][1]))
    top = len(verts) - 1
    faces = []
    for j in range(n):  # fan at the start (bottom, facing down)
        faces.append((0, rows[0] + (j + 1) % n, rows[0] + j))
    for r0, r1 in zip(rows[:-1], rows[1:]):
        for j in range(n):
            a, b = r0 + j, r0 + (j + 1) % n
            c, d = r1 + j, r1 + (j + 1) % n
            faces += [(a, b, d), (a, d, c)]
    for j in range(n):
        faces.append((top, rows[-1] + j, rows[-1] + (j + 1) % n))
    return np.asarray(verts, float), np.asarray(faces, np.int64)


def tube(path, radius, sides: int = 10) -> MeshGeom:
    """A solid tube swept along ``path`` (N x 3 points, m) with a circular section of ``radius`` (m, or N radii)."""
    path = np.asarray(path, float)
    radii = np.broadcast_to(np.asarray(radius, float), (len(path),))
    if len(path) < 2 or (radii <= 0).any():
        raise ValueError("a tube needs at least two path points and positive radii")
    tang = np.gradient(path, axis=0)
    tang /= np.linalg.norm(tang, axis=1, keepdims=True)
    ref = np.array([0.0, 0.0, 1.0]) if abs(tang[0] @ [0, 0, 1]) < 0.9 else np.array([1.0, 0.0, 0.0])
    rings = []
    u = np.cross(tang[0], ref)
    u /= np.linalg.norm(u)
    for k, t in enumerate(tang):  # parallel transport of the section frame along the path
        u = u - (u @ t) * t
        u /= np.linalg.norm(u)
        v = np.cross(t, u)
        rings.append(_ring_points(path[k], radii[k], u, v, sides))
    verts = np.concatenate(rings + [path[:1], path[-1:]])
    faces = []
    for k in range(len(path) - 1):
        for j in range(sides):
            a, b = k * sides + j, k * sides + (j + 1) % sides
            c, d = a + sides, b + sides
            faces += [(a, b, d), (a, d, c)]
    s0, s1 = len(verts) - 2, len(verts) - 1
    last = (len(path) - 1) * sides
    for j in range(sides):
        faces.append((s0, (j + 1) % sides, j))
        faces.append((s1, last + j, last + (j + 1) % sides))
    faces = np.asarray(faces, np.int64)
    # orient outward: the first section's frame may be left-handed about the tangent
    if _signed_volume(verts, faces) < 0:
        faces = faces[:, ::-1]
    hulls = [np.concatenate([rings[k], rings[k + 1]]) for k in range(len(path) - 1)]
    return MeshGeom(verts, faces, hulls, True)


def _signed_volume(v: np.ndarray, f: np.ndarray) -> float:
    a, b, c = v[f[:, 0]], v[f[:, 1]], v[f[:, 2]]
    return float(np.einsum("ij,ij->i", a, np.cross(b, c)).sum() / 6.0)


def arc(center, radius: float, start_deg: float, end_deg: float, plane: str = "xz", n: int = 12) -> np.ndarray:
    """Points on a circular arc (for handle paths), in the xz or yz plane through ``center``, m."""
    a = np.radians(np.linspace(start_deg, end_deg, n))
    c = np.asarray(center, float)
    if plane == "xz":
        return c + radius * np.c_[np.cos(a), np.zeros_like(a), np.sin(a)]
    if plane == "yz":
        return c + radius * np.c_[np.zeros_like(a), np.cos(a), np.sin(a)]
    return c + radius * np.c_[np.cos(a), np.sin(a), np.zeros_like(a)]


# ------------------------------------------------------------------------------------------ files
def write_obj(path: str | pathlib.Path, vertices: np.ndarray, faces: np.ndarray, uv: bool = True) -> None:
    """A visual OBJ with cylindrical texture coordinates (u: angle about z, v: height)."""
    v = np.asarray(vertices, float)
    lines = [f"v {x:.6f} {y:.6f} {z:.6f}" for x, y, z in v]
    if uv:
        zmin, zmax = v[:, 2].min(), v[:, 2].max()
        us = (np.arctan2(v[:, 1], v[:, 0]) / (2 * np.pi) + 0.5) * 4.0
        vs = (v[:, 2] - zmin) / max(zmax - zmin, 1e-6)
        lines += [f"vt {a:.5f} {b:.5f}" for a, b in zip(us, vs)]
        lines += [f"f {a + 1}/{a + 1} {b + 1}/{b + 1} {c + 1}/{c + 1}" for a, b, c in faces]
    else:
        lines += [f"f {a + 1} {b + 1} {c + 1}" for a, b, c in faces]
    pathlib.Path(path).write_text("\n".join(lines) + "\n")


def write_collision_obj(path: str | pathlib.Path, hulls: list) -> None:
    """One OBJ whose ``o`` groups are the convex pieces (a compound of convex hulls in pybullet)."""
    lines, base = [], 1
    for k, h in enumerate(hulls):
        pts, faces = _hull_faces(np.asarray(h, float))
        lines.append(f"o hull{k}")
        lines += [f"v {x:.6f} {y:.6f} {z:.6f}" for x, y, z in pts]
        lines += [f"f {a + base} {b + base} {c + base}" for a, b, c in faces]
        base += len(pts)
    pathlib.Path(path).write_text("\n".join(lines) + "\n")


def read_obj_groups(path: str | pathlib.Path) -> list[np.ndarray]:
    """The vertices of each ``o`` / ``g`` group of an OBJ (one group: the whole file)."""
    groups: list[list] = [[]]
    for line in pathlib.Path(path).read_text().splitlines():
        if line.startswith(("o ", "g ")) and groups[-1]:
            groups.append([])
        elif line.startswith("v "):
            groups[-1].append([float(x) for x in line.split()[1:4]])
    return [np.asarray(g, float) for g in groups if g]


# ------------------------------------------------------------------------------------------ CoACD
CACHE_DIR = pathlib.Path(os.environ.get("ANYPART_CACHE", pathlib.Path.home() / ".cache" / "anypart")) / "coacd"


def convex_decomposition(vertices: np.ndarray, faces: np.ndarray, threshold: float = 0.05,
                         cache_dir: pathlib.Path | None = None) -> list[np.ndarray]:
    """Convex pieces of any closed mesh by CoACD (``threshold``: its concavity bound), cached by content."""
    v = np.ascontiguousarray(vertices, np.float64)
    f = np.ascontiguousarray(faces, np.int32)
    key = hashlib.sha256(v.tobytes() + f.tobytes() + repr(threshold).encode()).hexdigest()[:24]
    d = pathlib.Path(cache_dir or CACHE_DIR)
    hit = d / f"{key}.npz"
    if hit.exists():
        z = np.load(hit)
        return [z[k] for k in sorted(z.files, key=lambda s: int(s[1:]))]
    import coacd

    coacd.set_log_level("error")
    parts = coacd.run_coacd(coacd.Mesh(v, f), threshold=threshold)
    hulls = [np.asarray(pv, float) for pv, _ in parts]
    d.mkdir(parents=True, exist_ok=True)
    tmp = d / f"{key}.{os.getpid()}.tmp.npz"
    np.savez(tmp, **{f"h{k}": h for k, h in enumerate(hulls)})
    os.replace(tmp, hit)
    return hulls
