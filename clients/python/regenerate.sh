#!/usr/bin/env bash
# Regenerates profeasm_client/ (the generated half of the package) from the repository's
# openapi.yaml with openapi-python-client, pinned in tests/clients/requirements.txt.
#
# Usage: clients/python/regenerate.sh [--check]
#   --check  regenerate into a temporary folder and fail (exit 1, with the diff) when the
#            committed profeasm_client/ differs: CI runs this, so the package never lags the
#            contract.
# Environment: OPENAPI_PYTHON_CLIENT, the generator (default: openapi-python-client on PATH).
set -euo pipefail

here=$(cd "$(dirname "$0")" && pwd)
repo=$(cd "$here/../.." && pwd)
generator=${OPENAPI_PYTHON_CLIENT:-openapi-python-client}
scratch=$(mktemp -d "${TMPDIR:-/tmp}/profeasm-generate.XXXXXX")
trap 'rm -rf "$scratch"' EXIT

# --meta none: only the package; pyproject.toml and the hand-written half are ours.
"$generator" generate --path "$repo/openapi.yaml" --config "$here/openapi-python-client.yaml" \
  --meta none --output-path "$scratch/profeasm_client" > "$scratch/log" 2>&1 \
  || { cat "$scratch/log" >&2; exit 2; }
# With --meta none the generator writes no PEP 561 marker; the package is typed, so say so.
touch "$scratch/profeasm_client/py.typed"

if [ "${1:-}" = --check ]; then
  if ! diff -r "$here/profeasm_client" "$scratch/profeasm_client" > "$scratch/diff"; then
    echo "clients/python/profeasm_client is not what openapi.yaml generates; run clients/python/regenerate.sh" >&2
    head -50 "$scratch/diff" >&2
    exit 1
  fi
  echo "clients/python/profeasm_client matches openapi.yaml"
  exit 0
fi
rm -rf "$here/profeasm_client"
mv "$scratch/profeasm_client" "$here/profeasm_client"
echo "regenerated clients/python/profeasm_client"
