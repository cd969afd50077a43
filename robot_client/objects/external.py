"""Objects from outside: URDF files as they are, and meshes with a small part-label file beside them.

``--objects DIR`` takes, in any mix:

- ``*.urdf``: the robot name is the object ("red kettle"), link names are its parts; its frame may be
  anywhere (objects are placed by their lowest point).
- ``NAME.parts.json`` beside mesh files (OBJ, STL, PLY, GLB: whatever trimesh reads), either one mesh
  per part or one mesh with a label per face::

      {"name": "red kettle",                       # the object, as a prompt names it (required)
       "parts": {"body": "kettle_body.obj",        # part name -> its mesh file (the first is the base), or
                 "handle": "kettle_handle.stl"},
       "mesh": "kettle.obj", "face_labels": "kettle.labels.txt",  # one mesh, one part name per face (a line
       "part_names": ["body", "handle"],           #   each, in face order) from the declared part names
       "units": "mm",                              # m (default), cm or mm
       "up": "z",                                  # the mesh's up axis: z (default) or y (glTF's)
       "material": "ceramic",                      # MATERIALS name, or {"part": name, ...}; default plastic
       "mass_kg": 0.9,                             # optional: scales the material's density to this total
       "friction": 0.5,                            # optional: lateral friction of every part
       "colours": {"body": [0.8, 0.1, 0.1]}}       # optional RGB per part, 0-1

  Each part mesh is decomposed into convex pieces by CoACD (cached) and written, with its URDF, into
  the cache (``$ANYPART_CACHE/imported``, default ``~/.cache/anypart/imported``).

:func:`validate_object` checks every object before any trial: it has parts, every part name is a
word a prompt can say, every part can be spanned by the Panda hand somewhere (one of its convex
pieces is at most the hand's opening wide in some direction) and the object rests on the table in at
least one orientation (:func:`anypart.robot.objects.rest.rest_poses`). Each failure is an
:class:`ObjectFileError` naming the file and what is wrong.
"""
from __future__ import annotations

import hashlib
import json
import os
import pathlib
import re
import xml.etree.ElementTree as ET

import numpy as np

from anypart.hand import MAX_OPENING_M

UNITS = {"m": 1.0, "cm": 0.01, "mm": 0.001}
PART_NAME = re.compile(r"^[a-z][a-z ]*[a-z]$|^[a-z]$")  # words: what a prompt can name
CACHE_DIR = pathlib.Path(os.environ.get("ANYPART_CACHE", pathlib.Path.home() / ".cache" / "anypart")) / "imported"
DEFAULT_COLOURS = ((0.75, 0.75, 0.78), (0.15, 0.3, 0.85), (0.9, 0.8, 0.1), (0.8, 0.15, 0.15))


class ObjectFileError(ValueError):
    """An object file that cannot be used: no parts, an unknown part name, a part no hand can span, ..."""


def part_word(link_name: str) -> str:
    """A URDF link name as the part word a prompt says ("spout_tip" -> "spout tip")."""
    return link_name.replace("_", " ").strip().lower()


# ------------------------------------------------------------------------------------------ meshes
def _load_mesh(path: pathlib.Path, scale: float, up: str):
    import trimesh

    if not path.exists():
        raise ObjectFileError(f"{path}: mesh file not found")
    m = trimesh.load(str(path), force="mesh")
    if not hasattr(m, "faces") or len(m.faces) == 0:
        raise ObjectFileError(f"{path}: no triangles in the mesh")
    v = np.asarray(m.vertices, float) * scale
    if up == "y":
        v = v @ np.array([[1.0, 0, 0], [0, 0, 1.0], [0, -1.0, 0]]).T  # y up -> z up
    return v, np.asarray(m.faces, np.int64)


