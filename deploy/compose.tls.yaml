# TLS on the public port: `docker compose -f deploy/compose.yaml -f deploy/compose.tls.yaml up`, with
# ANYPART_TLS_DIR (default ./tls beside this file: deploy/tls) holding server.crt and server.key (PEM, the key
# readable by the containers' uid 10001; `anypart tokens --tls` writes a self-signed pair there for a first try).
# The health check verifies the certificate for ANYPART_TLS_NAME (default localhost: the self-signed pair's). The bearer token then never travels in plaintext, so the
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
      test: ["CMD", "python", "-m", "anypart.cluster.healthcheck", "--tls-ca", "/tls/server.crt", "--server-name",
             "${ANYPART_TLS_NAME:-localhost}", "127.0.0.1:50051"]
