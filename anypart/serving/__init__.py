"""The serving kit: written once, used by every AnyPart server.

- :mod:`.config`: limits, addresses, auth (``ServerConfig``).
- :mod:`.guard`: one interceptor for auth, the concurrency limit, request ids, metrics and
  error mapping (typed :mod:`anypart.errors` -> canonical codes with rich details).
- :mod:`.host`: the ``grpc.aio`` server with health, reflection, TLS and graceful shutdown.
- :mod:`.model`: the backend lifecycle (load, warm up, execute, unload) behind a servicer.
"""