def import_mesh_object(label_file: str | pathlib.Path, cache_dir: pathlib.Path | None = None) -> str:
    """Convert a ``.parts.json`` object into a URDF (one link per part, CoACD collision); returns its path."""
    from anypart.robot.objects.families import write_urdf
    from anypart.robot.objects.parts import MATERIALS
    from anypart.robot.objects.shapes import MeshGeom, convex_decomposition

    label_file = pathlib.Path(label_file)
    try:
        cfg = json.loads(label_file.read_text())
    except (OSError, json.JSONDecodeError) as e:
        raise ObjectFileError(f"{label_file}: not a readable JSON part-label file: {e}") from e
    name = cfg.get("name")
    if not isinstance(name, str) or not name.strip():
        raise ObjectFileError(f"{label_file}: 'name' (the object, as a prompt names it) is required")
    if cfg.get("units", "m") not in UNITS:
        raise ObjectFileError(f"{label_file}: units must be one of {sorted(UNITS)}, got {cfg.get('units')!r}")
    if cfg.get("up", "z") not in ("z", "y"):
        raise ObjectFileError(f"{label_file}: up must be z or y, got {cfg.get('up')!r}")
    scale, up, root = UNITS[cfg.get("units", "m")], cfg.get("up", "z"), label_file.parent
    meshes: dict[str, tuple[np.ndarray, np.ndarray]] = {}
    if "parts" in cfg:
        if not isinstance(cfg["parts"], dict) or not cfg["parts"]:
            raise ObjectFileError(f"{label_file}: 'parts' must map part names to mesh files, and name at least one")
        for part, f in cfg["parts"].items():
            meshes[part] = _load_mesh(root / str(f), scale, up)
    elif "mesh" in cfg and "face_labels" in cfg:
        declared = cfg.get("part_names")
        if not isinstance(declared, list) or not declared:
            raise ObjectFileError(f"{label_file}: 'part_names' must list the part names the face labels use")
        v, f = _load_mesh(root / str(cfg["mesh"]), scale, up)
        labels = [ln.strip() for ln in (root / str(cfg["face_labels"])).read_text().splitlines() if ln.strip()]
        if len(labels) != len(f):
            raise ObjectFileError(f"{label_file}: {len(labels)} face labels for {len(f)} faces")
        unknown = sorted(set(labels) - set(declared))
        if unknown:
            raise ObjectFileError(f"{label_file}: unknown part names {unknown} in the face labels "
                                  f"(declared: {declared})")
        lab = np.asarray(labels)
        for part in declared:
            sel = f[lab == part]
            if len(sel) == 0:
                raise ObjectFileError(f"{label_file}: part {part!r} labels no face")
            used = np.unique(sel)
            remap = np.full(len(v), -1)
            remap[used] = np.arange(len(used))
            meshes[part] = (v[used], remap[sel])
    else:
        raise ObjectFileError(f"{label_file}: no parts: give 'parts' (a mesh per part) or 'mesh' + 'face_labels'")
    for part in meshes:
        if not PART_NAME.match(part):
            raise ObjectFileError(f"{label_file}: part name {part!r} is not a word a prompt can name "
                                  f"(lower-case letters and spaces)")
    mat = cfg.get("material", "plastic")
    mats = mat if isinstance(mat, dict) else {p: mat for p in meshes}
    unknown_m = sorted({m for m in mats.values() if m not in MATERIALS})
    if unknown_m:
        raise ObjectFileError(f"{label_file}: unknown materials {unknown_m}; known: {sorted(MATERIALS)}")
    # a stable cache key: the label file and every mesh's content
    h = hashlib.sha256(label_file.read_bytes())
    for part, (v, f) in meshes.items():
        h.update(part.encode() + v.tobytes() + f.tobytes())
    out = pathlib.Path(cache_dir or CACHE_DIR) / h.hexdigest()[:20]
    urdf_path = out / f"{label_file.name.removesuffix('.parts.json').replace(' ', '_')}.urdf"
    if urdf_path.exists():
        return str(urdf_path)
    parts, densities = [], {}
    colours = cfg.get("colours", {})
    for k, (part, (v, f)) in enumerate(meshes.items()):
        hulls = convex_decomposition(v, f)
        geom = MeshGeom(v, f, hulls, True)
        m = MATERIALS[mats.get(part, "plastic")]
        friction = float(cfg.get("friction", sum(m.friction) / 2))
        densities[part] = (sum(m.density_kg_m3) / 2, friction)
        rgb = tuple(colours.get(part, DEFAULT_COLOURS[k % len(DEFAULT_COLOURS)]))
        parts.append((part, [("mesh", geom, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))], rgb))
    if "mass_kg" in cfg:
        vol = {p: sum(g[1].volume_m3 for g in geoms) for p, geoms, _ in parts}
        nominal = sum(vol[p] * densities[p][0] for p in vol)
        k = float(cfg["mass_kg"]) / max(nominal, 1e-9)
        densities = {p: (d * k, fr) for p, (d, fr) in densities.items()}
    write_urdf(urdf_path, name.strip(), parts, densities)
    return str(urdf_path)


