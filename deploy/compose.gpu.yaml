# GPU reservations for the model services: docker compose -f deploy/compose.yaml -f deploy/compose.gpu.yaml up
# (build the base image FROM a CUDA runtime with Python 3.11 and a CUDA torch wheel in the wheelhouse).
version: "3.8"
x-gpu: &gpu
  deploy:
    resources:
      reservations:
        devices:
          - driver: nvidia
            count: 1
            capabilities: [gpu]
services:
  detector: *gpu
  segmenter: *gpu
  grasp: *gpu
