# The runtime every AnyPart image starts from: Python, a virtual environment in /opt/venv, a non-root
# user and the packages of the base install (gRPC, protobuf, numpy, OpenCV; no torch). Offline:
# everything comes from the wheelhouse that `make wheelhouse` prepares on the host. Two stages, so the
# wheelhouse itself never ends up in an image (and works with the classic builder: no BuildKit needed).
ARG PYTHON_IMAGE=python:3.11-slim
FROM ${PYTHON_IMAGE} AS build
COPY wheelhouse/ /wheelhouse/
RUN python3 -m venv /opt/venv && /opt/venv/bin/pip install --no-index --find-links /wheelhouse \
        grpcio grpcio-health-checking grpcio-reflection grpcio-status protobuf numpy opencv-python-headless \
        prometheus-client typer rich

FROM ${PYTHON_IMAGE}
RUN (command -v useradd >/dev/null && useradd --create-home --uid 10001 anypart) || \
    (echo 'anypart:x:10001:10001::/home/anypart:/bin/sh' >> /etc/passwd && \
     echo 'anypart:x:10001:' >> /etc/group && mkdir -p /home/anypart && chown 10001:10001 /home/anypart)
COPY --from=build /opt/venv /opt/venv
ENV PATH=/opt/venv/bin:$PATH PYTHONUNBUFFERED=1 HF_HUB_OFFLINE=1 TRANSFORMERS_OFFLINE=1
