"""Allocator settings (anypart.serving.memory): what a server's tune_allocator() changes, and when it leaves glibc alone."""
from __future__ import annotations

import json
import subprocess
import sys

import pytest

pytestmark = pytest.mark.skipif(not sys.platform.startswith("linux"), reason="glibc's mallopt")

# In a fresh process: allocate and free a 4 MiB block, then report how many bytes glibc holds in mmapped blocks
# while a second 4 MiB block is live. With glibc's defaults (mmap threshold 128 KiB) the block is its own
# mapping, faulted in afresh each time; after tune_allocator() it comes from the heap.
_PROBE = r"""
import ctypes, json, sys
from anypart.serving.memory import tune_allocator
settings = tune_allocator() if sys.argv[1] == "tuned" else None
class MallInfo2(ctypes.Structure):
    _fields_ = [(n, ctypes.c_size_t) for n in ("arena", "ordblks", "smblks", "hblks", "hblkhd", "usmblks",
                                                "fsmblks", "uordblks", "fordblks", "keepcost")]
libc = ctypes.CDLL("libc.so.6")
libc.mallinfo2.restype = MallInfo2
libc.malloc.restype, libc.malloc.argtypes = ctypes.c_void_p, (ctypes.c_size_t,)
libc.free.argtypes = (ctypes.c_void_p,)
before = libc.mallinfo2().hblkhd
p = libc.malloc(4 << 20)
mapped = libc.mallinfo2().hblkhd - before
libc.free(p)
print(json.dumps({"mapped": mapped, "applied": bool(settings and settings.applied),
                  "reason": settings.reason if settings else ""}))
"""


def _probe(mode: str, **env) -> dict:
    import os

    e = {k: v for k, v in os.environ.items() if not k.startswith(("MALLOC_", "GLIBC_TUNABLES", "ANYPART_MALLOC"))}
    out = subprocess.run([sys.executable, "-c", _PROBE, mode], capture_output=True, text=True, timeout=60,
                         env={**e, **env}, check=True)
    return json.loads(out.stdout)


def test_tuned_process_takes_request_sized_arrays_from_the_heap():
    default, tuned = _probe("default"), _probe("tuned")
    assert default["mapped"] >= 4 << 20  # glibc's default: a 4 MiB block is its own mapping
    assert tuned["applied"] and tuned["mapped"] == 0, tuned
    assert "mmap threshold 32 MiB" in tuned["reason"]


def test_operator_settings_and_the_switch_are_left_alone():
    by_operator = _probe("tuned", MALLOC_TRIM_THRESHOLD_="1048576")
    assert not by_operator["applied"] and "MALLOC_TRIM_THRESHOLD_" in by_operator["reason"]
    assert by_operator["mapped"] >= 4 << 20  # the operator's environment, not ours
    off = _probe("tuned", ANYPART_MALLOC_TUNING="0")
    assert not off["applied"] and off["mapped"] >= 4 << 20
