"""Generate the Python gRPC code and mypy stubs from protos/ into anypart/v1/.

Run at setup (``make proto``); the output is never edited by hand and not committed.
"""
from __future__ import annotations

import os
import pathlib
import sys

from grpc_tools import protoc

ROOT = pathlib.Path(__file__).resolve().parent.parent


def main() -> int:
    protos = sorted((ROOT / "protos").rglob("*.proto"))
    out = ROOT / "anypart" / "v1"
    out.mkdir(parents=True, exist_ok=True)
    include = pathlib.Path(protoc.__file__).parent / "_proto"
    args = [
        "protoc",
        f"-I{ROOT / 'protos'}",
        f"-I{include}",
        f"--python_out={ROOT}",
        f"--grpc_python_out={ROOT}",
        f"--mypy_out={ROOT}",
        f"--mypy_grpc_out={ROOT}",
        *[str(p) for p in protos],
    ]
    # the mypy plugins live beside this interpreter
    os.environ["PATH"] = str(pathlib.Path(sys.executable).parent) + os.pathsep + os.environ.get("PATH", "")
    rc = protoc.main(args)
    if rc != 0:
        return rc
    (out / "__init__.py").write_text('"""Generated from protos/anypart/v1 by scripts/gen_protos.py: do not edit."""\n')
    print(f"generated {len(protos)} protos into {out.relative_to(ROOT)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
