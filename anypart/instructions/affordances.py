"""What a task asks of an object's parts, and the words the rules know: data only (no object type is named).

``TASKS``: task -> the parts to grasp for it, best first, by part kind. The robot grasps the part that
lets the task be done: a tool's handle to use it (cut with, stir with, hammer with), a vessel's handle
(or its body when it has none) to pour or drink from it, a lid, cap or cork to open it, and for a
handover the working end (blade, head, bowl ...), so that the person takes the handle. The cluster
tries the candidates in order until the part segmenter finds one on the object.

``VERBS``: verb phrase -> task (longest phrase first when matching). ``ARGUMENT``: where a task's
object sits in the sentence: after "with"/"using" for tools, after "from"/"out of" for pouring, the
direct object otherwise. Verbs the table does not know map to the nearest known verb through the
sentence encoder (``anypart.instructions.encoder``), or, with the torch-free ``rules`` backend, follow the
sentence's shape ("VERB ... with X": using X as a tool).

The part words (``PART_WORDS``) are the world's trained part names and common English ones; the
held-out split's part words are deliberately absent (nothing here was tuned on them).
"""
from __future__ import annotations

HANDOVER_PARTS = ("blade", "head", "shaft", "flipper", "bowl", "tines", "jaws", "bristles", "tips", "body")

TASKS: dict[str, tuple[str, ...]] = {
    "pick": ("handle", "body"),  # pick up, grab, take, lift, fetch, move: no task beyond holding it
    "pour": ("handle", "body"),
    "drink": ("handle", "body"),
    "use": ("handle", "body"),  # a tool used on something: cut, stir, hammer, paint, tighten ...
    "cook": ("handle", "body"),  # a vessel used on the stove: fry in, boil in
    "spray": ("body", "handle"),
    "water": ("handle", "body"),
    "handover": HANDOVER_PARTS,
    "open": ("cap", "cork", "lid", "knob"),
    "close": ("lid", "cap", "cork", "knob"),
    "lid off": ("knob", "lid", "handle"),
    "hang": ("handle", "body"),
    "carry": ("handle", "body"),
    "wash": ("body", "handle"),
    "fill": ("body", "handle"),
}

# verb phrase -> task; "use" tasks take their object after with / using
VERBS: dict[str, str] = {
    **{v: "pick" for v in ("pick up", "pick", "grab", "grasp", "take hold of", "take", "hold", "lift", "get", "seize",
                           "fetch", "bring me", "bring", "move", "put", "place", "set", "raise", "collect", "retrieve")},
    **{v: "pour" for v in ("pour out", "pour", "serve", "decant", "empty")},
    **{v: "drink" for v in ("drink", "sip", "have a drink")},
    **{v: "use" for v in ("cut", "slice", "chop", "carve", "dice", "trim", "hammer in", "hammer", "pound", "hit", "knock",
                          "nail", "bang", "stir", "mix", "beat", "whisk", "scoop", "ladle", "flip", "turn", "paint",
                          "brush", "scrub", "wipe", "tighten", "loosen", "unscrew", "screw", "eat", "measure", "peel",
                          "roll out", "roll", "grate", "spread", "bend", "squeeze", "dig", "use")},
    **{v: "cook" for v in ("cook", "fry", "boil", "heat", "warm", "simmer", "bake", "saute")},
    "spray": "spray", "mist": "spray",
    "water": "water",
    **{v: "handover" for v in ("hand me", "hand over", "hand", "give me", "give", "pass me", "pass", "offer")},
    **{v: "open" for v in ("open", "uncap", "uncork", "unseal")},
    **{v: "close" for v in ("close", "shut", "cover", "seal", "cap")},
    **{v: "hang" for v in ("hang up", "hang")},
    **{v: "carry" for v in ("carry", "tote", "lug", "haul")},
    **{v: "wash" for v in ("wash", "rinse", "clean", "dry off")},
    "fill": "fill",
}

# where each task's object sits: "with" (after with / using), "from" (after from / out of / in), "direct"
ARGUMENT = {"pick": "direct", "pour": "from", "drink": "from", "use": "with", "cook": "in", "spray": "with",
            "water": "with", "handover": "direct", "open": "direct", "close": "direct", "lid off": "direct",
            "hang": "direct", "carry": "direct", "wash": "direct", "fill": "direct"}

# part words for "OBJECT PART" compounds and "by its PART" (trained and common English part words)
PART_WORDS = frozenset({
    "handle", "handles", "body", "rim", "blade", "head", "shaft", "flipper", "bowl", "cap", "trigger", "bristles",
    "jaws", "lid", "knob", "spout", "neck", "cork", "tines", "roller", "base", "arm", "tips", "barrel",
    "grip", "lip", "edge", "tip", "top", "bottom", "side", "end", "point", "button", "switch", "cord", "leg",
    "lever", "hook", "loop", "ring", "mouth", "opening", "shoulder", "foot", "stand", "cover", "plug", "face",
    "back", "front", "nose", "tail", "wheel", "wing", "ear", "ears",
})

# a word said for a part -> the world's part name (used only when it is a synonym, never to guess)
PART_SYNONYMS = {"handles": "handle", "grip": "handle", "lip": "rim"}

# qualifiers resolved against detections, by their canonical word
QUALIFIERS = {
    "left": "left", "leftmost": "left", "right": "right", "rightmost": "right",
    "nearest": "nearest", "closest": "nearest", "near": "nearest", "nearer": "nearest", "closer": "nearest",
    "farthest": "farthest", "furthest": "farthest", "far": "farthest", "farther": "farthest", "further": "farthest",
    "biggest": "biggest", "bigger": "biggest", "big": "biggest", "largest": "biggest", "larger": "biggest",
    "large": "biggest", "tallest": "biggest",
    "smallest": "smallest", "smaller": "smallest", "small": "smallest", "little": "smallest", "tiny": "smallest",
    "first": "first", "second": "second", "third": "third", "other": "second",
}

POLITE_PREFIXES = ("please", "could you please", "could you", "can you please", "can you", "would you please",
                   "would you", "will you", "i want you to", "i would like you to", "i'd like you to", "i need you to",
                   "i need", "i want to", "i want", "i would like", "go and", "go", "now", "then", "carefully",
                   "gently", "quickly", "robot", "hey", "ok", "okay", "just", "kindly")
POLITE_SUFFIXES = ("please", "for me", "now", "carefully", "gently", "thanks", "thank you", "right now")
DETERMINERS = ("the", "a", "an", "my", "your", "this", "that", "these", "those", "some", "its", "his", "her", "their",
               "our")

# what each task sounds like with its object said as "it": the encoder backend maps an instruction whose verb the
# table does not know to the task of its nearest example (``anypart.instructions.encoder``)
TASK_EXAMPLES = {
    "pour": ("pour water out of it", "serve juice from it"), "drink": ("drink from it", "sip coffee from it"),
    "use": ("cut bread with it", "hit a nail with it", "stir soup with it", "scrub the floor with it"),
    "handover": ("hand it to me", "give it to me", "pass it over"), "open": ("open it", "take the top off it"),
    "close": ("close it", "put the lid on it"), "hang": ("hang it up on a hook",), "carry": ("carry it around",),
    "wash": ("wash it", "clean it in the sink"), "fill": ("fill it with water",), "pick": ("pick it up", "lift it"),
    "cook": ("fry eggs in it", "boil water in it"),
}
