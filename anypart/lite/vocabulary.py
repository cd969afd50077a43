"""The words ``lite`` is trained on: object-type and part names with synonyms, and words that name no part.

Training prompts are drawn only from the trained types' entries (``anypart.robot.objects.split``);
the held-out types' names and the held-out part words never appear in a training prompt
(``tests/test_lite.py`` checks it), so that the held-out figures measure words the network never read.
Entries with no synonyms train on the world's own name.
"""
from __future__ import annotations

# type -> names a person uses for it (the world's name first)
TYPE_SYNONYMS = {
    "mug": ["mug", "coffee mug"], "cup": ["cup", "paper cup"], "knife": ["knife", "kitchen knife"],
    "spatula": ["spatula", "turner"], "frying pan": ["frying pan", "pan", "skillet"],
    "wrench": ["wrench", "spanner"], "spray bottle": ["spray bottle", "sprayer"],
    "paint brush": ["paint brush", "brush"], "pot": ["pot", "cooking pot", "stock pot"],
    "saucepan": ["saucepan", "sauce pan"], "pitcher": ["pitcher", "water pitcher"],
    "jug": ["jug", "water jug"], "milk jug": ["milk jug", "milk bottle"], "wine bottle": ["wine bottle"],
    "peeler": ["peeler", "potato peeler"], "rolling pin": ["rolling pin"], "bucket": ["bucket", "pail"],
    "tongs": ["tongs", "kitchen tongs"], "scrub brush": ["scrub brush", "scrubbing brush"],
    "flashlight": ["flashlight", "torch"], "measuring cup": ["measuring cup", "measuring jug"],
    "bowl": ["bowl", "dish"], "mallet": ["mallet", "wooden hammer"], "basket": ["basket"],
    "stapler": ["stapler"], "fork": ["fork"],
}
# part -> words for it (the world's name first). Never a held-out part word.
PART_SYNONYMS = {
    "handle": ["handle", "grip"], "rim": ["rim", "lip", "edge"], "blade": ["blade", "cutting edge"],
    "cap": ["cap", "lid"], "lid": ["lid", "cover"], "trigger": ["trigger"], "bristles": ["bristles"],
    "jaws": ["jaws"], "knob": ["knob"], "spout": ["spout"], "neck": ["neck"], "cork": ["cork", "stopper"],
    "tines": ["tines", "prongs"], "roller": ["roller"], "base": ["base", "bottom"],
    "arm": ["arm", "top"], "tips": ["tips", "ends"], "barrel": ["barrel", "tube"], "body": ["body"],
    "head": ["head"], "shaft": ["shaft"], "flipper": ["flipper"], "bowl": ["bowl"],
}
# words that name no part of any object: an "object <word>" prompt must be answered with no mask
NOT_PART_WORDS = ("banana", "window", "cloud", "music", "purple", "sky", "keyboard", "river", "thing", "idea",
                  "shadow", "wheel", "ear", "wing")


def type_names(type_: str) -> list[str]:
    return TYPE_SYNONYMS.get(type_, [type_])


def part_names(part: str) -> list[str]:
    return PART_SYNONYMS.get(part, [part])


def type_words(type_: str) -> set[str]:
    """Every word of a type's names ("frying pan", "pan", "skillet" -> {"frying", "pan", "skillet"}): types that
    share one can be named by the same prompt, so neither is an absent-type negative beside the other."""
    return {w for n in type_names(type_) for w in n.split()}
