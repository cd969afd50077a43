"""Exit 0 when a server answers SERVING on the gRPC health protocol (container health checks).

    python -m anypart.cluster.healthcheck [--tls-ca CERT.pem [--server-name NAME]] 127.0.0.1:50052 [service]

With ``--tls-ca`` the check speaks TLS (the server's certificate, or its CA, as the root), so a server that
serves TLS only is checked the same way as one in plaintext.
"""
from __future__ import annotations

import argparse
import sys

from anypart.services import check_address, default_address


def main(argv: list[str]) -> int:
    ap = argparse.ArgumentParser(prog="python -m anypart.cluster.healthcheck")
    ap.add_argument("address", nargs="?", default=default_address("orchestrator"))
    ap.add_argument("service", nargs="?", default="")
    ap.add_argument("--tls-ca", help="PEM root certificate: check over TLS")
    ap.add_argument("--server-name", default="localhost", help="with --tls-ca: the name the certificate must carry")
    a = ap.parse_args(argv[1:])
    root = open(a.tls_ca, "rb").read() if a.tls_ca else None
    status = check_address(a.address, a.service, timeout=3.0, tls_root_cert=root, server_name=a.server_name)
    print(f"{a.address}: {status}", file=sys.stdout if status == "SERVING" else sys.stderr)
    return 0 if status == "SERVING" else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
