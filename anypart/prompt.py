"""Parse "red mug, handle" style prompts into (object, part)."""
from __future__ import annotations

import re
from dataclasses import dataclass

from anypart.errors import InvalidArgument


@dataclass(frozen=True)
class PartPrompt:
    object: str
    part: str


MAX_PROMPT_CHARS = 200  # an object or part name, or the free text, longer than this is refused
MAX_PROMPTS = 16  # object prompts per Detect call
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
    if rid and not _ID_RX.match(rid):
        raise InvalidArgument("must be 1-64 characters of A-Z a-z 0-9 . _ : / -", field=field)
    return rid


_OF = re.compile(r"^(?:the\s+)?(?P<part>.+?)\s+of\s+(?:the\s+|a\s+|an\s+)?(?P<object>.+)$", re.I)
_POSS = re.compile(r"^(?:the\s+)?(?P<object>.+?)'s\s+(?P<part>.+)$", re.I)


def parse_prompt(object_: str = "", part: str = "", text: str = "", field: str = "prompt") -> PartPrompt:
    """Object and part from explicit fields, or from free text.

    Accepted free text: "red mug, handle", "red mug: handle", "handle of the red mug",
    "red mug's handle". Raises InvalidArgument naming the field otherwise.
    """
    for name, value in (("object", object_), ("part", part), ("text", text)):
        check_text(value, f"{field}.{name}")
    object_, part, text = object_.strip(), part.strip(), " ".join(text.split())
    if object_ or part:
        bad = [(f"{field}.{n}", "must not be empty") for n, v in (("object", object_), ("part", part)) if not v]
        if bad:
            raise InvalidArgument(bad)
        return PartPrompt(object_, part)
    if not text:
        raise InvalidArgument("give object and part, or text such as 'red mug, handle'", field=f"{field}.text")
    for sep in (",", ":", ";", "|"):
        if sep in text:
            obj, _, prt = text.partition(sep)
            if obj.strip() and prt.strip():
                return PartPrompt(obj.strip(), prt.strip())
    for rx in (_OF, _POSS):
        m = rx.match(text)
        if m:
            return PartPrompt(m.group("object").strip(), m.group("part").strip())
    raise InvalidArgument(f"cannot split {text[:60]!r} into object and part; write it as 'object, part'",
                          field=f"{field}.text")
