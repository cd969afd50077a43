"""The ``rules`` resolver: no model, no torch, bounded work (a fixed number of passes over at most 200 characters)."""
from __future__ import annotations

import re

from anypart.errors import InvalidArgument
from anypart.instructions import MAX_INSTRUCTION_CHARS, AmbiguousInstruction, Resolution, ResolverBackend
from anypart.instructions.affordances import (ARGUMENT, DETERMINERS, PART_SYNONYMS, PART_WORDS, POLITE_PREFIXES,
                                              POLITE_SUFFIXES, QUALIFIERS, TASKS, VERBS)

FIELD = "prompt.text"
MAX_PART_WORDS = 2  # a part is named in at most this many words ("spout tip"); longer is a task's phrase
_SEPARATORS = (",", ":", ";", "|")
_VERB_LIST = sorted(VERBS, key=lambda v: -len(v))  # longest phrase first
_WORD = re.compile(r"[a-z]")
_SPACE = re.compile(r"\s+")
_PHRASE_QUALIFIERS = (  # multi-word qualifiers, removed from the object phrase
    (re.compile(r"\b(?:on|to|at) the (left|right)(?: side)?\b"), None),
    (re.compile(r"\b(?:in (?:the )?front|closest to (?:me|you|the robot)|nearest to (?:me|you|the robot))\b"), "nearest"),
    (re.compile(r"\b(?:at the back|in the back|behind)\b"), "farthest"),
)


def normalise(text: str) -> str:
    """Lower case, one space, only the characters the rules read (letters, digits, apostrophes, separators)."""
    if not isinstance(text, str):
        raise InvalidArgument("must be a string", field=FIELD)
    if len(text) > MAX_INSTRUCTION_CHARS:
        raise InvalidArgument(f"longer than {MAX_INSTRUCTION_CHARS} characters ({len(text)})", field=FIELD)
    if any(ord(c) < 32 or ord(c) == 127 for c in text):
        raise InvalidArgument("contains control characters", field=FIELD)
    t = text.lower().replace("\u2019", "'").replace("\u2018", "'")
    t = re.sub(r"[^a-z0-9',:;| -]", " ", t)
    t = _SPACE.sub(" ", t).strip(" '-,:;|")
    if not _WORD.search(t):
        raise InvalidArgument("names no object: write what to grasp, e.g. 'the red mug by its handle'", field=FIELD)
    return t


def _strip(t: str) -> str:
    changed = True
    while changed:
        changed = False
        for p in POLITE_PREFIXES:
            if t == p or t.startswith(p + " "):
                t, changed = t[len(p):].strip(), True
        for s in POLITE_SUFFIXES:
            if t.endswith(" " + s):
                t, changed = t[: -len(s)].strip(), True
    return t


def _clean_object(phrase: str) -> tuple[str, tuple[str, ...]]:
    """An object phrase without determiners, its qualifiers apart (canonical words, in order)."""
    quals: list[str] = []
    p = f" {phrase} "
    for rx, canon in _PHRASE_QUALIFIERS:
        for m in rx.finditer(p):
            quals.append(canon or QUALIFIERS[m.group(1)])
        p = rx.sub(" ", p)
    words = []
    for w in p.split():
        if w in DETERMINERS or w in ("one", "up", "of", "on", "in"):
            continue
        if w in QUALIFIERS:
            quals.append(QUALIFIERS[w])
            continue
        words.append(w.rstrip("'"))
    if words and words[-1].endswith("'s"):
        words[-1] = words[-1][:-2]
    return " ".join(words), tuple(dict.fromkeys(quals))


def _part(word: str) -> str:
    w = word.strip()
    for d in DETERMINERS:
        if w.startswith(d + " "):
            w = w[len(d) + 1:]
    w = w.strip(" '")
    return PART_SYNONYMS.get(w, w)


# explicit-part patterns over the phrase after the verb: (name, regex); groups "obj" and "part"
_P = r"(?P<part>[a-z][a-z ']*?)"
_O = r"(?P<obj>[a-z0-9][a-z0-9 ']*?)"
_PATTERNS = [
    ("the lid off Y by its X", re.compile(rf"^(?:the )?lid off (?:the )?{_O} by (?:its|the) {_P}$")),
    ("Y by its X", re.compile(rf"^{_O} (?:up )?(?:by|at) (?:its|the|their|his|her) {_P}$")),
    ("Y by X", re.compile(rf"^{_O} (?:up )?by {_P}$")),
    ("Y with its X", re.compile(rf"^{_O} (?:up )?with (?:its|the) {_P}$")),
    ("X of Y", re.compile(rf"^(?:the )?{_P} of (?:the |a |an |that |this )?{_O}$")),
    ("Y's X", re.compile(rf"^(?:the )?{_O}'s? {_P}$")),
    ("X on the Y", re.compile(rf"^(?:the )?{_P} (?:on|of|from) (?:the |a |an )?{_O}$")),
]


