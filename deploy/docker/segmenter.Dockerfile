# AnyPart segmenter: installs only the segmenter extra. Weights are mounted at /models (and the HF cache), never baked in.
ARG BASE=anypart/base-torch:latest
FROM ${BASE}
COPY dist/ /dist/
# every dependency is already in the base image: only our wheel is added (pip fails if one is missing)
RUN /opt/venv/bin/pip install --no-index --find-links /dist "anypart[segmenter]" && rm -rf /dist

USER anypart
ENV ANYPART_MODELS_DIR=/models HF_HOME=/models/hf
EXPOSE 50053
HEALTHCHECK --interval=5s --timeout=4s --start-period=120s --retries=5 \
    CMD ["python", "-m", "anypart.cluster.healthcheck", "127.0.0.1:50053"]
ENTRYPOINT ["anypart", "serve", "segmenter"]
CMD ["--host", "0.0.0.0", "--port", "50053"]
