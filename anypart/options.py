"""The options of a grasp request: one type with its defaults and limits, read by the SDK, the orchestrator and
the grasp service alike (each proto message's zero values mean these defaults).

``anypart.v1.GraspPartOptions`` (a GraspPart request) carries every field; ``anypart.v1.GraspOptions`` (the
grasp service's PredictGrasps) the three the grasp stage reads: ``top_k``, ``mode`` and ``seed``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

from anypart.v1 import anypart_pb2, common_pb2, grasp_pb2

DEFAULT_TOP_K = 10  # grasps returned when a request says 0
MAX_TOP_K = 100  # the most grasps a request may ask for (more is INVALID_ARGUMENT)
MAX_BOX_FALLBACKS = 4  # the most further boxes a request may have segmented when the first one's part is empty
DEFAULT_DETECTION_THRESHOLD = 0.05  # detections scoring below this are not used (a request's 0 means this)
MAX_SEED = 2**64 - 1  # the sampling seed's range: any uint64 (numpy's generators take it)
MODES = (common_pb2.CONDITIONING_MODE_UNSPECIFIED, common_pb2.CONDITIONING_MODE_MASK,
         common_pb2.CONDITIONING_MODE_POST_FILTER)  # the ConditioningMode values a request may carry


@dataclass(frozen=True)
class GraspOptions:
    """A request's options as typed values, with the defaults filled in."""

    top_k: int = DEFAULT_TOP_K  # grasps returned, 1 .. MAX_TOP_K
    mode: int = common_pb2.CONDITIONING_MODE_UNSPECIFIED  # ConditioningMode: unspecified (= mask), mask, post-filter
    seed: int = 0  # the grasp sampler's seed (a uint64): the same request and seed give the same grasps
    detection_threshold: float = DEFAULT_DETECTION_THRESHOLD  # boxes scoring below this are dropped, in [0, 1]
    box_fallbacks: int = 0  # further boxes tried when the part is empty on the first, 0 .. MAX_BOX_FALLBACKS
    mask_encoding: int = common_pb2.MASK_ENCODING_RLE  # how a response's part mask is encoded
    grasp_backend: str = ""  # the grasp backend the caller expects ("" = any)

    def violations(self, prefix: str = "options") -> list[tuple[str, str]]:
        """(field, why) for every value outside its limits; empty when the options are valid."""
        bad = []
        if not 1 <= self.top_k <= MAX_TOP_K:
            bad.append((f"{prefix}.top_k", f"1 to {MAX_TOP_K} grasps (0: {DEFAULT_TOP_K}), got {self.top_k}"))
        if self.mode not in MODES:
            bad.append((f"{prefix}.mode", f"not a ConditioningMode: {self.mode}"))
        if not 0 <= self.seed <= MAX_SEED:
            bad.append((f"{prefix}.seed", f"must lie in [0, 2^64), got {self.seed}"))
        if not (math.isfinite(self.detection_threshold) and 0.0 <= self.detection_threshold <= 1.0):
            bad.append((f"{prefix}.detection_threshold", f"must be in [0, 1] (0: {DEFAULT_DETECTION_THRESHOLD}), "
                                                         f"got {self.detection_threshold!r}"))
        if not 0 <= self.box_fallbacks <= MAX_BOX_FALLBACKS:
            bad.append((f"{prefix}.box_fallbacks", f"at most {MAX_BOX_FALLBACKS} further boxes, got {self.box_fallbacks}"))
        if self.mask_encoding not in (common_pb2.MASK_ENCODING_RAW, common_pb2.MASK_ENCODING_PNG,
                                      common_pb2.MASK_ENCODING_RLE):
            bad.append((f"{prefix}.mask_encoding", f"not a MaskEncoding: {self.mask_encoding}"))
        if len(self.grasp_backend) > 100:
            bad.append((f"{prefix}.grasp_backend", f"a backend name of at most 100 characters, got "
                                                   f"{len(self.grasp_backend)}"))
        return bad

    def validate(self, prefix: str = "options") -> "GraspOptions":
        """The options themselves, or InvalidArgument naming every field outside its limits."""
        bad = self.violations(prefix)
        if bad:
            from anypart.errors import InvalidArgument

            raise InvalidArgument(bad)
        return self

    @classmethod
    def from_proto(cls, o, prefix: str = "options") -> "GraspOptions":
        """A GraspPartOptions or GraspOptions message, zeros read as the defaults, validated (InvalidArgument
        names the field)."""
        has = o.DESCRIPTOR.fields_by_name
        return cls(top_k=int(o.top_k) or DEFAULT_TOP_K, mode=int(o.mode), seed=int(o.seed),
                   detection_threshold=float(o.detection_threshold) or DEFAULT_DETECTION_THRESHOLD
                   if "detection_threshold" in has else DEFAULT_DETECTION_THRESHOLD,
                   box_fallbacks=int(o.box_fallbacks) if "box_fallbacks" in has else 0,
                   mask_encoding=int(o.mask_encoding) or common_pb2.MASK_ENCODING_RLE
                   if "mask_encoding" in has else common_pb2.MASK_ENCODING_RLE,
                   grasp_backend=str(o.grasp_backend) if "grasp_backend" in has else "").validate(prefix)

    def part_proto(self) -> anypart_pb2.GraspPartOptions:
        """The options as a GraspPart request carries them."""
        # the default threshold travels as 0 (a float32 0.05 would arrive as 0.0500000007, and a server's own
        # default applies)
        thr = 0.0 if self.detection_threshold == DEFAULT_DETECTION_THRESHOLD else self.detection_threshold
        return anypart_pb2.GraspPartOptions(top_k=self.top_k, mode=self.mode, seed=self.seed, detection_threshold=thr,
                                            box_fallbacks=self.box_fallbacks, mask_encoding=self.mask_encoding,
                                            grasp_backend=self.grasp_backend)

    def grasp_proto(self) -> grasp_pb2.GraspOptions:
        """What the grasp service is asked for besides the mask (top_k, mode, seed)."""
        return grasp_pb2.GraspOptions(top_k=self.top_k, mode=self.mode, seed=self.seed)
