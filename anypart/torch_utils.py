"""Torch set-up shared by the model servers (imported only by backends that need torch)."""
from __future__ import annotations

import contextlib

_FLUSH_DENORMAL = False  # whether setup_torch turned flush-to-zero / denormals-are-zero on


@contextlib.contextmanager
def ieee_denormals():
    """Run a block with IEEE denormal handling even where setup_torch turned flush-denormal on.

    scipy's cKDTree must not run in flush-to-zero / denormals-are-zero mode: on exact planar
    clouds (a plane at z = 0 and a box top, as simulated and synthetic sensors produce) its tree
    build then recurses until the stack is exhausted and the process dies with SIGSEGV (issue 12).
    The mode is per thread; this turns it off for the block and back on after it.
    """
    if not _FLUSH_DENORMAL:
        yield
        return
    import torch

    torch.set_flush_denormal(False)
    try:
        yield
    finally:
        torch.set_flush_denormal(True)


def setup_torch(threads: int | None = None, device: str | None = None) -> str:
    """Flush denormals (random or tiny weights on CPU otherwise slow maths 2-8x), set the thread count,
    and pick the device: CUDA when present unless told otherwise."""
    import torch

    global _FLUSH_DENORMAL
    _FLUSH_DENORMAL = bool(torch.set_flush_denormal(True))
    if threads:
        torch.set_num_threads(int(threads))
    if device in (None, "", "auto", "cuda"):
        if torch.cuda.is_available():
            return "cuda"
        if device == "cuda":
            raise RuntimeError("device cuda was asked for but torch sees no GPU")
    return "cpu"
