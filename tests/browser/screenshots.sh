#!/usr/bin/env bash
# Regenerate docs/images/explorer/*.png: builds raytree, serves it on a free loopback port and
# drives the explorer in headless Chromium (tests/browser/screenshots.mjs). Needs what the
# browser test needs: node with playwright-core on NODE_PATH, and chromium (CHROMIUM).
set -euo pipefail
cd "$(dirname "$0")/../.."
cargo build --release --quiet
port=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
target="${CARGO_TARGET_DIR:-target}"
"$target/release/raytree" serve --addr "127.0.0.1:$port" >/dev/null 2>&1 &
server=$!
trap 'kill $server 2>/dev/null || true' EXIT
for _ in $(seq 100); do (echo > "/dev/tcp/127.0.0.1/$port") 2>/dev/null && break; sleep 0.1; done
node tests/browser/screenshots.mjs "http://127.0.0.1:$port" docs/images/explorer
