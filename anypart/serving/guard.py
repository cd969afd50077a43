"""One server interceptor for what every RPC needs: auth, a concurrency limit, the request id,
metrics and the mapping of typed errors to canonical gRPC codes with rich details.

Requests are deserialised inside the guarded handler, so malformed wire bytes are INVALID_ARGUMENT
(not UNKNOWN); a request id that is not 1-64 characters of [A-Za-z0-9._:/-] is INVALID_ARGUMENT
before it reaches metadata or logs."""
from __future__ import annotations

import hmac
import logging
import time
import uuid

import grpc

from anypart.errors import AnyPartError, Internal, InvalidArgument, ResourceExhausted, Unauthenticated
from anypart.prompt import check_request_id
from anypart.serving import metrics
from anypart.serving.logs import REQUEST_ID

log = logging.getLogger(__name__)

_EXEMPT_PREFIXES = ("/grpc.health.v1.", "/grpc.reflection.")


class GuardInterceptor(grpc.aio.ServerInterceptor):
    def __init__(self, service: str, max_concurrency: int, token: str | None = None):
        self.service = service
        self.max_concurrency = max_concurrency
        self.token = token
        self.inflight = 0

    async def intercept_service(self, continuation, handler_call_details):
        handler = await continuation(handler_call_details)
        method_path = handler_call_details.method
        if handler is None or handler.unary_unary is None or method_path.startswith(_EXEMPT_PREFIXES):
            return handler
        metadata = {k: v for k, v in (handler_call_details.invocation_metadata or ())}
        method = method_path.rsplit("/", 1)[-1]
        inner = handler.unary_unary
        deserialize = handler.request_deserializer

        async def guarded(raw, context: grpc.aio.ServicerContext):
            md_rid = metadata.get("x-request-id", "")
            md_rid = md_rid if isinstance(md_rid, str) and md_rid and _valid_id(md_rid) else ""
            ctx_token = REQUEST_ID.set(md_rid or uuid.uuid4().hex[:12])
            t0 = time.perf_counter()
            code = grpc.StatusCode.OK
            counted = False
            try:
                if self.token is not None:
                    got = metadata.get("authorization", "")
                    got = got if isinstance(got, str) else ""
                    if not hmac.compare_digest(got.encode(), f"Bearer {self.token}".encode()):
                        raise Unauthenticated("missing or wrong bearer token (metadata 'authorization: Bearer ...')")
                try:
                    request = deserialize(raw) if deserialize is not None else raw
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
                return await inner(request, context)
            except AnyPartError as e:
                code = e.code
                log.info("%s -> %s: %s", method, e.code.name, e.message)
                st = e.to_status()
                await context.abort(st.code, st.details, st.trailing_metadata)
            except grpc.aio.AbortError:
                code = context.code() or grpc.StatusCode.UNKNOWN  # type: ignore[assignment]
                raise
            except Exception as e:  # a bug: answer INTERNAL, keep serving
                code = grpc.StatusCode.INTERNAL
                log.exception("%s failed", method)
                st = Internal(f"{type(e).__name__}: {e}").to_status()
                await context.abort(st.code, st.details, st.trailing_metadata)
            finally:
                if counted:
                    self.inflight -= 1
                    metrics.RPC_INFLIGHT.labels(self.service).dec()
                metrics.RPC_TOTAL.labels(self.service, method, code.name).inc()
                metrics.RPC_SECONDS.labels(self.service, method).observe(time.perf_counter() - t0)
                REQUEST_ID.reset(ctx_token)

        return grpc.unary_unary_rpc_method_handler(guarded, request_deserializer=None,
                                                   response_serializer=handler.response_serializer)


def _valid_id(rid: str) -> bool:
    try:
        check_request_id(rid)
        return True
    except InvalidArgument:
        return False
