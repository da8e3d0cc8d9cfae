# raytree on several processes: one Redis (append-only file on, so a restart loses no
# accepted job), API nodes that keep no job state, render workers, and nginx in front of the
# nodes as the one address clients use. Run with `docker compose up --build`; then
# http://127.0.0.1:8080/ as usual. More workers: `docker compose up --scale worker=8`.
services:
  redis:
    image: redis:7-bookworm
    # `always`: a job is on disk before its 202; `everysec` would risk the last second.
    command: ["redis-server", "--appendonly", "yes", "--appendfsync", "always"]
    volumes:
      - redis-data:/data
    healthcheck:
      test: ["CMD", "redis-cli", "ping"]
      interval: 5s
      timeout: 3s
      retries: 10

  api:
    build: .
    image: raytree:latest
    command: ["serve"]
    environment:
      RAYTREE_ADDR: 0.0.0.0:8080
      RAYTREE_REDIS_URL: redis://redis:6379/
      # Every node must agree on these: they are checked across nodes.
      RAYTREE_QUEUE_CAPACITY: "64"
      RAYTREE_RESULT_MEMORY_MB: "512"
      RAYTREE_RESULT_TTL_SECS: "3600"
    depends_on:
      redis:
        condition: service_healthy
    deploy:
      replicas: 2

  worker:
    build: .
    image: raytree:latest
    command: ["worker", "--metrics-addr", "0.0.0.0:9100"]
    environment:
      RAYTREE_REDIS_URL: redis://redis:6379/
    depends_on:
      redis:
        condition: service_healthy
      api:
        condition: service_started
    # The image's health check asks /healthz on 8080, which only API nodes serve.
    healthcheck:
      test: ["CMD", "curl", "-fsS", "http://127.0.0.1:9100/metrics"]
      interval: 10s
      timeout: 3s
      retries: 3
    deploy:
      replicas: 3

  proxy:
    image: nginx:1.27-bookworm
    volumes:
      - ./deploy/nginx.conf:/etc/nginx/conf.d/default.conf:ro
    ports:
      - "127.0.0.1:8080:8080"
    depends_on:
      - api

volumes:
  redis-data:
