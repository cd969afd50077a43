"""Regenerate the docs' pictures of a 3D view and a trial report: python scripts/docs_pictures.py

Runs a short trial set on seed-2 variants (a local cluster, ground-truth masks, every trial viewed),
then photographs the first trial's 3D view and the report with Debian's headless chromium (network off).
"""
from __future__ import annotations

import glob
import json
import os
import shutil
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
OUT = os.path.join(ROOT, "out", "docs_pictures")


def shot(url: str, path: str, size: str) -> None:
    chromium = shutil.which("chromium") or shutil.which("chromium-browser")
    if chromium is None:
        sys.exit("needs Debian's chromium (apt-get install chromium)")
    subprocess.run([chromium, "--headless", "--no-sandbox", "--disable-gpu", "--enable-unsafe-swiftshader",
                    "--use-angle=swiftshader", "--hide-scrollbars", f"--window-size={size}", "--proxy-server=127.0.0.1:9",
                    "--virtual-time-budget=15000", f"--screenshot={path}", url], check=True, capture_output=True)
    print(path)


def main() -> None:
    subprocess.run([sys.executable, "-m", "anypart", "sim", "trials", "--variants", "1", "--variant-seed", "2",
                    "--scenes", "both", "--only", "single/*mug/handle/+45/0,single/*spatula/flipper/*,multi/0/*",
                    "--multi-scenes", "1", "--view3d", "all", "--out-dir", OUT, "--quiet"], check=True)
    recs = [json.loads(x) for f in glob.glob(os.path.join(OUT, "trials_*.jsonl")) for x in open(f)]
    viewed = [r for r in recs if r["images"].get("view3d")]
    view = next((r for r in viewed if r["scene"] == "multi"), viewed[0])["images"]["view3d"]
    shot(f"file://{os.path.abspath(view)}", os.path.join(ROOT, "docs", "view3d.png"), "1000,700")
    shot(f"file://{os.path.join(OUT, 'report.html')}", os.path.join(ROOT, "docs", "report.png"), "1000,1400")


if __name__ == "__main__":
    main()
