"""The shipped object library: URDF files whose robot name is the object and whose links are its parts.

Regenerate with ``python scripts/make_objects.py``; add your own files (URDFs, or meshes with a
``.parts.json`` beside them: ``anypart.robot.objects.external``) and pass ``--objects DIR``.
"""
from __future__ import annotations

import pathlib
import xml.etree.ElementTree as ET
from dataclasses import dataclass

LIBRARY_DIR = pathlib.Path(__file__).resolve().parent


@dataclass(frozen=True)
class ObjectSpec:
    name: str  # "blue mug"
    parts: tuple[str, ...]  # link names, base link first
    path: str

    @property
    def category(self) -> str:
        return self.name.split()[-1]

    @property
    def type(self) -> str:
        """The object's type: its library family ("red milk jug" -> "milk jug"), else its name without a
        leading palette colour word."""
        from anypart.robot.objects.families import PALETTE, family_of

        f = family_of(self.name)
        if f is not None:
            return f.type
        first, _, rest = self.name.partition(" ")
        return rest if first in PALETTE and rest else self.name

    @property
    def group(self) -> str:
        """"trained" or "held-out" (``anypart.robot.objects.split``)."""
        from anypart.robot.objects.split import group_of

        return group_of(self.type)


def read_object(path: str | pathlib.Path) -> ObjectSpec:
    root = ET.parse(path).getroot()
    links = tuple(l.get("name") for l in root.findall("link"))
    if not root.get("name") or not links:
        raise ValueError(f"{path}: an object URDF needs a robot name and at least one link")
    return ObjectSpec(root.get("name"), links, str(path))


def load_library(directory: str | pathlib.Path | None = None, validate: bool = False) -> list[ObjectSpec]:
    """Every object in a folder (default: the shipped library): its URDFs and its ``*.parts.json`` meshes
    (converted once, cached). ``validate``: each must pass :func:`external.validate_object` (parts a prompt
    can name, a hand can span, resting on the table), else :class:`external.ObjectFileError` naming it."""
    d = pathlib.Path(directory) if directory else LIBRARY_DIR
    if not d.is_dir():
        raise FileNotFoundError(f"{d} is not a folder of object files")
    specs = [read_object(p) for p in sorted(d.glob("*.urdf"))]
    labelled = sorted(d.glob("*.parts.json"))
    if labelled:
        from anypart.robot.objects.external import import_mesh_object

        specs += [read_object(import_mesh_object(p)) for p in labelled]
    if not specs:
        raise FileNotFoundError(f"no object files in {d} (URDFs, or meshes with a .parts.json beside them)")
    names = [s.name for s in specs]
    dup = sorted({n for n in names if names.count(n) > 1})
    if dup:
        raise ValueError(f"{d}: object names must be unique (they are prompts): {dup} more than once")
    if validate:
        from anypart.robot.objects.external import validate_object

        for s in specs:
            validate_object(s)
    return specs
