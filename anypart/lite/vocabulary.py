"""The words ``lite`` is trained on: object-type and part names with synonyms, short descriptions of parts, and
words that name no part.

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
# part -> short descriptions of it in general words of shape and use (what a person says who does not know the
# part's name). A description names no part of the world (``tests/test_lite.py`` checks it), so a part word a fold
# never trained on is not read through another part's description; never a held-out part word.
PART_DESCRIPTIONS = {
    "handle": ["the part you hold", "the grip you hold it by", "the long bar you hold", "the place to hold it",
               "where the hand goes"],
    "rim": ["the edge of the opening", "the round top edge", "the lip around the opening", "where you drink from"],
    "blade": ["the sharp flat part", "the cutting edge", "the thin flat metal part", "the part that cuts"],
    "cap": ["the small cover on top", "the screw top", "the top that closes it", "the closure on top"],
    "lid": ["the cover on top", "the top that lifts off", "the removable cover", "the round cover that closes it"],
    "trigger": ["the lever you squeeze", "the part you press with a finger", "the squeeze lever"],
    "bristles": ["the hairs", "the tuft of fibres", "the brushing fibres", "the stiff hairs at the end"],
    "jaws": ["the gripping end", "the part that clamps", "the two pincers", "the clamping end"],
    "knob": ["the small round grip on top", "the little nub you pull", "the small round pull"],
    "spout": ["where liquid pours out", "the pouring lip", "the pouring tube", "the part it pours from"],
    "neck": ["the narrow part below the top", "the thin upper part", "the narrow throat"],
    "cork": ["the plug in the top", "the stopper", "the plug that seals it"],
    "tines": ["the prongs", "the pointed ends", "the points at the end"],
    "roller": ["the rolling cylinder", "the round middle part that rolls", "the drum that rolls"],
    "base": ["the bottom it stands on", "the foot", "the flat bottom part", "the part it rests on"],
    "arm": ["the upper lever that presses down", "the top part you press", "the hinged top"],
    "tips": ["the gripping points", "the far ends that pinch", "the pinching ends"],
    "barrel": ["the long round tube", "the cylinder you hold", "the tube with the batteries"],
    "body": ["the main part", "the largest part", "the container", "the main vessel", "the big central part"],
    "head": ["the working end", "the heavy end", "the end that strikes", "the wide end"],
    "shaft": ["the long thin rod", "the metal rod", "the thin straight rod"],
    "flipper": ["the flat end that lifts food", "the wide flat end", "the thin flat paddle"],
    "bowl": ["the hollow part", "the scoop", "the cup-shaped end", "the hollow that holds food"],
}
# words that name no part of any object: an "object <word>" prompt must be answered with no mask
NOT_PART_WORDS = ("banana", "window", "cloud", "music", "purple", "sky", "keyboard", "river", "thing", "idea",
                  "shadow", "wheel", "ear", "wing")


# the object words of a composite (``anypart.robot.objects.composites``: random assemblies of the part grammar that
# the part head may train on; their type is "composite:<part>+<part>..."): general words, no type's name
COMPOSITE_NAMES = ["object", "item"]


def type_names(type_: str) -> list[str]:
    if type_ == "composite" or type_.startswith("composite:"):
        return list(COMPOSITE_NAMES)
    return TYPE_SYNONYMS.get(type_, [type_])


def part_names(part: str) -> list[str]:
    return PART_SYNONYMS.get(part, [part])


def part_descriptions(part: str) -> list[str]:
    return PART_DESCRIPTIONS.get(part, [])


def type_words(type_: str) -> set[str]:
    """Every word of a type's names ("frying pan", "pan", "skillet" -> {"frying", "pan", "skillet"}): types that
    share one can be named by the same prompt, so neither is an absent-type negative beside the other."""
    return {w for n in type_names(type_) for w in n.split()}
