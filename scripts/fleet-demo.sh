#!/usr/bin/env bash
# docs/scale-out.md, on one machine: a throwaway PostgreSQL 15, two API-only replicas and two
# workers on one database, a fill queued through one replica and watched through the other.
# Everything it starts is stopped on exit. Needs curl and jq.
set -euo pipefail
cd "$(dirname "$0")/.."
logs=$(mktemp -d)
eval "$(bash .ci/postgres.sh start --durable)"
trap 'kill $(jobs -p) 2>/dev/null; wait 2>/dev/null; bash .ci/postgres.sh stop "$PROFEASM_PG_DIR"; rm -rf "$logs"' EXIT
psql -q "$PROFEASM_TEST_POSTGRES" -c 'CREATE DATABASE profeasm'
DB="${PROFEASM_TEST_POSTGRES%/postgres}/profeasm"
cargo build --release --quiet
export PROFEASM_LOG_FORMAT=json
for port in 8081 8082; do
  target/release/profeasm serve --addr 127.0.0.1:$port --db "$DB" --simulation-workers 0 2>>"$logs/replicas" &
done
for _ in 1 2; do
  target/release/profeasm worker --db "$DB" --concurrency 1 2>>"$logs/workers" &
done
until curl -sf localhost:8081/readyz >/dev/null && curl -sf localhost:8082/readyz >/dev/null; do sleep 0.2; done

post() { curl -sf -X POST "localhost:$1" -H 'Content-Type: application/json' -d "$2"; }
post 8081/v1/robots '{"name": "nao", "model": "nao-h25", "sample_rate_hz": 100}' >/dev/null
for motion in Wave:1.0 Reach:0.6; do
  post 8081/v1/robots/nao/primitives '{"name": "'"${motion%:*}"'", "labels": [], "keyframes": [
    {"duration_s": 1.5, "joints": {"RShoulderPitch": '"${motion#*:}"', "RShoulderRoll": -0.3}},
    {"duration_s": 1.5, "joints": {"RShoulderPitch": 1.4, "RShoulderRoll": -0.1}}]}' >/dev/null
done
echo "queued through :8081:"
post 8081/v1/robots/nao/simulations '{"fill": "missing", "iterations": 5, "seed": 1}' \
  | jq -c '.jobs[] | {id, kind, primitives, iterations}'
started=$(date +%s.%N)
until curl -sf 'localhost:8082/v1/robots/nao/jobs?limit=100' \
    | jq -e 'all(.items[]; .status != "queued" and .status != "running")' >/dev/null; do
  sleep 0.2
done
echo "watched through :8082, all ended after $(echo "$(date +%s.%N) - $started" | bc | cut -c1-4) s:"
curl -sf 'localhost:8082/v1/robots/nao/jobs?limit=100' | jq -c '.items[] | {id, status, completed}'
echo "recordings stored: $(curl -sf 'localhost:8082/v1/robots/nao/recordings?limit=100' | jq '.items | length')"
echo "claims (job, worker instance):"
jq -r 'select(.message == "claimed the job") | "\(.span.job) \(.instance)"' "$logs/workers" | sort -n
echo "jobs the replicas ran: $(jq -r 'select(.message == "claimed the job")' "$logs/replicas" | wc -l)"
