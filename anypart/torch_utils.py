"""Torch set-up shared by the model servers (imported only by backends that need torch)."""
from __future__ import annotations


def setup_torch(threads: int | None = None, device: str | None = None) -> str:
    """Flush denormals (random or tiny weights on CPU otherwise slow maths 2-8x), set the thread count,
    and pick the device: CUDA when present unless told otherwise."""
    import torch

    torch.set_flush_denormal(True)
    if threads:
        torch.set_num_threads(int(threads))
    if device in (None, "", "auto", "cuda"):
        if torch.cuda.is_available():
            return "cuda"
        if device == "cuda":
            raise RuntimeError("device cuda was asked for but torch sees no GPU")
    return "cpu"
