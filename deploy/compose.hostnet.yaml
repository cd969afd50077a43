# Loopback-only variant (used by the integration test on machines without a bridge network), a file of
# its own: `docker-compose -f deploy/compose.hostnet.yaml up`. Every service on the host network, bound
# to 127.0.0.1; replicas of one service share its port through SO_REUSEPORT (ANYPART_REUSE_PORT=1:
# off everywhere else, so no second cluster can bind our ports), so `--scale grasp=2` still works
# and the kernel spreads connections over them.
version: "3.8"
services:
  detector:
    extends: {file: compose.yaml, service: detector}
    network_mode: host
    environment: {ANYPART_REUSE_PORT: "1"}
    command: ["--host", "127.0.0.1", "--port", "50052", "--backend", "${ANYPART_DETECTOR:-owlv2-b16-ensemble}"]
  segmenter:
    extends: {file: compose.yaml, service: segmenter}
    network_mode: host
    environment: {ANYPART_REUSE_PORT: "1"}
    command: ["--host", "127.0.0.1", "--port", "50053", "--backend", "${ANYPART_SEGMENTER:-clipseg}"]
  grasp:
    extends: {file: compose.yaml, service: grasp}
    network_mode: host
    environment: {ANYPART_REUSE_PORT: "1"}
    command: ["--host", "127.0.0.1", "--port", "50054", "--backend", "${ANYPART_GRASP:-contact-graspnet}"]
  orchestrator:
    image: anypart/orchestrator:${ANYPART_TAG:-latest}
    build: {context: .., dockerfile: deploy/docker/orchestrator.Dockerfile}
    network_mode: host
    command: ["--host", "127.0.0.1", "--port", "${ANYPART_PORT:-50051}"]
    read_only: true
    tmpfs: ["/tmp:size=64m"]
    cap_drop: [ALL]
    security_opt: ["no-new-privileges:true"]
    mem_limit: 1g
    environment:
      ANYPART_DETECTOR_ADDR: 127.0.0.1:50052
      ANYPART_SEGMENTER_ADDR: 127.0.0.1:50053
      ANYPART_GRASP_ADDR: 127.0.0.1:50054
      ANYPART_TOKEN: ${ANYPART_TOKEN:?set ANYPART_TOKEN - run `anypart tokens` (writes deploy/.env)}
      ANYPART_INTERNAL_TOKEN: ${ANYPART_INTERNAL_TOKEN:?set ANYPART_INTERNAL_TOKEN - run `anypart tokens`}
    healthcheck:
      test: ["CMD", "python", "-m", "anypart.cluster.healthcheck", "127.0.0.1:${ANYPART_PORT:-50051}"]
      interval: 5s
      timeout: 4s
      retries: 12
    depends_on:
      detector: {condition: service_healthy}
      segmenter: {condition: service_healthy}
      grasp: {condition: service_healthy}
