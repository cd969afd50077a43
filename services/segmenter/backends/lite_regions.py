"""``lite-regions`` as the part segmenter: class-agnostic regions of the object crop (geometry and colour)
scored against the prompt by a small text-conditioned head (:mod:`anypart.lite.regions`, :mod:`anypart.lite.partnet`).

The part is the union of the regions the head accepts, once the best region passes the weights' calibrated
score; below it the mask is empty (PART_NOT_FOUND) and the score a guess's (< 0.05), as ``lite``'s.
"""
from __future__ import annotations

from functools import cached_property

import numpy as np

from anypart.lite import model as lite
from anypart.lite.text import without_colours
from anypart.segmenter.base import SegmenterBackend

# How a request is read by the head (trained on "object part" prompts and on the part word alone, without colour
# words): "object-part" reads "kettle handle", "part" reads "handle" alone (an object word the head never saw
# cannot move the answer), "both" averages the two readings' region probabilities, "read" is "object-part" where
# the head read the object's name (its card's training types) and "part" where it did not.
PROMPT_WORDS = ("object-part", "part", "both", "read")


def prompt_readings(part: str, object_: str, mode: str, reads=None) -> list[str]:
    """The prompts one request is scored with (``mode``: one of PROMPT_WORDS; ``reads(object_)``: whether the head
    read that name, for "read")."""
    full = f"{without_colours(object_)} {part}".strip()
    if mode == "read":
        mode = "object-part" if not object_ or reads(object_) else "part"
    if mode == "object-part":
        return [full]
    if mode == "part":
        return [part]
    if mode == "both":
        return [full] if full == part else [full, part]
    raise ValueError(f"prompt_words must be one of {PROMPT_WORDS}, not {mode!r}")


def parse_snap(value, field: str = "prompt_snap") -> tuple[int, float] | None:
    """``"K:TAU"`` -> (K, TAU) with 1 <= K <= 4096 and 0 < TAU <= 10; empty -> None; else INVALID_ARGUMENT naming
    ``field``."""
    from anypart.errors import InvalidArgument

    if not value:
        return None
    try:
        k, tau = str(value).split(":")
        k, tau = int(k), float(tau)
    except ValueError:
        raise InvalidArgument(f"{field} is K:TAU (e.g. 16:0.05), not {value!r}", field=field) from None
    if not (1 <= k <= 4096 and 0.0 < tau <= 10.0):
        raise InvalidArgument(f"{field} needs 1 <= K <= 4096 and 0 < TAU <= 10, not {value!r}", field=field)
    return k, tau


class LiteRegionsSegmenter(SegmenterBackend):
    default_model_id = "anypart/lite-regions"
    uses_depth = True  # the regions stand on the crop's depth; without it the whole crop is one object
    preferred_threads = 1  # a head of ~60 k parameters: one torch thread

    @property
    def prompt_words(self) -> str:
        return self.options.get("prompt_words") or "object-part"

    @cached_property
    def prompt_snap(self) -> tuple[int, float] | None:
        """Option ``prompt_snap=K:TAU``: each reading snapped to its K nearest training prompts (softmax over cosine
        / TAU; ``anypart.lite.text.snap``), so that a word the head never read is read as the ones nearest it;
        unset: the prompt as written. Needs a card that lists its training prompts (`anypart train parts` writes
        them since this option exists; the shipped head's card predates it and does not)."""
        return parse_snap(self.options.get("prompt_snap"))

    @cached_property
    def grouping(self) -> bool:
        """Option ``grouping=on|off``: grow the part from its best region with the grouping head where the weights
        folder has one (``groupnet.*``, :mod:`anypart.lite.groupnet`; the default), or serve the part head's own
        accept rule."""
        value = str(self.options.get("grouping") or "on").lower()
        if value not in ("on", "off"):
            from anypart.errors import InvalidArgument

            raise InvalidArgument(f"grouping must be on or off, not {value!r}", field="grouping")
        return value == "on"

    def weights_present(self) -> bool:
        from anypart.lite.head_files import weights_present  # torch-free (the model catalogue)

        return weights_present(self.options.get("local_dir"))

    def load(self) -> None:
        from anypart.lite.partnet import PartModel, shared_head

        if self.prompt_words not in PROMPT_WORDS:
            from anypart.errors import InvalidArgument

            raise InvalidArgument(f"prompt_words must be one of {', '.join(PROMPT_WORDS)}, not {self.prompt_words!r}",
                                  field="prompt_words")

        snap, _ = self.prompt_snap, self.grouping  # an unknown value of either fails here, before serving
        self.model = shared_head(PartModel, self.options.get("local_dir"), self.threads)
        if snap is not None:
            self.model.vocabulary()  # a card without its training prompts fails here, before serving
        self.loaded = True

    def warmup(self) -> None:
        self.segment(np.zeros((64, 64, 3), np.uint8), "handle", "mug", np.full((64, 64), 0.5, np.float32))

    def segment(self, crop: np.ndarray, part: str, object_: str = "", depth: np.ndarray | None = None):
        readings = prompt_readings(part, object_, self.prompt_words, self.model.reads)
        # read by the part word alone though the request named its object: that reading's own calibrated gate
        alone = readings == [part] and bool(without_colours(object_).strip())
        mask, score, passed = self.model.segment(crop, depth, readings,
                                                 min_score=self.model.min_score_part_word if alone else None,
                                                 snap=self.prompt_snap, grouping=self.grouping)
        if not passed:
            return mask, lite.GUESS_SCALE * score
        return mask, score

    def describe(self) -> dict:
        from anypart.lite.partnet import part_weights_sha256

        d = super().describe()
        if self.loaded:
            d["weights_sha256"] = self.model.sha256
        elif self.weights_present():
            d["weights_sha256"] = part_weights_sha256(self.options.get("local_dir"))
        return d
