# AnyPart on one machine: `docker compose -f deploy/compose.yaml up` (CPU), add `-f deploy/compose.gpu.yaml`
# for GPU reservations, `--scale detector=3` for replicas. Only the orchestrator publishes a port; the
# scalable services have no fixed host ports or container names, and the orchestrator balances over all
# replicas (detector, segmenter: dns:/// + round_robin; grasp: one channel per resolved replica with scene
# affinity) and retries UNAVAILABLE on another one.
# Weights: ANYPART_MODELS (default ./models) is mounted read-only at /models: the HF cache under
# /models/hf, Contact-GraspNet at /models/contact-graspnet/current.pth (`make models-dir`).
version: "3.8"

x-model-service: &model-service
  restart: unless-stopped
  environment:
    ANYPART_MODELS_DIR: /models
    HF_HOME: /models/hf
    HF_HUB_OFFLINE: "1"
    ANYPART_MAX_CONCURRENCY: "4"
    # only the orchestrator holds this token; set ANYPART_INTERNAL_TOKEN (e.g. `openssl rand -hex 16`).
    # Plaintext is accepted on the compose network, which only these containers share.
    ANYPART_TOKEN: ${ANYPART_INTERNAL_TOKEN:-}
    ANYPART_ALLOW_INSECURE_TOKEN: "1"
  volumes:
    - ${ANYPART_MODELS:-./models}:/models:ro

services:
  detector:
    <<: *model-service
    image: anypart/detector:${ANYPART_TAG:-latest}
    build: {context: .., dockerfile: deploy/docker/detector.Dockerfile}
    command: ["--host", "0.0.0.0", "--port", "50052", "--backend", "${ANYPART_DETECTOR:-owlv2-b16-ensemble}"]
    healthcheck:
      test: ["CMD", "python", "-m", "anypart.healthcheck", "127.0.0.1:50052"]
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
      test: ["CMD", "python", "-m", "anypart.healthcheck", "127.0.0.1:50053"]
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
      test: ["CMD", "python", "-m", "anypart.healthcheck", "127.0.0.1:50054"]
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
      ANYPART_TOKEN: ${ANYPART_TOKEN:-}
      ANYPART_INTERNAL_TOKEN: ${ANYPART_INTERNAL_TOKEN:-}
      ANYPART_ALLOW_INSECURE_TOKEN: ${ANYPART_ALLOW_INSECURE_TOKEN:-0}
    ports:
      - "${ANYPART_BIND:-127.0.0.1}:${ANYPART_PORT:-50051}:50051"
    healthcheck:
      test: ["CMD", "python", "-m", "anypart.healthcheck", "127.0.0.1:50051"]
      interval: 5s
      timeout: 4s
      retries: 12
    depends_on:
      detector: {condition: service_healthy}
      segmenter: {condition: service_healthy}
      grasp: {condition: service_healthy}
