"""Instructions as people say them, resolved to an object, a part and a task: a stage of its own.

``resolve(text, objects=None, backend="rules") -> Resolution`` is the typed stage. Backends are
registered by name like the model stages' (``REGISTRY``; lifecycle load / resolve / unload):

- ``rules`` (default, no model, no torch: the orchestrator runs it): verbs and fillers stripped,
  "X of Y", "Y's X", "Y by its X", "X on the Y", "Y X" compounds and "object, part"; colour words
  stay with the object, spatial / size / ordinal qualifiers (left, nearest, biggest, second ...) are
  returned apart for the detections to resolve; a task ("pour from", "hand me", "cut with", "open",
  "hang") chooses the part from the affordance table (``affordances.TASKS``), unknown verbs by the
  sentence's shape.
- ``encoder``: the rules, with unknown verbs and part words mapped to the nearest known ones by the
  project's frozen sentence encoder (all-MiniLM-L6-v2; needs torch and its weights package).
- ``hf-lm``: a causal language model by Hugging Face id, asked for JSON; NOT_SERVING without weights.

With ``objects`` (the names in view), an object phrase that names several of them and no qualifier is
an :class:`AmbiguousInstruction` (FAILED_PRECONDITION) naming the candidates: never a silent guess.
"""
from __future__ import annotations

from dataclasses import dataclass, field

from anypart.backend import Backend, Registry
from anypart.errors import FailedPrecondition

MAX_INSTRUCTION_CHARS = 200  # the longest instruction (and every prompt string: anypart.prompt.MAX_PROMPT_CHARS)


@dataclass(frozen=True)
class Resolution:
    object: str  # the detector's prompt: "red jug" (colour kept, qualifiers apart)
    part: str  # the part to segment first: "handle"
    part_candidates: tuple[str, ...] = ()  # every part to try in order (the task's affordance list); part first
    task: str = ""  # "pour", "handover", ... ("" when the instruction named the part)
    qualifiers: tuple[str, ...] = ()  # canonical: left, right, nearest, farthest, biggest, smallest, first, second ...
    rule: str = ""  # which rule resolved it ("X of Y", "task pour: affordance", "encoder: 'sip' ~ 'drink' 0.71")
    confidence: float = 1.0  # 0-1: 1 for an explicit part, lower for a task's choice or a similarity
    explicit_part: bool = True  # the instruction named the part (False: chosen for the task)
    backend: str = "rules"

    def as_dict(self) -> dict:
        return {"object": self.object, "part": self.part, "part_candidates": list(self.part_candidates),
                "task": self.task, "qualifiers": list(self.qualifiers), "rule": self.rule,
                "confidence": round(self.confidence, 3), "explicit_part": self.explicit_part, "backend": self.backend}


class AmbiguousInstruction(FailedPrecondition):
    """The instruction names several objects in view and nothing tells them apart; ``candidates`` lists them."""

    def __init__(self, phrase: str, candidates: list[str]):
        self.candidates = list(candidates)
        super().__init__(f"{phrase!r} could be any of {', '.join(repr(c) for c in candidates)}: say which "
                         f"(a colour, left / right, nearest / farthest, biggest / smallest, the first / second)",
                         reason="AMBIGUOUS_INSTRUCTION", metadata={"candidates": "|".join(candidates)[:500]})


class ResolverBackend(Backend):
    stage = "resolver"

    def resolve(self, text: str, objects: list[str] | None = None) -> Resolution:
        raise NotImplementedError


@dataclass
class _Cache:
    backends: dict = field(default_factory=dict)


REGISTRY = Registry("resolver")
REGISTRY.register("rules", "anypart.instructions.rules:RulesResolver", summary="verbs, patterns and the affordance table")
REGISTRY.register("encoder", "anypart.instructions.encoder:EncoderResolver",
                  model_id="sentence-transformers/all-MiniLM-L6-v2",
                  summary="the rules, unknown verbs and parts mapped by the sentence encoder")
REGISTRY.register("hf-lm", "anypart.instructions.hf_lm:LanguageModelResolver", model_id="Qwen/Qwen2.5-0.5B-Instruct",
                  summary="a causal language model by Hugging Face id, asked for JSON")
_CACHE = _Cache()


def get_backend(name: str = "rules", **options) -> ResolverBackend:
    """The named backend, loaded once per process (MissingWeights / FailedPrecondition when it cannot be)."""
    key = (name, tuple(sorted(options.items())))
    b = _CACHE.backends.get(key)
    if b is None:
        b = REGISTRY.create(name, **options)
        b.load()
        _CACHE.backends[key] = b
    return b


def resolve(text: str, objects: list[str] | None = None, backend: str = "rules", **options) -> Resolution:
    """The stage: an instruction (and optionally the object names in view) -> a :class:`Resolution`.

    InvalidArgument (field ``prompt.text``) for empty, over-long, control-character or word-less text;
    AmbiguousInstruction when ``objects`` holds several matches and nothing tells them apart."""
    return get_backend(backend, **options).resolve(text, objects)