def _explicit(rest: str):
    """(object phrase, part, rule) when the phrase names a part, else None."""
    for name, rx in _PATTERNS:
        m = rx.match(rest)
        if m and m.group("part") and m.group("obj"):
            part = _part(m.group("part"))
            if len(part.split()) > MAX_PART_WORDS:
                continue  # "tip the water out of the jug" names no part
            if name in ("X on the Y", "Y with its X") and part.split()[-1] not in PART_WORDS:
                continue  # "the cup on the left" is not a part on a cup
            return m.group("obj"), part, name
    words = rest.split()
    if len(words) >= 2 and words[-1] in PART_WORDS:
        return " ".join(words[:-1]), _part(words[-1]), "Y X compound"
    return None


def _reads_as_verb(rest: str) -> bool:
    """Whether what follows a verb-like first word makes it a verb: a determiner, a particle, a preposition
    (other than by / of: "hammer by its handle" is an object) or a pronoun somewhere after it."""
    words = rest.split()
    if not words or words[0] in ("by", "of") or words[0].startswith("'"):
        return False
    return bool(set(words) & (set(DETERMINERS) | {"it", "me", "up", "out", "off", "over", "in", "into", "from", "with",
                                                   "using", "on", "onto", "to", "for", "at"}))


def _has_preposition(phrase: str) -> bool:
    p = f" {phrase} "
    for rx, _ in _PHRASE_QUALIFIERS:
        p = rx.sub(" ", p)
    return bool(set(p.split()) & {"from", "with", "using", "out", "into", "in", "to", "onto"})


def _task_verb(t: str):
    """(task, verb phrase, rest) for the verb at the start of ``t``, or (None, "", t)."""
    for v in _VERB_LIST:
        if t == v or t.startswith(v + " "):
            return VERBS[v], v, t[len(v):].strip()
    return None, "", t


_WITH = re.compile(r"\b(?:with|using) (?P<obj>.+)$")
_FROM = re.compile(r"\b(?:from|out of) (?P<obj>.+)$")
_IN = re.compile(r"\b(?:in|into|on) (?P<obj>.+)$")
_USE_TO = re.compile(r"^use (?P<obj>.+?) to (?P<verb>.+)$")
_PARTICLES = ("up", "out", "in", "off", "over", "me", "to me")
_PREPOSITIONS = r"\b(?:in|into|on|onto|to|from|at|with|using|under|over|for|off|out of)\b"


