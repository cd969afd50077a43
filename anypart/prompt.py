"""Prompts into (object, part): explicit fields, or a free instruction resolved by ``anypart.instructions``."""
from __future__ import annotations

import re
from dataclasses import dataclass

from anypart.errors import InvalidArgument
from anypart.instructions import MAX_INSTRUCTION_CHARS


@dataclass(frozen=True)
class PartPrompt:
    object: str
    part: str
    part_candidates: tuple[str, ...] = ()  # parts to try in order (a task's); empty: ``part`` only
    task: str = ""
    qualifiers: tuple[str, ...] = ()  # left, right, nearest, farthest, biggest, smallest, first, second, third
    rule: str = "object and part fields"
    confidence: float = 1.0
    free_text: bool = False  # an instruction, not "object, part": ambiguity among detections is then an error

    @property
    def parts(self) -> tuple[str, ...]:
        """The parts to try, in order: at most MAX_PART_CANDIDATES, the list's last (its fallback) kept."""
        c = self.part_candidates or (self.part,)
        return c if len(c) <= MAX_PART_CANDIDATES else c[:MAX_PART_CANDIDATES - 1] + c[-1:]


MAX_PROMPT_CHARS = MAX_INSTRUCTION_CHARS  # an object or part name, or the free text, longer than this is refused
MAX_PROMPTS = 16  # object prompts per Detect call
MAX_PART_CANDIDATES = 6  # a task's parts tried at most per box (each one Segment call)
_ID_RX = re.compile(r"^[A-Za-z0-9._:/-]{1,64}$")


def check_text(value: str, field: str, limit: int = MAX_PROMPT_CHARS) -> str:
    """A prompt string within ``limit`` characters and without control characters; InvalidArgument otherwise."""
    if len(value) > limit:
        raise InvalidArgument(f"longer than {limit} characters ({len(value)})", field=field)
    if any(ord(c) < 32 or ord(c) == 127 for c in value):
        raise InvalidArgument("contains control characters", field=field)
    return value


def check_request_id(rid: str, field: str = "request_id") -> str:
    """A request id is 1-64 characters of [A-Za-z0-9._:/-] (it travels in metadata and logs), or empty."""
    if rid and not _ID_RX.fullmatch(rid):  # fullmatch: "$" alone would let a trailing newline through
        raise InvalidArgument("must be 1-64 characters of A-Z a-z 0-9 . _ : / -", field=field)
    return rid


def parse_prompt(object_: str = "", part: str = "", text: str = "", field: str = "prompt") -> PartPrompt:
    """Object and part from explicit fields, or from a free instruction (``anypart.instructions.resolve``, rules
    backend): "red mug, handle", "pick up the red mug by its handle", "pour from the jug", "the left cup's rim".
    Raises InvalidArgument naming the field otherwise."""
    for name, value in (("object", object_), ("part", part), ("text", text)):
        check_text(value, f"{field}.{name}")
    object_, part, text = object_.strip(), part.strip(), " ".join(text.split())
    if object_ or part:
        bad = [(f"{field}.{n}", "must not be empty") for n, v in (("object", object_), ("part", part)) if not v]
        if bad:
            raise InvalidArgument(bad)
        return PartPrompt(object_, part)
    if not text:
        raise InvalidArgument("give object and part, or an instruction such as 'pick up the red mug by its handle'",
                              field=f"{field}.text")
    from anypart.instructions import resolve

    r = resolve(text)
    # the paper's "object, part" keeps its meaning (the top box); an instruction must not be ambiguous
    return PartPrompt(r.object, r.part, r.part_candidates, r.task, r.qualifiers, r.rule, r.confidence,
                      r.rule != "object, part")
