"""Server configuration, from arguments and ``ANYPART_*`` environment variables."""
from __future__ import annotations

import os
from dataclasses import dataclass, field

# 1280x720 RGB (2.76 MB) + float32 depth (3.69 MB) + mask and framing: 16 MiB leaves room.
DEFAULT_MAX_MESSAGE_BYTES = 16 * 1024 * 1024


def _env(name: str, default: str = "") -> str:
    return os.environ.get(f"ANYPART_{name}", default)


@dataclass
class ServerConfig:
    host: str = "127.0.0.1"  # internal services bind loopback unless told otherwise
    port: int = 0  # 0: pick a free port (tests)
    max_message_bytes: int = DEFAULT_MAX_MESSAGE_BYTES
    max_concurrency: int = 8  # in-flight RPCs before RESOURCE_EXHAUSTED
    token: str | None = None  # bearer token required on every non-health RPC when set
    tls_cert: str | None = None  # PEM files: serve TLS when both are set
    tls_key: str | None = None
    metrics_port: int | None = None  # Prometheus /metrics on 127.0.0.1 when set
    loopback_port: int | None = None  # also plaintext on 127.0.0.1:this, beside TLS (in-pod probes; ANYPART_LOOPBACK_PORT)
    grace_s: float = 5.0  # graceful-shutdown grace period, seconds
    reflection: bool = True  # gRPC server reflection (ANYPART_REFLECTION=0 turns it off)
    reuse_port: bool = False  # SO_REUSEPORT: only for replicas that share a port on purpose (ANYPART_REUSE_PORT=1)
    allow_insecure_token: bool = False  # accept a token over plaintext on a non-loopback address (ANYPART_ALLOW_INSECURE_TOKEN=1)
    allow_no_auth: bool = False  # serve a non-loopback address without a token (ANYPART_ALLOW_NO_AUTH=1): refused otherwise
    extra_options: list[tuple[str, int]] = field(default_factory=list)

    @classmethod
    def from_env(cls, **overrides) -> "ServerConfig":
        cfg = cls(
            host=_env("HOST", "127.0.0.1"),
            max_message_bytes=int(_env("MAX_MESSAGE_BYTES", str(DEFAULT_MAX_MESSAGE_BYTES))),
            max_concurrency=int(_env("MAX_CONCURRENCY", "8")),
            token=_env("TOKEN") or None,
            tls_cert=_env("TLS_CERT") or None,
            tls_key=_env("TLS_KEY") or None,
            reflection=_env("REFLECTION", "1") != "0",
            reuse_port=_env("REUSE_PORT", "0") == "1",
            allow_insecure_token=_env("ALLOW_INSECURE_TOKEN", "0") == "1",
            allow_no_auth=_env("ALLOW_NO_AUTH", "0") == "1",
        )
        lp = _env("LOOPBACK_PORT")
        if lp:
            cfg.loopback_port = int(lp)
        mp = _env("METRICS_PORT")
        if mp:
            cfg.metrics_port = int(mp)
        for k, v in overrides.items():
            if v is not None:
                setattr(cfg, k, v)
        return cfg

    def grpc_options(self) -> list[tuple[str, int]]:
        return [
            ("grpc.max_receive_message_length", self.max_message_bytes),
            ("grpc.max_send_message_length", self.max_message_bytes),
            # gRPC sets SO_REUSEPORT by default: a second cluster could then bind our port silently
            ("grpc.so_reuseport", 1 if self.reuse_port else 0),
            *self.extra_options,
        ]

    def validate(self) -> "ServerConfig":
        """Refuse to serve beyond loopback without a bearer token, and a token in plaintext beyond loopback (it
        would travel readable), unless each is allowed explicitly."""
        loopback = self.host in ("127.0.0.1", "localhost", "::1", "[::1]")
        if not self.token and not loopback and not self.allow_no_auth:
            raise ValueError(f"serving {self.host} without a token: set ANYPART_TOKEN (e.g. `anypart tokens`), or "
                             "ANYPART_ALLOW_NO_AUTH=1 to serve an untrusted network without authentication")
        if self.token and not loopback and not (self.tls_cert and self.tls_key) and not self.allow_insecure_token:
            raise ValueError(f"a token on {self.host} needs TLS (--tls-cert/--tls-key); set "
                             "ANYPART_ALLOW_INSECURE_TOKEN=1 to accept plaintext on a trusted network")
        return self


def channel_options(max_message_bytes: int = DEFAULT_MAX_MESSAGE_BYTES, *, round_robin: bool = True,
                    retry_unavailable: bool = True, service: str | None = None) -> list[tuple[str, object]]:
    """Client channel options: message limits, round-robin over resolved replicas, and a retry policy
    that sends a request that met UNAVAILABLE to another replica."""
    import json

    opts: list[tuple[str, object]] = [
        ("grpc.max_receive_message_length", max_message_bytes),
        ("grpc.max_send_message_length", max_message_bytes),
        ("grpc.enable_retries", 1),
    ]
    cfg: dict = {}
    if round_robin:
        cfg["loadBalancingConfig"] = [{"round_robin": {}}]
    if retry_unavailable:
        cfg["methodConfig"] = [{
            "name": [{"service": service}] if service else [{}],
            "retryPolicy": {
                "maxAttempts": 3,
                "initialBackoff": "0.05s",
                "maxBackoff": "0.5s",
                "backoffMultiplier": 2,
                "retryableStatusCodes": ["UNAVAILABLE"],
            },
        }]
    if cfg:
        opts.append(("grpc.service_config", json.dumps(cfg)))
    return opts