class RulesResolver(ResolverBackend):
    """Verbs and fillers stripped, explicit-part patterns, then tasks through the affordance table."""

    def load(self) -> None:
        self.loaded = True

    def unknown_task(self, t: str, object_phrase: str) -> tuple[str, str, float] | None:
        """A task for an instruction whose verb the table does not know: (task, why, confidence), or None to read
        it by the sentence's shape ("VERB ... with X": a tool; "VERB ... from X": pouring)."""
        return None

    def resolve(self, text: str, objects: list[str] | None = None) -> Resolution:
        t = _strip(normalise(text))
        if not _WORD.search(t):  # nothing but fillers ("please", "hey")
            raise InvalidArgument("names no object: write what to grasp, e.g. 'the red mug by its handle'", field=FIELD)
        return _against(self._resolve(t), objects)

    def _resolve(self, t: str) -> Resolution:
        # 0. the paper's "object, part" (before any verb: "spray bottle, trigger" names no task)
        for sep in _SEPARATORS:
            obj, _, prt = t.partition(sep)
            if sep in t and obj.strip() and prt.strip():
                obj, quals = _clean_object(obj)
                if obj:
                    return Resolution(obj, _part(prt), (_part(prt),), "", quals, "object, part", 1.0, True)
        # 1. "use the X to VERB ...": a tool (for the task the verb names, else any use)
        m = _USE_TO.match(t)
        if m:
            obj, quals = _clean_object(m.group("obj"))
            task, verb, _ = _task_verb(m.group("verb"))
            task = task if task in ("pour", "drink", "spray", "water", "cook") else "use"
            return self._task(task, obj, quals, f"use X to {verb or m.group('verb').split()[0]}", 0.9)
        # 2. the lid off X: the knob, for lifting a lid
        m = re.match(r"^(?:take|lift|remove|pull|get) (?:the )?lid off (?P<obj>.+)$", t)
        if m and " by " not in t:
            obj, quals = _clean_object(m.group("obj"))
            return self._task("lid off", obj, quals, "take the lid off Y", 0.85)
        task, verb, rest = _task_verb(t)
        if task is not None and task != "pick" and not _reads_as_verb(rest):
            task, verb, rest = None, "", t  # "water bottle", "tote bag", "hammer by its handle": object words
        # 3. explicit parts, after a grasping verb (or none)
        if task in (None, "pick") or (task and " by " in rest):
            e = _explicit(rest)
            if e and (_has_preposition(e[0]) or (e[2] == "Y X compound" and " on " in f" {e[0]} ")):
                e = None  # "slurp the soup from the bowl": an unknown verb, not "slurp soup"'s bowl
            if e:
                obj, quals = _clean_object(e[0])
                part = e[1]
                if obj and part:
                    return Resolution(obj, part, (part,), "", quals, e[2], 1.0, True)
        # 4. tasks: the object from where the task's argument sits
        m = _WITH.search(rest)
        if task == "pick" and m and m.group("obj").split()[-1] not in PART_WORDS:  # not "... with its handle"
            return self._task_in("use", rest, f"{verb!r} ... with Y: a tool", 0.75)  # "grab the salad with the tongs"
        if task is None:
            first = t.split()[0]
            if len(t.split()) > 1:
                after = t[len(first):].strip()
                m = _WITH.search(after) or _FROM.search(after)
                phrase = m.group("obj") if m else re.split(_PREPOSITIONS, after)[0].strip()
                guess = self.unknown_task(t, phrase)
                if guess:
                    task, why, conf = guess
                    return self._task(task, *_clean_object(phrase), why, conf)
                if _WITH.search(t):  # "VERB ... with X": X used as a tool
                    return self._task_in("use", t[len(first):].strip(), f"unknown verb {first!r} ... with Y: a tool", 0.6)
                if re.search(r"\b(?:from|out of)\b", t):  # "VERB ... from X": something taken out of X
                    return self._task_in("pour", t[len(first):].strip(), f"unknown verb {first!r} ... from Y: pouring", 0.5)
            obj, quals = _clean_object(t)  # a bare object: pick it up
            return self._task("pick", obj, quals, "object only: pick it up", 0.7)
        return self._task_in(task, rest, f"task {task} ({verb!r})", 0.9 if task != "pick" else 0.75)

    def _task_in(self, task: str, rest: str, why: str, conf: float) -> Resolution:
        where = ARGUMENT[task]
        obj_phrase = rest
        rx = {"with": _WITH, "from": _FROM, "in": _IN}.get(where)
        m = rx.search(rest) if rx is not None else None
        if m:  # the object ends where the next phrase begins ("from the jug into the glass")
            obj_phrase = re.split(_PREPOSITIONS, m.group("obj"))[0].strip() or m.group("obj")
        elif task == "use":
            return self._task("use", *_clean_object(rest), why, conf * 0.8)
        else:
            # the direct object ends before a destination or instrument phrase ("put the mug in the sink")
            obj_phrase = re.split(_PREPOSITIONS, rest)[0] or rest
        for pre in _PARTICLES:
            if obj_phrase.startswith(pre + " "):
                obj_phrase = obj_phrase[len(pre) + 1:]
        if task == "hang":
            obj_phrase = re.split(r"\b(?:on|from)\b", obj_phrase)[0]
        obj, quals = _clean_object(obj_phrase)
        return self._task(task, obj, quals, why, conf)

    def _task(self, task: str, obj: str, quals, why: str, conf: float) -> Resolution:
        if not obj:
            raise InvalidArgument("names no object: write what to grasp, e.g. 'the red mug by its handle'", field=FIELD)
        parts = TASKS[task]
        return Resolution(obj, parts[0], parts, "" if task == "pick" else task, tuple(quals),
                          f"{why}: {parts[0]} first of {', '.join(parts)}", conf, False)


def _against(res: Resolution, objects: list[str] | None) -> Resolution:
    """With the names in view: several matches and no qualifier is an error naming them; one takes its full name."""
    if not objects:
        return res
    words = set(res.object.split())
    matches = [o for o in objects if words and words <= set(o.lower().split())]
    if len(matches) > 1 and not res.qualifiers:
        raise AmbiguousInstruction(res.object, matches)
    if len(matches) == 1:
        return Resolution(matches[0], res.part, res.part_candidates, res.task, res.qualifiers, res.rule,
                          res.confidence, res.explicit_part, res.backend)
    return res
