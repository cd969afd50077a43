"""Progress that tells the truth: in a log (not a terminal) one line per N items with the count and an ETA, the
last item always reported; nothing with --quiet."""
from __future__ import annotations

import io

from rich.console import Console

import anypart.cli._common as common


def test_log_lines_report_counts_and_eta(monkeypatch):
    buf = io.StringIO()
    monkeypatch.setattr(common, "console", Console(file=buf, force_terminal=False, width=200))
    with common.progress(every=4) as prog:
        t = prog.add_task("antipodal trials", total=10)
        for _ in range(10):
            prog.advance(t)
    lines = buf.getvalue().strip().splitlines()
    assert lines[0].startswith("antipodal trials: 4/10") and "s left" in lines[0]
    assert lines[-1].startswith("antipodal trials: 10/10") and len(lines) == 3  # 4, 8 and the end


def test_quiet_prints_nothing(monkeypatch):
    buf = io.StringIO()
    monkeypatch.setattr(common, "console", Console(file=buf, force_terminal=False))
    with common.progress(quiet=True, every=1) as prog:
        t = prog.add_task("x", total=3)
        for _ in range(3):
            prog.advance(t)
    assert buf.getvalue() == ""
