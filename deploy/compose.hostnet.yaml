# Loopback-only variant (used by the integration test on machines without a bridge network): every
# service on the host network, bound to 127.0.0.1. Replicas of one service share its port through
# SO_REUSEPORT (gRPC's default), so `--scale grasp=2` still works and the kernel spreads connections.
version: "3.8"
services:
  detector:
    network_mode: host
    command: ["--host", "127.0.0.1", "--port", "50052", "--backend", "${ANYPART_DETECTOR:-owlv2-b16-ensemble}"]
  segmenter:
    network_mode: host
    command: ["--host", "127.0.0.1", "--port", "50053", "--backend", "${ANYPART_SEGMENTER:-clipseg}"]
  grasp:
    network_mode: host
    command: ["--host", "127.0.0.1", "--port", "50054", "--backend", "${ANYPART_GRASP:-contact-graspnet}"]
  orchestrator:
    network_mode: host
    command: ["--host", "127.0.0.1", "--port", "${ANYPART_PORT:-50051}"]
    ports: []
    environment:
      ANYPART_DETECTOR_ADDR: 127.0.0.1:50052
      ANYPART_SEGMENTER_ADDR: 127.0.0.1:50053
      ANYPART_GRASP_ADDR: 127.0.0.1:50054
    healthcheck:
      test: ["CMD", "python", "-m", "anypart.healthcheck", "127.0.0.1:${ANYPART_PORT:-50051}"]
