ARG BASE_IMAGE=python:3.11-slim
# sensorsim HTTP service. Stage 1 builds the wheels (the native core needs a C++ compiler);
# stage 2 is the slim runtime: no compiler, no package index, a non-root user, data on a volume.
# The base is a build argument so CI can build from a local base where no registry is reachable.

FROM ${BASE_IMAGE} AS build
# g++, and the Python headers where the base lacks them (a Debian python3 keeps them in python3-dev)
RUN headers=$(python3 -c "import os, sysconfig; print('' if os.path.exists(os.path.join(sysconfig.get_paths()['include'], 'Python.h')) else 'python3-dev')") \
    && apt-get update \
    && apt-get install -y --no-install-recommends g++ $headers \
    && rm -rf /var/lib/apt/lists/*
WORKDIR /src
COPY pyproject.toml CMakeLists.txt README.md ./
COPY src ./src
COPY sensorsim ./sensorsim
COPY configs ./configs
# never ship a native module or bytecode built on the host that sent the context
RUN find sensorsim -name '*.so' -delete && find sensorsim -name __pycache__ -prune -exec rm -rf {} +
# The wheel of sensorsim and of every dependency pyproject.toml names (the server included), with
# the [cluster] extra: the image also runs Dask schedulers and workers (docker/compose.cluster.yaml).
RUN python3 -m venv /opt/build \
    && /opt/build/bin/pip install --no-cache-dir --upgrade pip \
    && /opt/build/bin/pip wheel --no-cache-dir --wheel-dir /wheels '.[cluster]'

FROM ${BASE_IMAGE}
COPY --from=build /wheels /wheels
RUN python3 -m venv /opt/sensorsim \
    && /opt/sensorsim/bin/pip install --no-cache-dir --no-index --find-links /wheels 'sensorsim[cluster]' \
    && rm -rf /wheels \
    && useradd --system --uid 10001 --user-group --home-dir /nonexistent --no-create-home --shell /usr/sbin/nologin sensorsim \
    && mkdir -p /data && chown sensorsim:sensorsim /data
ENV PATH=/opt/sensorsim/bin:$PATH \
    PYTHONUNBUFFERED=1 \
    SENSORSIM_HOST=0.0.0.0 \
    SENSORSIM_PORT=8000 \
    SENSORSIM_DATA_DIR=/data
VOLUME ["/data"]
USER sensorsim
WORKDIR /data
EXPOSE 8000
# asks the server itself on the address it binds (loopback when it binds every address)
HEALTHCHECK --interval=30s --timeout=5s --start-period=30s --retries=3 CMD ["python3", "-c", "import os, urllib.request as u; h = os.environ.get('SENSORSIM_HOST', '127.0.0.1'); h = '127.0.0.1' if h in ('', '0.0.0.0', '::') else h; u.build_opener(u.ProxyHandler({})).open(f\"http://{h}:{os.environ.get('SENSORSIM_PORT', '8000')}/healthz\", timeout=4)"]
ENTRYPOINT ["sensorsim"]
CMD ["serve"]
