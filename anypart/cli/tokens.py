"""`anypart tokens`: generate the bearer tokens (and optionally a self-signed TLS pair) the shipped deployments need."""
from __future__ import annotations

import os
import pathlib
import secrets
import shutil
import subprocess
from typing import Optional

import typer

from anypart.cli._common import console

DEFAULT_ENV = pathlib.Path(__file__).resolve().parents[2] / "deploy" / ".env"
TOKEN_BYTES = 24  # 192 random bits per token, hex-encoded (48 characters)


def write_env(path: pathlib.Path, force: bool = False) -> dict[str, str]:
    """Write ANYPART_TOKEN and ANYPART_INTERNAL_TOKEN (fresh, random) to a compose env file, readable by its owner
    only; an existing file is kept unless ``force``. Returns the variables written (or found)."""
    if path.exists() and not force:
        found = dict(l.split("=", 1) for l in path.read_text().splitlines() if "=" in l and not l.startswith("#"))
        if {"ANYPART_TOKEN", "ANYPART_INTERNAL_TOKEN"} <= set(found):
            return found
    tokens = {"ANYPART_TOKEN": secrets.token_hex(TOKEN_BYTES), "ANYPART_INTERNAL_TOKEN": secrets.token_hex(TOKEN_BYTES)}
    path.parent.mkdir(parents=True, exist_ok=True)
    fd = os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
    with os.fdopen(fd, "w") as f:
        f.write("# written by `anypart tokens`: callers of the public port send ANYPART_TOKEN as\n"
                "# 'authorization: Bearer <token>'; only the orchestrator holds ANYPART_INTERNAL_TOKEN\n")
        f.writelines(f"{k}={v}\n" for k, v in tokens.items())
    os.chmod(path, 0o600)
    return tokens


def write_tls(directory: pathlib.Path, days: int = 365) -> tuple[pathlib.Path, pathlib.Path]:
    """A self-signed server.crt / server.key for a first try of compose.tls.yaml (names: localhost, 127.0.0.1,
    orchestrator); use your own CA's certificate for anything else."""
    if shutil.which("openssl") is None:
        raise typer.BadParameter("--tls needs the openssl command")
    directory.mkdir(parents=True, exist_ok=True)
    crt, key = directory / "server.crt", directory / "server.key"
    subprocess.run(["openssl", "req", "-x509", "-newkey", "rsa:2048", "-nodes", "-sha256", "-days", str(days),
                    "-subj", "/CN=anypart-orchestrator", "-keyout", str(key), "-out", str(crt),
                    "-addext", "subjectAltName=DNS:localhost,DNS:orchestrator,IP:127.0.0.1"],
                   check=True, capture_output=True, timeout=60)
    os.chmod(key, 0o640)  # the container's user reads it through the read-only mount
    return crt, key


def tokens_cmd(env_file: Optional[str] = typer.Option(None, help=f"default: {DEFAULT_ENV}"),
               force: bool = typer.Option(False, "--force", help="replace tokens already there"),
               tls: Optional[str] = typer.Option(None, help="also write a self-signed server.crt / server.key here")):
    """Generate the deployments' bearer tokens into deploy/.env (compose reads it; compose refuses to start
    without them)."""
    path = pathlib.Path(env_file) if env_file else DEFAULT_ENV
    existed = path.exists()
    write_env(path, force)
    console.print(f"{'kept' if existed and not force else 'wrote'} tokens in {path} (mode 600): callers send "
                  "ANYPART_TOKEN as 'authorization: Bearer <token>' (anypart grasp reads ANYPART_TOKEN)")
    if tls:
        crt, key = write_tls(pathlib.Path(tls))
        console.print(f"wrote a self-signed {crt} and {key}: clients pass the certificate as their root")
