# TLS on the public port: `docker compose -f deploy/compose.yaml -f deploy/compose.tls.yaml up`, with
# ANYPART_TLS_DIR (default ./tls) holding server.crt and server.key (PEM; `anypart tokens --tls` writes a
# self-signed pair for a first try). The bearer token then never travels in plaintext, so the
# orchestrator may be published beyond this machine (ANYPART_BIND=0.0.0.0); the health check speaks TLS.
version: "3.8"
services:
  orchestrator:
    environment:
      ANYPART_TLS_CERT: /tls/server.crt
      ANYPART_TLS_KEY: /tls/server.key
      ANYPART_ALLOW_INSECURE_TOKEN: "0"
    volumes:
      - ${ANYPART_TLS_DIR:-./tls}:/tls:ro
    healthcheck:
      test: ["CMD", "python", "-m", "anypart.healthcheck", "--tls-ca", "/tls/server.crt", "127.0.0.1:50051"]
