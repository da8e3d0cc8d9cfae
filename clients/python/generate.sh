#!/usr/bin/env bash
# Generates the Python client (clients/python/raytree-client) from api/openapi.json, the
# document raytree serves with its default settings (`raytree openapi`), with openapi-python-client
# in a virtualenv of its own. .ci/run runs it into a temporary folder and fails when the
# committed client differs: regenerate with this script after changing the API.
#   usage: clients/python/generate.sh [OUT_DIR]
set -euo pipefail
cd "$(dirname "$0")/../.."
out=${1:-clients/python/raytree-client}
venv="${XDG_CACHE_HOME:-$HOME/.cache}/raytree-ci/openapi-python-client"
if [ ! -x "$venv/bin/openapi-python-client" ]; then
  python3 -m venv "$venv"
  "$venv/bin/pip" install -q 'openapi-python-client==0.29.1'
fi
spec=api/openapi.json
rm -rf "$out"
# Without ruff on the PATH the generator leaves its output unformatted, the same everywhere.
# clients/python/config.yaml types the PNG answers as bytes and names classes by title.
log=$(mktemp)
env PATH="/usr/bin:/bin" "$venv/bin/openapi-python-client" generate --path "$spec" \
  --output-path "$out" --meta setup --config clients/python/config.yaml >"$log" 2>&1 || { cat "$log"; exit 1; }
rm -f "$log"
# The package's README is ours, not the generator's boilerplate.
cp clients/python/README.md "$out/README.md"
