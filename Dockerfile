# InterScene runtime image: API, planner and worker (the command picks the role).
# Training extras (torch, pybullet) are not installed; nothing at runtime imports them.
FROM python:3.11-slim

ENV PYTHONDONTWRITEBYTECODE=1 \
    PYTHONUNBUFFERED=1 \
    PIP_NO_CACHE_DIR=1 \
    PIP_DISABLE_PIP_VERSION_CHECK=1 \
    MUJOCO_GL=egl

# EGL/GL for MuJoCo's headless renderer, OpenMP for onnxruntime/coacd.
RUN apt-get update \
    && apt-get install -y --no-install-recommends libegl1 libegl-mesa0 libgl1 libgomp1 \
    && rm -rf /var/lib/apt/lists/*

WORKDIR /app

# Dependencies first (cached while only code changes): the runtime lock's exact
# versions and hashes, then the project itself with no dependency resolution and
# the locked build backend (no build isolation, so nothing unpinned is fetched).
COPY requirements.lock ./
RUN pip install --require-hashes --no-deps -r requirements.lock
COPY pyproject.toml README.md ./
COPY interscene ./interscene
COPY simulation ./simulation
COPY services ./services
COPY api ./api
COPY planner ./planner
COPY worker ./worker
COPY training ./training
RUN pip install --no-deps --no-build-isolation . && pip check

# Data the code finds relative to the source tree (policies, examples).
COPY models ./models
COPY examples ./examples
COPY web/dist ./web/dist

# Run from the source tree so paths relative to the code resolve under /app.
ENV PYTHONPATH=/app \
    INTERSCENE_STORAGE_DIR=/data/results \
    INTERSCENE_MESH_DIR=/data/meshes \
    INTERSCENE_CACHE_DIR=/data/cache \
    OMP_NUM_THREADS=1

RUN useradd --uid 10001 --create-home app \
    && mkdir -p /data/results /data/meshes /data/cache \
    && chown -R app /data
USER app
VOLUME ["/data"]

EXPOSE 8000 8001
CMD ["interscene", "serve", "--host", "0.0.0.0", "--port", "8000"]
