"""One server interceptor for what every RPC needs: auth, a concurrency limit, the request id,
metrics and the mapping of typed errors to canonical gRPC codes with rich details.

Requests are deserialised inside the guarded handler, so malformed wire bytes are INVALID_ARGUMENT
(not UNKNOWN); a request id that is not 1-64 characters of [A-Za-z0-9._:/-] is INVALID_ARGUMENT
before it reaches metadata or logs."""
from __future__ import annotations

import asyncio
import gc
import hmac
import logging
import time
import uuid

import grpc

from anypart.errors import AnyPartError, Internal, InvalidArgument, ResourceExhausted, Unauthenticated
from anypart.prompt import check_request_id
from anypart.serving import metrics
from anypart.serving.logs import REQUEST_ID
from anypart.services import LARGE_FIELDS
from anypart.wire import receiving, split_payloads

log = logging.getLogger(__name__)

# Health answers without a token (container and Kubernetes probes); reflection, which lists every method and
# message, needs one like the services.
_EXEMPT_PREFIXES = ("/grpc.health.v1.",)
COLLECT_AFTER_FAILED_BYTES = 1 << 20  # a failed call at least this large is followed by a full garbage collection
COLLECT_MIN_INTERVAL_S = 1.0  # ... at most this often


class GuardInterceptor(grpc.aio.ServerInterceptor):
    def __init__(self, service: str, max_concurrency: int, token: str | None = None):
        self.service = service
        self.max_concurrency = max_concurrency
        self.token = token
        self.inflight = 0
        self._last_collect = 0.0

    def _authorised(self, metadata: dict) -> bool:
        got = metadata.get("authorization", "")
        got = got if isinstance(got, str) else ""
        return hmac.compare_digest(got.encode(), f"Bearer {self.token}".encode())

    async def intercept_service(self, continuation, handler_call_details):
        method_path = handler_call_details.method
        if method_path.startswith(_EXEMPT_PREFIXES):
            return await continuation(handler_call_details)
        metadata = {k: v for k, v in (handler_call_details.invocation_metadata or ())}
        handler = await continuation(handler_call_details)  # a lookup by name only: nothing is parsed
        if self.token is not None and not self._authorised(metadata):
            # refused from the call's metadata, before any handler runs: the message is never parsed (the
            # transport may have buffered some of it), no slot is taken, no stream handler starts; metrics
            # label only methods this server has (a caller's made-up names would each be a new series)
            known = handler is not None and method_path.startswith("/")
            metrics.RPC_TOTAL.labels(self.service, method_path.rsplit("/", 1)[-1] if known else "unknown",
                                     "UNAUTHENTICATED").inc()
            return _UNAUTHENTICATED
        if handler is None or handler.unary_unary is None:
            return handler
        method = method_path.rsplit("/", 1)[-1]
        inner = handler.unary_unary
        deserialize = handler.request_deserializer
        large = LARGE_FIELDS.get(method_path) if deserialize is not None else None

        async def guarded(raw, context: grpc.aio.ServicerContext):
            nbytes = len(raw)
            md_rid = metadata.get("x-request-id", "")
            md_rid = md_rid if isinstance(md_rid, str) and md_rid and _valid_id(md_rid) else ""
            ctx_token = REQUEST_ID.set(md_rid or uuid.uuid4().hex[:12])
            t0 = time.perf_counter()
            code = grpc.StatusCode.OK
            counted = False
            try:
                try:
                    payloads = {}
                    if large is not None:  # its frames stay views of the wire bytes (anypart.wire)
                        request, payloads = split_payloads(raw, *large)
                    else:
                        request = deserialize(raw) if deserialize is not None else raw
                    if deserialize is not None:
                        raw = b""  # parsed (or viewed): this frame's reference goes (size kept)
                except Exception as e:  # truncated, garbage, invalid UTF-8 in a string field
                    raise InvalidArgument(f"the request is not a valid {method} message ({type(e).__name__})",
                                          field="") from None
                rid = check_request_id(getattr(request, "request_id", "") or "")
                if rid and not md_rid:
                    REQUEST_ID.set(rid)
                if self.inflight >= self.max_concurrency:
                    raise ResourceExhausted(
                        f"{self.service} is at its concurrency limit ({self.max_concurrency} in flight); retry later")
                self.inflight += 1
                counted = True
                metrics.RPC_INFLIGHT.labels(self.service).inc()
                with receiving(request, payloads):
                    return await inner(request, context)
            except AnyPartError as e:
                code = e.code
                log.info("%s -> %s: %s", method, e.code.name, e.message)
                st = e.to_status()
                await context.abort(st.code, st.details, st.trailing_metadata)
            except grpc.aio.AbortError:
                code = context.code() or grpc.StatusCode.UNKNOWN  # type: ignore[assignment]
                raise
            except asyncio.CancelledError:  # the caller went away or its deadline passed
                code = grpc.StatusCode.CANCELLED
                raise
            except Exception:  # a bug: answer INTERNAL without its text (paths, addresses), keep serving
                code = grpc.StatusCode.INTERNAL
                ref = REQUEST_ID.get()
                log.exception("%s failed (reference %s)", method, ref)
                st = Internal(f"internal error in {self.service}.{method} (reference {ref}: the details are in "
                              "the server's log)").to_status()
                await context.abort(st.code, st.details, st.trailing_metadata)
            finally:
                if counted:
                    self.inflight -= 1
                    metrics.RPC_INFLIGHT.labels(self.service).dec()
                metrics.RPC_TOTAL.labels(self.service, method, code.name).inc()
                metrics.RPC_SECONDS.labels(self.service, method).observe(time.perf_counter() - t0)
                REQUEST_ID.reset(ctx_token)
                if code != grpc.StatusCode.OK and nbytes >= COLLECT_AFTER_FAILED_BYTES:
                    # a failed call's frames sit in reference cycles (its exception's traceback, the tasks it
                    # cancelled) until a full collection: collect, at most once per COLLECT_MIN_INTERVAL_S, so
                    # refused large requests do not pile up and a run of them does not stall the loop
                    now = time.monotonic()
                    if now - self._last_collect >= COLLECT_MIN_INTERVAL_S:
                        self._last_collect = now
                        gc.collect()

        return grpc.unary_unary_rpc_method_handler(guarded, request_deserializer=None,
                                                   response_serializer=handler.response_serializer)


async def _refuse(request, context: grpc.aio.ServicerContext):
    st = Unauthenticated("missing or wrong bearer token (metadata 'authorization: Bearer ...')").to_status()
    await context.abort(st.code, st.details, st.trailing_metadata)


# request_deserializer None: the refused call's bytes are never parsed
_UNAUTHENTICATED = grpc.unary_unary_rpc_method_handler(_refuse)


def _valid_id(rid: str) -> bool:
    try:
        check_request_id(rid)
        return True
    except InvalidArgument:
        return False
