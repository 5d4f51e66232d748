#!/usr/bin/env bash
# A throwaway PostgreSQL 15 cluster for the tests and benchmarks: in a new temporary folder,
# on a free port of 127.0.0.1, as the `postgres` user (PostgreSQL refuses to run as root).
#
#   eval "$(bash .ci/postgres.sh start)"   # exports PROFEASM_TEST_POSTGRES and PROFEASM_PG_DIR
#   bash .ci/postgres.sh stop "$PROFEASM_PG_DIR"
#
# `start --durable` keeps PostgreSQL's crash-safe defaults (fsync, synchronous commit) for
# measurements; without it the cluster trades durability for speed, as tests may.
# The packages are installed with apt-get when they are missing.
set -euo pipefail

pg_bin=/usr/lib/postgresql/15/bin

ensure_packages() {
    [ -x "$pg_bin/initdb" ] && return
    echo "installing PostgreSQL 15 (apt-get)" >&2
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq >&2
    apt-get install -y -qq postgresql-15 >&2 || apt-get install -y -qq postgresql >&2
}

# Runs a command as the cluster's owner: `postgres` when we are root, else ourselves.
as_owner() {
    if [ "$(id -u)" = 0 ]; then
        runuser -u postgres -- "$@"
    else
        "$@"
    fi
}

free_port() {
    python3 -c 'import socket; s = socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'
}

start() {
    local durable=0
    [ "${1:-}" = --durable ] && durable=1
    ensure_packages
    local dir port settings
    dir=$(mktemp -d "${TMPDIR:-/tmp}/profeasm-pg.XXXXXX")
    chmod 755 "$dir"
    [ "$(id -u)" = 0 ] && chown postgres: "$dir"
    port=$(free_port)
    as_owner "$pg_bin/initdb" -D "$dir/data" -U postgres -A trust -E UTF8 --no-sync >"$dir/initdb.log" 2>&1 \
        || { cat "$dir/initdb.log" >&2; exit 1; }
    settings="-p $port -k $dir -c listen_addresses=127.0.0.1 -c max_connections=300"
    if [ "$durable" = 0 ]; then
        settings="$settings -c fsync=off -c synchronous_commit=off -c full_page_writes=off"
    fi
    as_owner "$pg_bin/pg_ctl" -D "$dir/data" -o "$settings" -l "$dir/server.log" -w -t 60 start >/dev/null \
        || { cat "$dir/server.log" >&2; exit 1; }
    echo "export PROFEASM_TEST_POSTGRES=postgres://postgres@127.0.0.1:$port/postgres"
    echo "export PROFEASM_PG_DIR=$dir"
    echo "PostgreSQL 15 on 127.0.0.1:$port in $dir (durable=$durable)" >&2
}

stop() {
    local dir=${1:?the cluster folder}
    [ -d "$dir/data" ] && as_owner "$pg_bin/pg_ctl" -D "$dir/data" -m immediate -w stop >/dev/null 2>&1 || true
    rm -rf "$dir"
}

case "${1:-}" in
    start) shift; start "$@" ;;
    stop) shift; stop "$@" ;;
    *) echo "usage: $0 start [--durable] | stop DIR" >&2; exit 2 ;;
esac
