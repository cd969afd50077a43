"""Typed errors that map to canonical gRPC status codes with rich details.

Servers raise these; the serving kit turns them into a ``google.rpc.Status`` with
``BadRequest`` field violations (INVALID_ARGUMENT) or ``ErrorInfo`` (the others), and
the client turns them back into the same exception types.
"""
from __future__ import annotations

from typing import Sequence

import grpc
from google.protobuf import any_pb2
from google.rpc import error_details_pb2, status_pb2
from grpc_status import rpc_status

DOMAIN = "anypart.v1"
MAX_MESSAGE_CHARS = 600  # an error message (and each violation's description) is cut here: they may quote input


def bounded(text: str, limit: int = MAX_MESSAGE_CHARS) -> str:
    """``text`` cut to ``limit`` characters, printable ASCII only (messages travel in trailing metadata)."""
    text = "".join(c if 32 <= ord(c) < 127 else "?" for c in str(text))
    return text if len(text) <= limit else text[: limit - 3] + "..."


_BY_CODE: dict[grpc.StatusCode, type["AnyPartError"]] = {}  # the class a client raises for each status code


class AnyPartError(Exception):
    """Base class: an error a caller can act on.

    A subclass names its canonical code in its header, ``class NotFound(AnyPartError,
    code=grpc.StatusCode.NOT_FOUND)``: that sets ``code``, the ``ErrorInfo`` reason (the code's name)
    and makes it the class :func:`from_rpc_error` raises for that code (the first one per code).
    """

    code: grpc.StatusCode = grpc.StatusCode.UNKNOWN
    reason: str = "ERROR"

    def __init_subclass__(cls, code: grpc.StatusCode | None = None, **kwargs):
        super().__init_subclass__(**kwargs)
        if code is not None:
            cls.code, cls.reason = code, code.name
            _BY_CODE.setdefault(code, cls)

    def __init__(self, message: str, *, reason: str | None = None, metadata: dict[str, str] | None = None):
        message = bounded(message)
        super().__init__(message)
        self.message = message
        if reason:
            self.reason = reason
        self.metadata = dict(metadata or {})

    def details(self) -> list[any_pb2.Any]:
        info = error_details_pb2.ErrorInfo(reason=self.reason, domain=DOMAIN, metadata=self.metadata)
        packed = any_pb2.Any()
        packed.Pack(info)
        return [packed]

    def to_status(self) -> grpc.Status:
        st = status_pb2.Status(code=self.code.value[0], message=self.message, details=self.details())
        return rpc_status.to_status(st)


class InvalidArgument(AnyPartError, code=grpc.StatusCode.INVALID_ARGUMENT):
    """A request field is wrong; ``violations`` lists (field, description)."""

    def __init__(self, violations: Sequence[tuple[str, str]] | str, field: str | None = None):
        if isinstance(violations, str):
            violations = [(field or "", violations)]
        self.violations = [(bounded(f, 100), bounded(d, 300)) for f, d in list(violations)[:20]]
        msg = "; ".join(f"{f}: {d}" if f else d for f, d in self.violations)
        super().__init__(msg)

    def details(self) -> list[any_pb2.Any]:
        br = error_details_pb2.BadRequest(
            field_violations=[
                error_details_pb2.BadRequest.FieldViolation(field=f, description=d) for f, d in self.violations
            ]
        )
        packed = any_pb2.Any()
        packed.Pack(br)
        return [packed]


class NotFound(AnyPartError, code=grpc.StatusCode.NOT_FOUND):
    """The object (or its part) was not seen, or a prepared scene is unknown."""


class FailedPrecondition(AnyPartError, code=grpc.StatusCode.FAILED_PRECONDITION):
    """The server cannot serve yet, typically because model weights are missing."""


class MissingWeights(FailedPrecondition):
    """A backend's weights are not on this machine; the message says how to get them."""

    reason = "MISSING_WEIGHTS"

    def __init__(self, backend: str, model_id: str, how: str):
        super().__init__(
            f"backend {backend!r}: weights for {model_id!r} are not present. {how}",
            metadata={"backend": backend, "model_id": model_id},
        )
        self.backend = backend
        self.model_id = model_id


class ResourceExhausted(AnyPartError, code=grpc.StatusCode.RESOURCE_EXHAUSTED):
    """Too large (a message, an image, a mask) or too many at once (the server's concurrency limit)."""


class Unavailable(AnyPartError, code=grpc.StatusCode.UNAVAILABLE):
    """A server or a stage behind it is not reachable or not serving now; retrying later may help."""


class DeadlineExceeded(AnyPartError, code=grpc.StatusCode.DEADLINE_EXCEEDED):
    """The request's deadline ran out before the answer was ready."""


class Cancelled(AnyPartError, code=grpc.StatusCode.CANCELLED):
    """The caller cancelled the request."""


class Unauthenticated(AnyPartError, code=grpc.StatusCode.UNAUTHENTICATED):
    """A bearer token is required and was missing or wrong."""


class Internal(AnyPartError, code=grpc.StatusCode.INTERNAL):
    """A bug or an unexpected failure on the server; its log has the traceback."""


def status_details(err: grpc.RpcError) -> status_pb2.Status | None:
    """The ``google.rpc.Status`` carried in an error's trailing metadata, if any."""
    md = err.trailing_metadata() if hasattr(err, "trailing_metadata") else None
    for key, value in md or ():
        if key == "grpc-status-details-bin":
            st = status_pb2.Status()
            st.ParseFromString(value)
            return st
    return None


def from_rpc_error(err: grpc.RpcError) -> AnyPartError:
    """Turn a gRPC error back into the typed exception it was raised as."""
    code = err.code()
    message = err.details() or code.name
    cls = _BY_CODE.get(code, AnyPartError)
    st = status_details(err)
    violations: list[tuple[str, str]] = []
    reason, metadata = None, {}
    for d in st.details if st else ():
        if d.Is(error_details_pb2.BadRequest.DESCRIPTOR):
            br = error_details_pb2.BadRequest()
            d.Unpack(br)
            violations = [(v.field, v.description) for v in br.field_violations]
        elif d.Is(error_details_pb2.ErrorInfo.DESCRIPTOR):
            info = error_details_pb2.ErrorInfo()
            d.Unpack(info)
            reason, metadata = info.reason, dict(info.metadata)
    if cls is InvalidArgument:
        exc: AnyPartError = InvalidArgument(violations or [("", message)])
    else:
        exc = cls(message, reason=reason, metadata=metadata)
        if cls is AnyPartError:
            exc.code = code
    return exc


__all__ = [
    "AnyPartError", "InvalidArgument", "NotFound", "FailedPrecondition", "MissingWeights", "ResourceExhausted",
    "Unavailable", "DeadlineExceeded", "Cancelled", "Unauthenticated", "Internal", "from_rpc_error", "status_details",
]
