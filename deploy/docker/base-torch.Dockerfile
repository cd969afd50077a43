# Adds torch (the CPU wheel by default; build FROM a CUDA runtime image with Python 3.11 as BASE and a
# CUDA torch wheel in the wheelhouse for GPUs), transformers and scipy: shared by the model services.
ARG BASE=anypart/base:latest
FROM ${BASE}
RUN /opt/venv/bin/pip install --no-index --find-links /wheelhouse torch transformers safetensors scipy pillow pyyaml
