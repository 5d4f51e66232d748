#!/usr/bin/env bash
# Real clients against a live server, for CI (.ci/run) and by hand.
#
# Usage: tests/clients/run.sh PATH_TO_PROFEASM_BINARY
#
# Builds nothing: give it the binary (for example target/debug/profeasm after
# `cargo test --locked`, or target/release/profeasm). Stages, each timed:
#   venv          python3 -m venv + pip install -r requirements.txt (pinned)
#   hadolint      the Dockerfile, every finding fails
#   server        starts the binary on a free port with a temporary database and a token,
#                 waits for /healthz
#   contract      the served GET /openapi.yaml equals openapi.yaml (a stale binary fails here)
#   package       clients/python/regenerate.sh --check (the committed generated client is
#                 current), then pip install ./clients/python into the venv
#   walkthrough   walkthrough.py drives the documented walk-throughs through that client
#   pytest        the package's own tests (clients/python/tests) against the same server
#   mypy          mypy --strict over the package's hand-written half and its tests, and over
#                 the README example and walkthrough.py against the installed package
#                 (py.typed shipped)
#   readme        the example of clients/python/README.md, run against it from an empty
#                 directory (it must need no file of the repository)
#   browser       browser.py: the web page and /docs in headless Chromium (Selenium and
#                 Debian's chromium-driver), screenshots kept in $SCREENSHOTS
#   schemathesis  schemathesis.sh against a second, fresh server (seeded by seed.py)
# The servers are always stopped (trap). Exit status 0 only when every stage passed.
#
# Environment:
#   CLIENTS_VENV   the venv (default: target/clients-venv, under the ignored target/)
#   CLIENTS_WORK   scratch folder kept for inspection (default: a new temp dir, removed
#                  on success)
#   ST_MAX_EXAMPLES, ST_SEED, ST_WORKERS  passed on to schemathesis.sh
#   PYTHON         the interpreter that creates the venv (default: python3, 3.11 or newer)
#   SCREENSHOTS    where the browser stage's screenshots go, kept pass or fail (default:
#                  target/ci-artifacts/browser)
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
binary=${1:?usage: tests/clients/run.sh PATH_TO_PROFEASM_BINARY}
binary=$(cd "$(dirname "$binary")" && pwd)/$(basename "$binary")
[ -x "$binary" ] || { echo "run.sh: $binary is not an executable" >&2; exit 2; }
venv=${CLIENTS_VENV:-$repo/target/clients-venv}
work_given=${CLIENTS_WORK:-}
work=${CLIENTS_WORK:-$(mktemp -d "${TMPDIR:-/tmp}/profeasm-clients.XXXXXX")}
mkdir -p "$work"
token=ci-token-$$-$RANDOM

server_pids=()
cleanup() {
  local pid
  for pid in "${server_pids[@]}"; do
    if kill -0 "$pid" 2>/dev/null; then
      kill -TERM "$pid" 2>/dev/null || true
      # drain-seconds is 2, so it is gone within a few seconds; then make sure
      for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.1; done
      kill -KILL "$pid" 2>/dev/null || true
    fi
  done
}
trap cleanup EXIT
trap 'exit 130' INT TERM

timings=()
failed=()
stage() {  # stage NAME COMMAND...: runs and times one stage; a failure is recorded, and stops the run
  local name=$1; shift
  local t0=$SECONDS rc=0
  echo "=== $name"
  "$@" || rc=$?
  local dt=$((SECONDS - t0))
  timings+=("$(printf '%-13s %4d s  %s' "$name" "$dt" "$([ $rc -eq 0 ] && echo ok || echo "FAILED ($rc)")")")
  if [ $rc -ne 0 ]; then
    failed+=("$name")
    return $rc
  fi
}
summary() {
  echo "=== timings"
  printf '%s\n' "${timings[@]}"
  [ ${#failed[@]} -eq 0 ] || echo "failed stages: ${failed[*]}; logs and reports in $work"
  echo "clients: $(( ${#timings[@]} - ${#failed[@]} )) passed, ${#failed[@]} failed"
}

free_port() {
  "${PYTHON:-python3}" -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1]); s.close()'
}

start_server() {  # start_server NAME: sets $base_url to a fresh server with its own database
  local name=$1 port
  port=$(free_port)
  PROFEASM_LOG=${PROFEASM_LOG:-info,sqlx=warn} "$binary" serve --addr "127.0.0.1:$port" --db "$work/$name.db" \
    --token "$token" --drain-seconds 2 >"$work/$name.log" 2>&1 &
  server_pids+=($!)
  base_url=http://127.0.0.1:$port
  for _ in $(seq 300); do
    if curl -fsS -o /dev/null "$base_url/healthz" 2>/dev/null; then
      echo "$name server on $base_url (log $work/$name.log)"
      return 0
    fi
    kill -0 "${server_pids[-1]}" 2>/dev/null || { echo "the $name server exited:"; tail -20 "$work/$name.log"; return 1; }
    sleep 0.1
  done
  echo "the $name server did not answer /healthz within 30 s"; tail -20 "$work/$name.log"; return 1
}

make_venv() {
  if [ ! -x "$venv/bin/python" ]; then
    "${PYTHON:-python3}" -m venv "$venv"
  fi
  "$venv/bin/python" -m pip install --quiet --disable-pip-version-check -r "$here/requirements.txt"
}

contract() {
  curl -fsS "$base_url/openapi.yaml" -o "$work/served-openapi.yaml"
  if ! cmp -s "$work/served-openapi.yaml" "$repo/openapi.yaml"; then
    echo "the server's GET /openapi.yaml differs from openapi.yaml (is the binary stale?):"
    diff -u "$repo/openapi.yaml" "$work/served-openapi.yaml" | head -40
    return 1
  fi
}

package() {  # the committed client is what openapi.yaml generates; then it installs
  OPENAPI_PYTHON_CLIENT="$venv/bin/openapi-python-client" bash "$repo/clients/python/regenerate.sh" --check
  "$venv/bin/python" -m pip install --quiet --disable-pip-version-check --force-reinstall --no-deps \
    "$repo/clients/python"
}

walkthrough() {
  "$venv/bin/python" "$here/walkthrough.py" "$base_url" --token "$token"
}

package_tests() {
  (cd "$repo" && PROFEASM_URL="$base_url" PROFEASM_TOKEN="$token" \
    "$venv/bin/python" -m pytest -q -p no:cacheprovider clients/python/tests)
}

extract_readme_example() {  # the python block of clients/python/README.md, into $work/readme/
  mkdir -p "$work/readme"
  "$venv/bin/python" - "$repo/clients/python/README.md" > "$work/readme/example.py" <<'PY'
import re, sys
blocks = re.findall(r"```python\n(.*?)```", open(sys.argv[1]).read(), re.S)
assert len(blocks) == 1, f"{len(blocks)} python blocks"
print(blocks[0])
PY
}

type_check() {
  # The package's own half and tests, importing the generated half from the source tree...
  (cd "$repo/clients/python" && "$venv/bin/mypy" --strict --cache-dir "$work/mypy-cache" profeasm tests)
  # ...and the README example and the walk-through against the installed package: both
  # halves must ship py.typed.
  extract_readme_example
  (cd "$work/readme" && "$venv/bin/mypy" --strict --cache-dir "$work/mypy-cache-installed" example.py)
  (cd "$here" && "$venv/bin/mypy" --strict --cache-dir "$work/mypy-cache-installed" walkthrough.py)
}

readme_example() {  # run from an empty directory: it must need no file of the repository
  extract_readme_example
  (cd "$work/readme" && PROFEASM_URL="$base_url" PROFEASM_TOKEN="$token" "$venv/bin/python" example.py)
}

browser_test() {
  "$venv/bin/python" "$here/browser.py" "$base_url" --token "$token" \
    --screenshots "${SCREENSHOTS:-$repo/target/ci-artifacts/browser}"
}

schemathesis() {
  SCHEMATHESIS="$venv/bin/schemathesis" PYTHON="$venv/bin/python" PROFEASM_TOKEN="$token" \
    bash "$here/schemathesis.sh" "$base_url" "$work/schemathesis"
}

run_all() {
  stage venv make_venv || return 1
  stage hadolint "$venv/bin/hadolint" "$repo/Dockerfile" || true
  stage server start_server walkthrough || return 1
  stage contract contract || true
  stage package package || return 1
  stage walkthrough walkthrough || true
  stage pytest package_tests || true
  stage mypy type_check || true
  stage readme readme_example || true
  stage browser browser_test || true
  stage server2 start_server schemathesis || return 1
  stage schemathesis schemathesis || true
}

t_all=$SECONDS
run_all || true
summary
echo "total $((SECONDS - t_all)) s"
cleanup
if [ ${#failed[@]} -eq 0 ]; then
  [ -n "$work_given" ] || rm -rf "$work"
  exit 0
fi
exit 1
