"""The one held-out split of the object world, declared here and nowhere else.

Held-out types are kept out of ``lite`` training and out of planner development alike: nobody tunes on
them, and every benchmark and trial summary reports them apart (``by_group``). They were chosen when
the part grammar was written, before any trial ran on them, to span the geometry classes (loops and
bails, spouts and nozzles, thin wires and teeth, heavy heads far from the grip, housings). The
held-out part words name parts that no trained type has.

A second rule, for seeds: ``DEVELOPMENT_SEEDS`` are the trial / variant seeds tuning may look at;
report on any other (``REPORT_SEEDS`` are the ones the documented figures use).
"""
from __future__ import annotations

HELD_OUT_TYPES = ("kettle", "thermos", "axe", "whisk", "comb", "hair dryer", "glue gun", "tote bag",
                  "watering can", "soap dispenser", "funnel", "drill")
HELD_OUT_PART_WORDS = ("wires", "spine", "teeth", "nozzle", "strap", "stem", "pump", "chuck")
DEVELOPMENT_SEEDS = (0, 1)
REPORT_SEEDS = (11,)
GROUPS = ("trained", "held-out")


def group_of(type_: str) -> str:
    """"trained" or "held-out" for an object type; a type the library does not have counts as held out (an
    outside object's type is its name's library family when it ends in one: "toy mug" is a mug)."""
    from anypart.robot.objects.families import FAMILIES

    return "trained" if type_ in FAMILIES and type_ not in HELD_OUT_TYPES else "held-out"


def trained_types() -> list[str]:
    from anypart.robot.objects.families import FAMILIES

    return [t for t in FAMILIES if t not in HELD_OUT_TYPES]


def check_split() -> None:
    """The split's own invariants: at least a quarter of the types held out; held-out words only on held-out types."""
    from anypart.robot.objects.families import FAMILIES

    unknown = set(HELD_OUT_TYPES) - set(FAMILIES)
    if unknown:
        raise ValueError(f"held-out types not in the library: {sorted(unknown)}")
    if len(HELD_OUT_TYPES) < 0.25 * len(FAMILIES):
        raise ValueError(f"{len(HELD_OUT_TYPES)} of {len(FAMILIES)} types held out: fewer than a quarter")
    leaked = {w: t for t in trained_types() for w in FAMILIES[t].parts if w in HELD_OUT_PART_WORDS}
    if leaked:
        raise ValueError(f"held-out part words on trained types: {leaked}")
