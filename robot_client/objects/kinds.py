"""Object kinds by type string: a family of the world (``families``) or a composite (``composites``, training only).

The one place that dispatches on the two, above both (``composites`` builds on ``families``' writer and palette;
``families`` knows nothing of composites), so callers that take either ask here.
"""
from __future__ import annotations

import numpy as np

from anypart.robot.objects.composites import COMPOSITE, composite_parts, is_composite, sample_composite
from anypart.robot.objects.families import FAMILIES, Variant
from anypart.robot.objects.families import sample_variant as sample_family


def type_parts(type_: str) -> tuple[str, ...]:
    """The parts of an object type: a family's, or a composite's from its type."""
    return composite_parts(type_) if is_composite(type_) else FAMILIES[type_].parts


def sample_variant(type_: str, rng: np.random.Generator) -> Variant:
    """A fresh instance of ``type_`` drawn by ``rng``; ``"composite"`` draws a composite (training only)."""
    return sample_composite(rng) if type_ == COMPOSITE else sample_family(type_, rng)
