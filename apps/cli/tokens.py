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

DEFAULT_ENV = pathlib.Path("deploy") / ".env"  # relative to where it runs: the checkout's root (compose's deploy/)
DEFAULT_TLS = pathlib.Path("deploy") / "tls"  # compose.tls.yaml's default ANYPART_TLS_DIR (./tls beside the compose files)
CONTAINER_UID = 10001  # the images' user (deploy/docker/base.Dockerfile)
TOKEN_BYTES = 24  # 192 random bits per token, hex-encoded (48 characters)


def write_env(path: pathlib.Path, force: bool = False) -> tuple[dict[str, str], str]:
    """Give a compose env file ANYPART_TOKEN and ANYPART_INTERNAL_TOKEN (fresh, random), readable by its owner only:
    tokens already there are kept unless ``force``; every other line of the file is kept. Returns the tokens and
    what was done ("kept", "added" or "replaced")."""
    names = ("ANYPART_TOKEN", "ANYPART_INTERNAL_TOKEN")
    lines = path.read_text().splitlines() if path.exists() else []
    found = {k: v for k, _, v in (l.partition("=") for l in lines if "=" in l and not l.lstrip().startswith("#"))
             if k.strip() in names}
    if set(names) <= set(found) and not force:
        return {k: found[k] for k in names}, "kept"
    tokens = {k: secrets.token_hex(TOKEN_BYTES) for k in names}
    kept = [l for l in lines if l.partition("=")[0].strip() not in names]
    if not lines:
        kept = ["# written by `anypart tokens`: callers of the public port send ANYPART_TOKEN as",
                "# 'authorization: Bearer <token>'; only the orchestrator holds ANYPART_INTERNAL_TOKEN"]
    path.parent.mkdir(parents=True, exist_ok=True)
    tmp = path.with_name(path.name + ".tmp")
    fd = os.open(tmp, os.O_WRONLY | os.O_CREAT | os.O_TRUNC, 0o600)
    with os.fdopen(fd, "w") as f:
        f.write("\n".join(kept + [f"{k}={v}" for k, v in tokens.items()]) + "\n")
    os.replace(tmp, path)
    os.chmod(path, 0o600)
    return tokens, "replaced" if found else "added"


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
    # the container's user (uid 10001) must read the key through the read-only mount: give it to that user when
    # this runs as root, else leave it to the owner (chown 10001 it before `compose up`)
    os.chmod(key, 0o600)
    if os.geteuid() == 0:
        os.chown(key, CONTAINER_UID, -1)
    return crt, key


def tokens_cmd(env_file: Optional[str] = typer.Option(None, help=f"default: {DEFAULT_ENV} (run from the checkout's root)"),
               force: bool = typer.Option(False, "--force", help="replace tokens already there"),
               tls: bool = typer.Option(False, "--tls", help="also write a self-signed server.crt / server.key"),
               tls_dir: str = typer.Option(str(DEFAULT_TLS), help="with --tls: where (compose.tls.yaml's default)")):
    """Generate the deployments' bearer tokens into deploy/.env (compose reads it; compose refuses to start
    without them)."""
    path = pathlib.Path(env_file) if env_file else DEFAULT_ENV
    if env_file is None and not path.parent.is_dir():
        raise typer.BadParameter(f"no {path.parent}/ here: run from the checkout's root or pass --env-file")
    _, done = write_env(path, force)
    console.print(f"{done} tokens in {path} (mode 600): callers send ANYPART_TOKEN as "
                  "'authorization: Bearer <token>' (anypart grasp reads ANYPART_TOKEN)")
    if tls:
        crt, key = write_tls(pathlib.Path(tls_dir))
        owner = "" if os.geteuid() == 0 else f" (chown {CONTAINER_UID} {key} so the container can read it)"
        console.print(f"wrote a self-signed {crt} and {key}{owner}: clients pass the certificate as their root")
