"""Each server's allocator settings: the arrays of one request are reused by the next, not mapped afresh.

A grasp request allocates and frees tens of arrays of 1-10 MB (a 640 x 480 frame's points, normals, voxel keys)
in worker threads. With glibc's defaults each of them is its own ``mmap`` (or the freed top of the heap is
returned to the kernel at once), so every request page-faults its arrays in again, and a served call costs more
CPU than the same call in a plain process. Keeping freed memory in the process (a fixed mmap threshold of 32 MiB,
glibc's largest, and a trim threshold of 256 MiB) removes that difference. The benchmark's figures, on and off:
``docs/results/bench/latency.json`` and ``latency_ablation.json`` (docs/benchmarks.md, Latency).

The price: a server's resident memory stays near its peak between requests instead of falling back (the peak
itself, ``VmHWM`` in the benchmarks' JSON, is what bounds it). The standard glibc variables
(``MALLOC_MMAP_THRESHOLD_``, ``MALLOC_TRIM_THRESHOLD_``, ``GLIBC_TUNABLES``) take precedence when an operator
sets them; ``ANYPART_MALLOC_TUNING=0`` leaves glibc's defaults. On a libc other than glibc nothing is changed.
"""
from __future__ import annotations

import ctypes
import ctypes.util
import os
from dataclasses import dataclass

M_TRIM_THRESHOLD = -1  # glibc's mallopt parameter numbers (malloc.h)
M_MMAP_THRESHOLD = -3
MMAP_THRESHOLD_BYTES = 32 * 1024 * 1024  # allocations below this come from the heap (glibc's maximum, 64-bit)
TRIM_THRESHOLD_BYTES = 256 * 1024 * 1024  # freed memory at a heap's top kept up to this much
_OPERATOR_VARIABLES = ("MALLOC_MMAP_THRESHOLD_", "MALLOC_TRIM_THRESHOLD_", "GLIBC_TUNABLES")
# The orchestrator does no maths but holds whole frames: every frame-sized buffer is its own mapping, returned to
# the kernel when freed (a fixed threshold: glibc's dynamic one rises after the first large free, and then each
# worker thread's arena keeps a frame, so concurrent large frames would stay resident).
ORCHESTRATOR_MMAP_THRESHOLD_BYTES = 128 * 1024
ORCHESTRATOR_TRIM_THRESHOLD_BYTES = 128 * 1024


@dataclass(frozen=True)
class AllocatorSettings:
    applied: bool  # whether this process's allocator was changed
    reason: str  # what was done, or why not (for the start-up log)


def tune_allocator(mmap_threshold_bytes: int = MMAP_THRESHOLD_BYTES,
                   trim_threshold_bytes: int = TRIM_THRESHOLD_BYTES) -> AllocatorSettings:
    """Set glibc's mmap and trim thresholds for this process (module docstring); safe to call more than once."""
    if os.environ.get("ANYPART_MALLOC_TUNING", "1").strip() == "0":
        return AllocatorSettings(False, "glibc defaults (ANYPART_MALLOC_TUNING=0)")
    set_by_operator = [v for v in _OPERATOR_VARIABLES if v in os.environ]
    if set_by_operator:
        return AllocatorSettings(False, f"left to {', '.join(set_by_operator)}")
    try:
        libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
        mallopt = libc.mallopt
        libc.gnu_get_libc_version  # noqa: B018 (raises AttributeError when this libc is not glibc)
    except (OSError, AttributeError):
        return AllocatorSettings(False, "not glibc: allocator unchanged")
    mallopt.argtypes, mallopt.restype = (ctypes.c_int, ctypes.c_int), ctypes.c_int
    if not (mallopt(M_MMAP_THRESHOLD, mmap_threshold_bytes) and mallopt(M_TRIM_THRESHOLD, trim_threshold_bytes)):
        return AllocatorSettings(False, "glibc refused the thresholds: allocator unchanged")
    def size(n: int) -> str:
        return f"{n >> 20} MiB" if n >= 1 << 20 else f"{n >> 10} KiB"

    return AllocatorSettings(True, f"glibc mmap threshold {size(mmap_threshold_bytes)}, "
                                   f"trim threshold {size(trim_threshold_bytes)}")


def allocator_for(service: str) -> AllocatorSettings:
    """The settings of one server: the orchestrator returns frames to the kernel, the model servers keep their
    arrays (module docstring)."""
    if service == "orchestrator":
        return tune_allocator(ORCHESTRATOR_MMAP_THRESHOLD_BYTES, ORCHESTRATOR_TRIM_THRESHOLD_BYTES)
    return tune_allocator()
