#!/usr/bin/env bash
# Rendering through Redis workers against rendering in process (BENCHMARKS.md,
# "Distributed: Redis workers"): sphereflake level 4 at 1280x960, one redis-server without
# persistence on a free loopback port, workers on this machine; hyperfine for the times, and
# Redis's INFO commandstats for the operations per tile.
#   usage: bench/distributed.sh [RUNS] [BIN]   (after cargo build --release; needs
#          redis-server, hyperfine, python3)
set -euo pipefail
cd "$(dirname "$0")/.."
RUNS=${1:-10}
BIN=$(realpath "${2:-target/release/raytree}")
OUT=bench/out/distributed
mkdir -p "$OUT"
SCENE="$OUT/sf4.json"
[ -f "$SCENE" ] || "$BIN" generate --level 4 --width 1280 --height 960 -o "$SCENE" >/dev/null
PORT=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
URL="redis://127.0.0.1:$PORT/"
redis-server --port "$PORT" --bind 127.0.0.1 --save '' --appendonly no >"$OUT/redis.log" 2>&1 &
REDIS=$!
WORKERS=()
cleanup() {
  kill "${WORKERS[@]}" 2>/dev/null || true
  kill "$REDIS" 2>/dev/null || true
}
trap cleanup EXIT
for _ in $(seq 100); do redis-cli -p "$PORT" ping >/dev/null 2>&1 && break; sleep 0.05; done
worker() { "$BIN" worker --redis "$URL" "$@" >/dev/null 2>&1 & WORKERS+=($!); sleep 0.3; }
stop_workers() { kill "${WORKERS[@]}" 2>/dev/null || true; wait "${WORKERS[@]}" 2>/dev/null || true; WORKERS=(); }

echo "== in process against one worker of every core (alternating)"
worker --consumer all
hyperfine -N -w 2 -r "$RUNS" \
  "$BIN render $SCENE -o $OUT/local.png" \
  "$BIN render $SCENE --redis $URL -o $OUT/redis.png"
cmp "$OUT/local.png" "$OUT/redis.png" && echo "the PNGs are identical"
echo "== Redis operations over those frames"
redis-cli -p "$PORT" info commandstats | grep '^cmdstat_' | sed 's/,rejected_calls.*//'
redis-cli -p "$PORT" config resetstat >/dev/null

echo "== over HTTP: an embedded server against an API node on Redis with that worker"
free_port() { python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])'; }
EMB=$(free_port); NODE=$(free_port)
"$BIN" serve --addr "127.0.0.1:$EMB" >/dev/null 2>&1 & WORKERS+=($!)
"$BIN" serve --addr "127.0.0.1:$NODE" --redis "$URL" >/dev/null 2>&1 & WORKERS+=($!)
sleep 1
post() { echo "curl -sf -o $OUT/http-$1.png -H content-type:application/json --data-binary @$SCENE http://127.0.0.1:$2/v1/renders?wait=true&cache=false"; }
hyperfine -N -w 2 -r "$RUNS" "$(post embedded "$EMB")" "$(post redis "$NODE")"
cmp "$OUT/http-embedded.png" "$OUT/http-redis.png" && echo "the PNGs are identical"
echo "== Redis operations over those frames"
redis-cli -p "$PORT" info commandstats | grep '^cmdstat_' | sed 's/,rejected_calls.*//'
stop_workers

echo "== one single-threaded worker, then two"
worker --consumer one --threads 1
hyperfine -N -w 1 -r "$RUNS" "$BIN render $SCENE --redis $URL -o $OUT/redis.png"
worker --consumer two --threads 1
hyperfine -N -w 1 -r "$RUNS" "$BIN render $SCENE --redis $URL -o $OUT/redis.png"
