"""The shipped object library: URDF files whose robot name is the object and whose links are its parts.

Regenerate with ``python scripts/make_objects.py``; add your own files and pass ``--objects DIR``.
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


def load_library(directory: str | pathlib.Path | None = None) -> list[ObjectSpec]:
    d = pathlib.Path(directory) if directory else LIBRARY_DIR
    specs = [read_object(p) for p in sorted(d.glob("*.urdf"))]
    if not specs:
        raise FileNotFoundError(f"no object URDF files in {d}")
    return specs
