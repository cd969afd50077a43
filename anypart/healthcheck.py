"""Exit 0 when a server answers SERVING on the gRPC health protocol (container health checks).

    python -m anypart.healthcheck 127.0.0.1:50052 [service]
"""
from __future__ import annotations

import sys

from anypart.services import check_address, default_address


def main(argv: list[str]) -> int:
    addr = argv[1] if len(argv) > 1 else default_address("orchestrator")
    service = argv[2] if len(argv) > 2 else ""
    status = check_address(addr, service, timeout=3.0)
    print(f"{addr}: {status}", file=sys.stdout if status == "SERVING" else sys.stderr)
    return 0 if status == "SERVING" else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