# ------------------------------------------------------------------------------------------ validation
def _min_width(points: np.ndarray) -> float:
    """The minimum width of a point set's convex hull (over its face normals), m."""
    from scipy.spatial import ConvexHull, QhullError

    pts = np.asarray(points, float)
    if len(pts) < 4:
        return 0.0
    try:
        hull = ConvexHull(pts)
    except QhullError:
        return 0.0  # flat: no width across it
    proj = pts[hull.vertices] @ hull.equations[:, :3].T
    return float((proj.max(axis=0) - proj.min(axis=0)).min())


def collision_pieces(urdf_path: str | pathlib.Path) -> dict[str, list[np.ndarray]]:
    """Each link's convex collision pieces as point sets in the link's frame (boxes, cylinders, spheres, meshes)."""
    import trimesh

    from anypart.robot.objects.families import geom_points, rpy_matrix
    from anypart.robot.objects.shapes import read_obj_groups

    urdf_path = pathlib.Path(urdf_path)
    root = ET.parse(urdf_path).getroot()
    out: dict[str, list[np.ndarray]] = {}
    for link in root.findall("link"):
        pieces = []
        for col in link.findall("collision"):
            o = col.find("origin")
            xyz = np.array([float(x) for x in (o.get("xyz", "0 0 0") if o is not None else "0 0 0").split()])
            rpy = [float(x) for x in (o.get("rpy", "0 0 0") if o is not None else "0 0 0").split()]
            g = col.find("geometry")
            if g is None or len(g) == 0:
                continue
            shape = g[0]
            if shape.tag == "box":
                pieces.append(geom_points(("box", [float(x) for x in shape.get("size").split()], xyz, rpy)))
                continue
            if shape.tag in ("cylinder", "sphere"):  # a sphere as its bounding cylinder
                r = float(shape.get("radius"))
                pieces.append(geom_points(("cylinder", (r, float(shape.get("length", 2 * r))), xyz, rpy), sides=24))
                continue
            if shape.tag == "mesh":
                f = urdf_path.parent / shape.get("filename")
                scale = np.array([float(x) for x in shape.get("scale", "1 1 1").split()])
                if f.suffix.lower() == ".obj":
                    local = [grp * scale for grp in read_obj_groups(f)]
                else:
                    local = [np.asarray(trimesh.load(str(f), force="mesh").vertices) * scale]
            else:
                continue
            pieces += [pts @ rpy_matrix(rpy).T + xyz for pts in local]
        out[link.get("name")] = pieces
    return out


def validate_object(spec, check_rest: bool = True) -> None:
    """Every check an object file must pass before a trial (module docstring); ObjectFileError naming it."""
    from anypart.robot.objects.rest import rest_poses
    from anypart.robot.sim import ObjectRestError

    if not spec.parts:
        raise ObjectFileError(f"{spec.path}: {spec.name!r} has no parts")
    bad = [p for p in spec.parts if not PART_NAME.match(part_word(p))]
    if bad:
        raise ObjectFileError(f"{spec.path}: part names {bad} are not words a prompt can name")
    pieces = collision_pieces(spec.path)
    for part in spec.parts:
        widths = [_min_width(pts) for pts in pieces.get(part, [])]
        if not widths:
            raise ObjectFileError(f"{spec.path}: part {part!r} of {spec.name!r} has no collision geometry")
        if min(widths) > MAX_OPENING_M:
            raise ObjectFileError(f"{spec.path}: part {part!r} of {spec.name!r} cannot be spanned by the Panda hand: "
                                  f"its narrowest piece is {1000 * min(widths):.0f} mm wide, the hand opens "
                                  f"{1000 * MAX_OPENING_M:.0f} mm")
    if check_rest:
        try:
            rest_poses(spec)
        except ObjectRestError as e:
            raise ObjectFileError(str(e)) from e
