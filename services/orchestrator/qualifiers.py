"""Which detection an instruction means: qualifiers against the boxes, and ambiguity as an error naming them.

Boxes come sorted by score. Duplicates (IoU above ``DUPLICATE_IOU``) are one object; qualifiers choose among
the boxes scoring at least ``QUALIFIER_RATIO`` of the best. Qualifiers, in the camera image (the caller's
left when it looks along the camera; no robot frame is needed): ``left`` / ``right`` by the box centre's column, ``nearest`` /
``farthest`` by the median valid depth inside the box, ``biggest`` / ``smallest`` by the box's area in
square metres at that depth (pixels x depth^2), ``first`` / ``second`` / ``third`` from left to right.
A free instruction without a qualifier whose object fits several distinct boxes scoring at least
``AMBIGUITY_RATIO`` of the best is ambiguous: FAILED_PRECONDITION naming the boxes, never a silent guess.
"""
from __future__ import annotations

import numpy as np

from anypart.detection import Detection
from anypart.errors import FailedPrecondition
from anypart.geometry import box_iou

DUPLICATE_IOU = 0.5  # boxes overlapping more than this are one object
AMBIGUITY_RATIO = 0.8  # a second box scoring at least this share of the best makes "the mug" ambiguous
QUALIFIER_RATIO = 0.5  # qualifiers choose among boxes scoring at least this share of the best (not every faint box)
ORDINALS = {"first": 0, "second": 1, "third": 2}


class AmbiguousObject(FailedPrecondition):
    """Several detections fit an instruction's object and nothing in it tells them apart."""

    def __init__(self, phrase: str, boxes: list[Detection]):
        self.boxes = boxes
        listed = "; ".join(f"box ({', '.join(f'{v:.0f}' for v in b.box)}) score {b.score:.2f}" for b in boxes[:6])
        super().__init__(f"{len(boxes)} objects fit {phrase!r}: {listed}. Say which: left / right, nearest / "
                         f"farthest, biggest / smallest, first / second, or a colour", reason="AMBIGUOUS_OBJECT",
                         metadata={"candidates": str(len(boxes))})


def distinct(boxes: list[Detection]) -> list[Detection]:
    """Boxes (best first) without duplicates of a better one."""
    kept: list[Detection] = []
    for b in boxes:
        if all(box_iou(b.box, k.box) <= DUPLICATE_IOU for k in kept):
            kept.append(b)
    return kept


def _median_depth(depth: np.ndarray | None, box) -> float:
    if depth is None:
        return float("nan")
    x0, y0, x1, y1 = (int(round(v)) for v in box)
    d = depth[max(y0, 0):max(y1, y0 + 1), max(x0, 0):max(x1, x0 + 1)]
    d = d[d > 0]
    return float(np.median(d)) if d.size else float("nan")


def select(boxes: list[Detection], qualifiers: tuple[str, ...], free_text: bool, phrase: str,
           depth: np.ndarray | None = None) -> tuple[list[Detection], int]:
    """The boxes to try (the chosen one alone when an instruction decides) and its rank among ``boxes``."""
    if not boxes or (not qualifiers and not free_text):
        return boxes, 0
    cands = [b for b in distinct(boxes) if b.score >= QUALIFIER_RATIO * boxes[0].score]
    chosen = cands[0]
    q = next((q for q in qualifiers if q in ("left", "right", "nearest", "farthest", "biggest", "smallest", *ORDINALS)),
             None)
    if q is None:
        rivals = [b for b in cands if b.score >= AMBIGUITY_RATIO * cands[0].score]
        if len(rivals) > 1:
            raise AmbiguousObject(phrase, rivals)
    elif q in ORDINALS and ORDINALS[q] >= len(cands):
        raise FailedPrecondition(f"the {q} {phrase!r} was asked for, but {len(cands)} fit", reason="AMBIGUOUS_OBJECT")
    elif len(cands) > 1:
        cx = [(b.box[0] + b.box[2]) / 2 for b in cands]
        z = [_median_depth(depth, b.box) for b in cands]
        if q in ("nearest", "farthest") and any(zz != zz for zz in z):
            raise FailedPrecondition(f"{q} {phrase!r}: a candidate box has no valid depth to compare",
                                     reason="AMBIGUOUS_OBJECT")
        if q in ("biggest", "smallest") and any(zz != zz for zz in z):
            z = [1.0] * len(cands)  # without depth everywhere: compare pixel areas alone
        if q == "left":
            chosen = cands[int(np.argmin(cx))]
        elif q == "right":
            chosen = cands[int(np.argmax(cx))]
        elif q in ("nearest", "farthest", "biggest", "smallest"):
            if q in ("nearest", "farthest"):
                key = np.array(z)
            else:
                key = np.array([(b.box[2] - b.box[0]) * (b.box[3] - b.box[1]) * zz ** 2 for b, zz in zip(cands, z)])
            chosen = cands[int(np.argmin(key) if q in ("nearest", "smallest") else np.argmax(key))]
        else:
            chosen = cands[int(np.argsort(cx)[ORDINALS[q]])]
    return [chosen], boxes.index(chosen)
