"""The frame that crashed the grasp server (issue 12); it lives with the robustness benchmark."""
from __future__ import annotations

from anypart.bench.robustness import plane_and_box as _frame


def plane_and_box(**kw):
    """(depth, K, box-top mask) of the crash frame."""
    _, depth, K, top = _frame(**kw)
    return depth, K, top
