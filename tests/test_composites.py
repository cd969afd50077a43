"""Composites: random assemblies of the part grammar that the part head may train on (never a world object)."""
from __future__ import annotations

import numpy as np
import pytest

from anypart.robot.objects import read_object
from anypart.robot.objects.composites import (COMPOSITE, composite_parts, is_composite, sample_composite)
from anypart.robot.objects.families import FAMILIES
from anypart.robot.objects.kinds import sample_variant, type_parts
from anypart.robot.objects.split import HELD_OUT_PART_WORDS, trained_types


def _trained_words() -> set[str]:
    return {q for t in trained_types() for q in FAMILIES[t].parts}


def test_composites_use_trained_part_words_only_and_say_their_parts(tmp_path):
    rng = np.random.default_rng(7)
    seen: set[str] = set()
    kinds = set()
    for i in range(120):
        v = sample_composite(rng)
        parts = [p for p, _, _ in v.parts()]
        assert len(parts) == len(set(parts)), parts  # one link per part name
        assert composite_parts(v.type) == tuple(parts) == type_parts(v.type)
        assert set(parts) <= _trained_words() and not set(parts) & set(HELD_OUT_PART_WORDS)
        assert v.name.split()[-1] == "object"
        seen |= set(parts)
        kinds.add(v.type)
        if i < 6:  # written and read back as any object file: its links are its parts
            spec = read_object(v.write(tmp_path / f"c{i}.urdf"))
            assert spec.parts == tuple(parts)
            assert v.mass_kg() > 0
    # the grammar's classes all occur: bodies with attachments, and tools with their end pieces
    assert {"body", "handle", "spout", "lid", "neck", "cap", "rim", "base"} <= seen
    assert {"head", "blade", "tines", "bristles", "shaft", "flipper"} <= seen
    assert len(kinds) >= 15


def test_composites_are_seeded_and_never_world_types():
    a = [sample_composite(np.random.default_rng(3)).type for _ in range(1)]
    b = [sample_composite(np.random.default_rng(3)).type for _ in range(1)]
    assert a == b
    assert not any(is_composite(t) for t in FAMILIES)
    assert is_composite(sample_variant(COMPOSITE, np.random.default_rng(0)).type)
    with pytest.raises(ValueError):
        composite_parts("mug")


def test_composite_object_words_are_general():
    from anypart.lite.vocabulary import COMPOSITE_NAMES, NOT_PART_WORDS, TYPE_SYNONYMS, type_names

    assert type_names("composite:body+handle") == COMPOSITE_NAMES
    names = {n for t in FAMILIES for n in TYPE_SYNONYMS.get(t, [t])}
    assert not set(COMPOSITE_NAMES) & names and not set(COMPOSITE_NAMES) & set(NOT_PART_WORDS)


def test_composite_prompts_and_merged_samples():
    """A composite's prompts name its own parts (present) or a trained part it lacks (absent); merging keeps each
    sample on its own crop."""
    from anypart.train.parts import merge_samples, sample_prompts

    crops = [(None, None, {"body": None, "handle": None}, "composite:body+handle+lid")]
    drawn = sample_prompts(crops * 20, seed=0)
    for _, prompt, part, kind in drawn:
        if kind == "present":
            assert part in ("body", "handle")
        elif kind == "absent part":
            assert not prompt.endswith(("lid", "cover", "handle", "grip", "body"))
        else:
            assert prompt.startswith("object ")
    a = {"features": np.zeros((2, 3, 4)), "counts": np.ones((2, 3)), "crop": np.array([0, 1, 1]),
         "prompts": ["a", "b", "c"], "kinds": ["present"] * 3, "targets": np.zeros((3, 3))}
    m = merge_samples(a, {**a, "crop": np.array([1, 0, 0])})
    assert list(m["crop"]) == [0, 1, 1, 3, 2, 2] and len(m["features"]) == 4 and len(m["prompts"]) == 6


def test_fold_readings_drop_the_type_name_only():
    from anypart.train.folds import read_prompt

    assert read_prompt("frying pan handle", "frying pan", "part") == "handle"
    assert read_prompt("skillet grip", "frying pan", "object") == "object grip"
    assert read_prompt("handle", "mug", "object") == "object handle"  # a prompt without the name: its part phrase
    assert read_prompt("coffee mug banana", "mug", "part") == "banana"
    with pytest.raises(ValueError):
        read_prompt("mug handle", "mug", "type")


def test_composite_scenes_render_to_crops_of_composites_only():
    from anypart.train.parts import composite_crops

    crops = composite_crops(1, 7)  # one scene of composites, as `train parts --composite-scenes` renders them
    assert crops and all(c[-1].startswith("composite:") for c in crops)
