# docker compose up --build -d ; then POST http://localhost:8000/v1/jobs
# Scale workers with: docker compose up -d --scale worker=4
name: interscene

x-app: &app
  build: .
  image: interscene:latest
  restart: unless-stopped
  environment: &app-env
    REDIS_URL: redis://redis:6379/0
    INTERSCENE_STORAGE_DIR: /data/results
    INTERSCENE_MESH_DIR: /data/meshes
    INTERSCENE_CACHE_DIR: /data/cache
    # Comma-separated API keys; empty = no auth. Set it in a .env file, not here.
    INTERSCENE_API_KEYS: ${INTERSCENE_API_KEYS:-}
  volumes:
    - results:/data/results
    - meshes:/data/meshes
    - cache:/data/cache

services:
  redis:
    image: redis:7
    command: ["redis-server", "--appendonly", "yes", "--appendfsync", "everysec"]
    restart: unless-stopped
    volumes:
      - redis-data:/data
    healthcheck:
      test: ["CMD", "redis-cli", "ping"]
      interval: 5s
      timeout: 3s
      retries: 10

  api:
    <<: *app
    command: ["interscene", "serve", "--host", "0.0.0.0", "--port", "8000"]
    ports:
      - "8000:8000"
    depends_on:
      redis:
        condition: service_healthy
    healthcheck:
      test: ["CMD", "python", "-c", "import urllib.request,sys; sys.exit(urllib.request.urlopen('http://127.0.0.1:8000/readyz', timeout=3).status != 200)"]
      interval: 10s
      timeout: 5s
      retries: 5

  worker:
    <<: *app
    command: ["interscene", "worker"]
    depends_on:
      redis:
        condition: service_healthy
    # SIGTERM asks the running job to stop and puts it back in the queue; give it
    # time before the SIGKILL (a killed job is taken over by another worker anyway).
    stop_signal: SIGTERM
    stop_grace_period: 60s
    deploy:
      replicas: 2

volumes:
  redis-data:
  results:
  meshes:
  cache:
