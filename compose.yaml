# A fleet on one machine or one swarm: PostgreSQL, two API replicas and simulation workers,
# every service of ours from the binary's own image (Dockerfile). See docs/scale-out.md.
#
#   PROFEASM_TOKEN=... POSTGRES_PASSWORD=... docker compose up --build --scale worker=4
#
# The replicas answer on host ports 8081 and 8082 (put a load balancer in front); workers have
# no HTTP listener. Every process migrates the database at start (sqlx holds an advisory lock
# meanwhile, so they may start together).

x-profeasm: &profeasm
  build: .
  image: profeasm:latest
  restart: unless-stopped
  depends_on:
    postgres:
      condition: service_healthy
  environment: &environment
    PROFEASM_DB: postgres://profeasm:${POSTGRES_PASSWORD:?set POSTGRES_PASSWORD}@postgres:5432/profeasm
    PROFEASM_LOG_FORMAT: json
    PROFEASM_LEASE_SECONDS: "30"

services:
  postgres:
    image: postgres:15
    restart: unless-stopped
    environment:
      POSTGRES_USER: profeasm
      POSTGRES_DB: profeasm
      POSTGRES_PASSWORD: ${POSTGRES_PASSWORD:?set POSTGRES_PASSWORD}
    volumes:
      - pgdata:/var/lib/postgresql/data
    healthcheck:
      test: ["CMD-SHELL", "pg_isready -U profeasm -d profeasm"]
      interval: 5s
      timeout: 5s
      retries: 12

  # API-only replicas: they queue jobs; the workers run them.
  api:
    <<: *profeasm
    command: ["serve", "--simulation-workers", "0"]
    environment:
      <<: *environment
      PROFEASM_ADDR: 0.0.0.0:8080
      PROFEASM_TOKEN: ${PROFEASM_TOKEN:?set PROFEASM_TOKEN}
    deploy:
      replicas: 2
    ports:
      - "8081-8082:8080"
    # In-flight requests get --drain-seconds (30) after SIGTERM.
    stop_grace_period: 40s

  # Simulation workers: one job per core each (--concurrency defaults to the cores they see).
  # SIGTERM puts their running jobs back in the queue at once.
  worker:
    <<: *profeasm
    command: ["worker"]
    deploy:
      replicas: 2
    # The image's health check asks the HTTP listener, which a worker does not have.
    healthcheck:
      disable: true
    stop_grace_period: 20s

volumes:
  pgdata:
