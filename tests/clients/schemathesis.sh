#!/usr/bin/env bash
# Property-based tests of a live server with schemathesis, bounded in examples.
#
# Usage: schemathesis.sh BASE_URL WORK_DIR
#   BASE_URL  the server's root (http://127.0.0.1:PORT); its own GET /openapi.yaml is the
#             contract tested, so the run always matches the binary under test
#   WORK_DIR  scratch folder: the seeded config, hypothesis' state and the reports
#             (junit XML and ndjson events under WORK_DIR/report)
# Environment:
#   SCHEMATHESIS   the schemathesis executable (default: schemathesis on PATH)
#   PYTHON         the python with httpx, for seed.py (default: python3)
#   PROFEASM_TOKEN the server's token, if it has one
#   ST_MAX_EXAMPLES  examples per operation and phase (default 100: about a minute on 2 cores)
#   ST_SEED        hypothesis seed (default 1; "random" for a new one each run)
#   ST_WORKERS     concurrent workers (default 1: under worker threads, hypothesis's
#                  ast.parse hits CPython 3.11.7's "AST constructor recursion depth
#                  mismatch", gh-106905, and the run errors)
#
# The server is first seeded (seed.py) with a robot that has primitives, recordings, trials,
# an evaluation and a job, and the config seed.py writes makes generated robot, primitive, id
# and sequence values name them most of the time, so the deep paths are exercised too.
# Then two passes: every operation but DELETE, then only the DELETE operations, so the
# deletions cannot remove the seeded data while the other operations still need it.
#
# Checks: all of schemathesis' checks but
#   positive_data_acceptance  it wants every schema-valid request accepted, but this API
#                             answers 404/422 by design to valid-looking requests that name
#                             missing primitives, lack recordings, pass an unknown cursor,
#                             etc.; the 5xx and schema checks still run on those answers
#   object_level_authorization  there is a single token, no users to keep apart
#   max_response_time         no latency bound is promised
# and some operations are left out: streamJobEvents, whose body is an event stream that does
# not end for minutes (tests/api/simulations.rs follows it), and /docs with its files, static
# pages rather than API (tests/api/transport.rs checks them, browser.py renders them).
# Among those kept: not_a_server_error, status_code_conformance, content_type_conformance,
# response_schema_conformance, response_headers_conformance, negative_data_rejection,
# unsupported_method, allow_header_conformance, missing_required_header, ignored_auth,
# use_after_free and ensure_resource_availability (stateful phase, from inferred links).
set -euo pipefail

base_url=${1:?usage: schemathesis.sh BASE_URL WORK_DIR}
work=${2:?usage: schemathesis.sh BASE_URL WORK_DIR}
here=$(cd "$(dirname "$0")" && pwd)
st=${SCHEMATHESIS:-schemathesis}
py=${PYTHON:-python3}
max_examples=${ST_MAX_EXAMPLES:-100}
seed=${ST_SEED:-1}
workers=${ST_WORKERS:-1}
mkdir -p "$work"
cd "$work"   # hypothesis keeps its state in the current folder

token_args=()
auth_header=()
if [ -n "${PROFEASM_TOKEN:-}" ]; then
  token_args=(--token "$PROFEASM_TOKEN")
  auth_header=(-H "Authorization: Bearer $PROFEASM_TOKEN")
fi

"$py" "$here/seed.py" "$base_url" "$work/seeded.toml" "${token_args[@]}"

seed_args=()
[ "$seed" != random ] && seed_args=(--seed "$seed")

common=(
  run "$base_url/openapi.yaml" --url "$base_url"
  "${auth_header[@]}"
  --checks all
  --exclude-checks positive_data_acceptance,object_level_authorization
  --exclude-operation-id streamJobEvents
  --exclude-path-regex '^/docs'
  --max-examples "$max_examples"
  --workers "$workers"
  "${seed_args[@]}"
  --continue-on-failure
  --generation-database none
  --request-timeout 60
  --output-sanitize false
  --no-color
)

rc=0
echo "schemathesis pass 1: every operation but DELETE ($max_examples examples, seed $seed)"
"$st" --config-file "$work/seeded.toml" "${common[@]}" --exclude-method DELETE \
  --report junit,ndjson --report-dir "$work/report/pass1" || rc=1
echo "schemathesis pass 2: the DELETE operations"
"$st" --config-file "$work/seeded.toml" "${common[@]}" --include-method DELETE \
  --report junit,ndjson --report-dir "$work/report/pass2" || rc=1
exit $rc
