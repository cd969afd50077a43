"""Each server's thread budget: how many threads its own compute may use, set once at start.

Four servers share the machine (two cores here), so each one decides what it runs in parallel instead of every
library taking every core:

- ``compute``: threads for a model's own parallel work: torch's intra-op pool (Contact-GraspNet, lite, the HF
  models) and the KD-tree queries of scene preparation and Contact-GraspNet's grouping. Default: the backend's
  ``preferred_threads`` where it names one (``lite``: 1), else the CPUs this process may run on
  (``os.sched_getaffinity``) for the model servers; 1 for the orchestrator (it does no maths).
  ``anypart serve --threads N`` or ``ANYPART_THREADS`` overrides it.
- ``blas``: numpy / scipy BLAS (OpenBLAS) threads, always 1: their calls here are small matrices, where a second
  thread costs more than it gives, and a BLAS pool that shares a core with another busy process stalls every
  call on its slower thread (docs/benchmarks.md, Latency).

gRPC's own threads (the completion-queue poller) and the one model thread per server (``serving.model``) are
not counted: they wait rather than compute.
"""
from __future__ import annotations

import os
import threading
from dataclasses import dataclass

_compute_threads: int | None = None
_blas_limiter = None  # threadpoolctl's limiter, kept alive while the process runs


def available_cpus() -> int:
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except AttributeError:  # not Linux
        return max(1, os.cpu_count() or 1)


@dataclass(frozen=True)
class ThreadBudget:
    compute: int  # threads for the model's own parallel work (torch intra-op, KD-tree queries)
    blas: int = 1  # numpy/scipy BLAS threads (small matrices: 1)

    @classmethod
    def for_service(cls, service: str, threads: int | None = None, preferred: int | None = None) -> "ThreadBudget":
        """``threads`` (or ANYPART_THREADS) when given, else the backend's ``preferred`` count (at most the CPUs
        there are), else the service's default (module docstring)."""
        env = os.environ.get("ANYPART_THREADS", "").strip()
        if env and not env.isdigit():
            raise ValueError(f"ANYPART_THREADS must be a positive integer (got {env[:20]!r})")
        n = threads or (int(env) if env else None)
        if n is None and preferred:
            n = min(int(preferred), available_cpus())
        if n is None:
            n = 1 if service == "orchestrator" else available_cpus()
        if n < 1:
            raise ValueError(f"threads must be >= 1 (got {n})")
        return cls(compute=int(n))


def set_blas_environment(blas: int = ThreadBudget.blas) -> None:
    """BLAS thread counts for the libraries this process loads from now on. Call it before any thread exists
    (before the gRPC server is built): changing the environment while other threads read it is not safe in C."""
    for var in ("OPENBLAS_NUM_THREADS", "MKL_NUM_THREADS"):
        os.environ[var] = str(blas)


def apply(budget: ThreadBudget) -> None:
    """Set the budget for this process: the BLAS pools of the libraries loaded so far (threadpoolctl; the ones
    loaded later read :func:`set_blas_environment`'s variables), torch's intra-op threads when torch is loaded,
    and :func:`compute_threads` for the KD-tree queries. Changes no environment variable (threads may run)."""
    global _compute_threads, _blas_limiter
    _compute_threads = budget.compute
    try:
        from threadpoolctl import threadpool_limits

        _blas_limiter = threadpool_limits(limits=budget.blas, user_api="blas")  # libraries already loaded
    except ImportError:  # the orchestrator's image has no threadpoolctl: it loads no BLAS-heavy code
        pass
    import sys

    if "torch" in sys.modules:
        sys.modules["torch"].set_num_threads(budget.compute)


def compute_threads() -> int:
    """Threads for this process's own parallel work (``workers=`` of a KD-tree query): the budget once applied,
    else every CPU this process may run on."""
    return _compute_threads or available_cpus()


_POOL = None  # the worker threads of to_thread_to_end (created at first use)
POOL_WORKERS = 4  # frame decoding and copying: bounded work, a few at a time


_POOL_LOCK = threading.Lock()


def _pool():
    global _POOL
    with _POOL_LOCK:  # one pool, whichever thread asks first
        if _POOL is None:
            import concurrent.futures as cf

            _POOL = cf.ThreadPoolExecutor(POOL_WORKERS, thread_name_prefix="anypart-frame")
        return _POOL


async def to_thread_to_end(fn, *args, cleanup=None, **kwargs):
    """``fn(*args, **kwargs)`` in a worker thread, as ``asyncio.to_thread``, except that a caller cancelled
    meanwhile (its deadline, its client gone) stays until the work has ended: the call's concurrency slot is
    held while its thread runs, so short-deadline requests cannot leave uncounted work behind. Work still queued
    when the call is cancelled never starts. ``cleanup(result)`` runs when a result arrives for a call that
    was cancelled (a shared-memory frame written for nobody is removed)."""
    import asyncio
    import contextvars
    import functools

    ctx = contextvars.copy_context()
    cfut = _pool().submit(ctx.run, functools.partial(fn, *args, **kwargs))
    fut = asyncio.wrap_future(cfut)
    try:
        return await asyncio.shield(fut)
    except asyncio.CancelledError:
        if cfut.cancel():  # still queued: it never starts
            raise
        while not fut.done():
            try:
                await asyncio.shield(fut)
            except asyncio.CancelledError:
                continue  # cancelled again: still wait for the thread
            except Exception:
                break
        if not fut.cancelled() and fut.exception() is None and cleanup is not None:
            cleanup(fut.result())
        raise
