"""What every command module shares: the console for progress and messages (stderr; results go to stdout), and
progress that tells the truth in a terminal and in a log alike."""
from __future__ import annotations

import time
from contextlib import contextmanager

from rich.console import Console

console = Console(stderr=True)


class _LogLines:
    """Progress for logs (not a terminal): one line every ``every`` items and at the end, with count and ETA."""

    def __init__(self, out: Console, every: int):
        self.out, self.every = out, max(1, every)
        self.tasks: dict[int, dict] = {}

    def add_task(self, description: str, total: int | None = None, completed: int = 0) -> int:
        tid = len(self.tasks)
        self.tasks[tid] = {"d": description, "total": total, "done": completed, "start": completed,
                           "t0": time.monotonic(), "last": completed}
        return tid

    def update(self, tid: int, completed: int | None = None, total: int | None = None,
               description: str | None = None, advance: int = 0) -> None:
        t = self.tasks[tid]
        if total is not None:
            t["total"] = total
        if description is not None:
            t["d"] = description
        t["done"] = completed if completed is not None else t["done"] + advance
        if t["done"] - t["last"] >= self.every or (t["total"] and t["done"] >= t["total"] and t["last"] < t["done"]):
            t["last"] = t["done"]
            rate = (t["done"] - t["start"]) / max(time.monotonic() - t["t0"], 1e-9)
            left = "" if not t["total"] or rate <= 0 else f", about {(t['total'] - t['done']) / rate:.0f} s left"
            self.out.print(f"{t['d']}: {t['done']}/{t['total'] or '?'}{left}", highlight=False)

    def advance(self, tid: int, n: int = 1) -> None:
        self.update(tid, advance=n)


@contextmanager
def progress(quiet: bool = False, every: int = 10):
    """Rich bars with counts, elapsed time and ETA in a terminal; one line per ``every`` items otherwise;
    nothing with ``quiet``. Yields an object with ``add_task``, ``update`` and ``advance``."""
    if quiet:
        yield _LogLines(Console(quiet=True), every)
        return
    if not console.is_terminal:
        yield _LogLines(console, every)
        return
    from rich.progress import BarColumn, MofNCompleteColumn, Progress, TextColumn, TimeElapsedColumn, TimeRemainingColumn

    with Progress(TextColumn("{task.description}"), BarColumn(), MofNCompleteColumn(), TimeElapsedColumn(),
                  TimeRemainingColumn(), console=console, transient=False) as prog:
        yield prog
