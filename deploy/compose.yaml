# AnyPart on one machine: `docker compose -f deploy/compose.yaml up` (CPU), add `-f deploy/compose.gpu.yaml`
# for GPU reservations, `--scale detector=3` for replicas. Only the orchestrator publishes a port; the
# scalable services have no fixed host ports or container names, and the orchestrator balances over all
# replicas (detector, segmenter: dns:/// + round_robin; grasp: one channel per resolved replica with scene
# affinity) and retries UNAVAILABLE on another one.
# Weights: ANYPART_MODELS (default ./models) is mounted read-only at /models: the HF cache under
# /models/hf, Contact-GraspNet at /models/contact-graspnet/current.pth (`make models-dir`).
# Auth is on by default: compose refuses to start until ANYPART_TOKEN (callers of the public port) and
# ANYPART_INTERNAL_TOKEN (the orchestrator to the model services) are set; `anypart tokens` writes both,
# generated, to deploy/.env, which compose reads. The public port is published on 127.0.0.1 unless
# ANYPART_BIND says otherwise: beyond this machine add compose.tls.yaml (the token must not travel in
# plaintext). Every container: read-only root filesystem, no capabilities, no privilege escalation.
version: "3.8"

x-hardened: &hardened
  read_only: true  # the root filesystem; /tmp is a small tmpfs (shared-memory frames live in /dev/shm)
  tmpfs: ["/tmp:size=64m"]
  cap_drop: [ALL]
  security_opt: ["no-new-privileges:true"]  # seccomp: the engine's default profile applies (never unconfined)

x-model-service: &model-service
  restart: unless-stopped
  environment:
    ANYPART_MODELS_DIR: /models
    HF_HOME: /models/hf
    HF_HUB_OFFLINE: "1"
    ANYPART_MAX_CONCURRENCY: "4"
    # only the orchestrator holds this token (`anypart tokens`). Plaintext is accepted on the compose
    # network, which only these containers share.
    ANYPART_TOKEN: ${ANYPART_INTERNAL_TOKEN:?set ANYPART_INTERNAL_TOKEN - run `anypart tokens` (writes deploy/.env)}
    ANYPART_ALLOW_INSECURE_TOKEN: "1"
  volumes:
    - ${ANYPART_MODELS:-./models}:/models:ro
  <<: *hardened
  mem_limit: 6g

services:
  detector:
    <<: *model-service
    image: anypart/detector:${ANYPART_TAG:-latest}
    build: {context: .., dockerfile: deploy/docker/detector.Dockerfile}
    command: ["--host", "0.0.0.0", "--port", "50052", "--backend", "${ANYPART_DETECTOR:-owlv2-b16-ensemble}"]
    healthcheck:
      test: ["CMD", "python", "-m", "anypart.cluster.healthcheck", "127.0.0.1:50052"]
      interval: 5s
      timeout: 4s
      retries: 60
      start_period: 120s

  segmenter:
    <<: *model-service
    image: anypart/segmenter:${ANYPART_TAG:-latest}
    build: {context: .., dockerfile: deploy/docker/segmenter.Dockerfile}
    command: ["--host", "0.0.0.0", "--port", "50053", "--backend", "${ANYPART_SEGMENTER:-clipseg}"]
    healthcheck:
      test: ["CMD", "python", "-m", "anypart.cluster.healthcheck", "127.0.0.1:50053"]
      interval: 5s
      timeout: 4s
      retries: 60
      start_period: 120s

  grasp:
    <<: *model-service
    image: anypart/grasp:${ANYPART_TAG:-latest}
    build: {context: .., dockerfile: deploy/docker/grasp.Dockerfile}
    command: ["--host", "0.0.0.0", "--port", "50054", "--backend", "${ANYPART_GRASP:-contact-graspnet}"]
    healthcheck:
      test: ["CMD", "python", "-m", "anypart.cluster.healthcheck", "127.0.0.1:50054"]
      interval: 5s
      timeout: 4s
      retries: 60
      start_period: 120s

  orchestrator:
    image: anypart/orchestrator:${ANYPART_TAG:-latest}
    build: {context: .., dockerfile: deploy/docker/orchestrator.Dockerfile}
    restart: unless-stopped
    command: ["--host", "0.0.0.0", "--port", "50051"]
    environment:
      ANYPART_DETECTOR_ADDR: dns:///detector:50052
      ANYPART_SEGMENTER_ADDR: dns:///segmenter:50053
      ANYPART_GRASP_ADDR: dns:///grasp:50054
      ANYPART_TOKEN: ${ANYPART_TOKEN:?set ANYPART_TOKEN - run `anypart tokens` (writes deploy/.env)}
      ANYPART_INTERNAL_TOKEN: ${ANYPART_INTERNAL_TOKEN:?set ANYPART_INTERNAL_TOKEN - run `anypart tokens`}
      # the container listens on its own network; the host publishes it on ANYPART_BIND (127.0.0.1): plaintext
      # stays on this machine. compose.tls.yaml turns this off and serves TLS.
      ANYPART_ALLOW_INSECURE_TOKEN: "1"
    <<: *hardened
    mem_limit: 1g
    ports:
      - "${ANYPART_BIND:-127.0.0.1}:${ANYPART_PORT:-50051}:50051"
    healthcheck:
      test: ["CMD", "python", "-m", "anypart.cluster.healthcheck", "127.0.0.1:50051"]
      interval: 5s
      timeout: 4s
      retries: 12
    depends_on:
      detector: {condition: service_healthy}
      segmenter: {condition: service_healthy}
      grasp: {condition: service_healthy}
