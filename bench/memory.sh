#!/usr/bin/env bash
# Resident memory of `raytree serve` around a burst of large scenes: a heightfield mesh of
# 1.6 M triangles (a 93 MB body) posted N times at once with ?wait=true, then every job
# deleted. Prints the idle, peak (sampled every 50 ms) and after-delete RSS; "after" is
# read 12 s after the deletes, once tokio's idle blocking threads (which parsed) have gone.
#   usage: bench/memory.sh [N] [BIN]   (after cargo build --release; needs python3, curl)
set -euo pipefail
cd "$(dirname "$0")/.."
N=${1:-6}
BIN=${2:-target/release/raytree}
OUT=bench/out/memory
mkdir -p "$OUT"
[ -f "$OUT/mesh.json" ] || python3 - "$OUT/mesh.json" <<'PY'
import json, math, sys
n = 900
pos = [[i / n * 2 - 1, 0.1 * math.sin(9 * (i / n * 2 - 1)) * math.cos(7 * (j / n * 2 - 1)), j / n * 2 - 1]
       for j in range(n + 1) for i in range(n + 1)]
tris = []
for j in range(n):
    for i in range(n):
        a = j * (n + 1) + i
        tris += [[a, a + n + 1, a + 1], [a + 1, a + n + 1, a + n + 2]]
s = {"camera": {"eye": [0, 1.5, -2], "look_at": [0, 0, 0], "up": [0, 1, 0], "width": 64, "height": 48},
     "materials": {"m": {}}, "objects": [{"type": "mesh", "positions": pos, "triangles": tris, "material": "m"}]}
json.dump(s, open(sys.argv[1], "w"))
PY
PORT=$(python3 -c 'import socket; s=socket.socket(); s.bind(("127.0.0.1", 0)); print(s.getsockname()[1])')
$BIN serve --addr 127.0.0.1:$PORT --max-body-bytes 200000000 --result-memory-mb 2048 >"$OUT/server.log" 2>&1 &
PID=$!
trap 'kill $PID 2>/dev/null || true' EXIT
for _ in $(seq 100); do curl -sf "http://127.0.0.1:$PORT/healthz" >/dev/null && break; sleep 0.05; done
rss() { awk '/VmRSS/{print $2}' "/proc/$PID/status"; }
idle=$(rss)
: >"$OUT/samples"
( while kill -0 $PID 2>/dev/null; do rss >>"$OUT/samples" 2>/dev/null || true; sleep 0.05; done ) &
SAMPLER=$!
pids=()
for i in $(seq "$N"); do
  curl -s -X POST -H 'Content-Type: application/json' --data-binary @"$OUT/mesh.json" \
    "http://127.0.0.1:$PORT/v1/renders?wait=true" -o "$OUT/out$i.png" -D "$OUT/head$i.txt" &
  pids+=($!)
done
wait "${pids[@]}"
for i in $(seq "$N"); do
  id=$(grep -i '^x-raytree-job' "$OUT/head$i.txt" | awk '{print $2}' | tr -d '\r')
  [ -n "$id" ] && curl -s -X DELETE "http://127.0.0.1:$PORT/v1/renders/$id" >/dev/null
done
sleep 12
after=$(rss)
kill $SAMPLER 2>/dev/null || true
peak=$(sort -n "$OUT/samples" | tail -1)
body=$(stat -c %s "$OUT/mesh.json")
printf "bodies %d of %d MB: idle %d MB, peak %d MB (%.1fx the bodies in flight), after delete %d MB\n" \
  "$N" $((body / 1000000)) $((idle / 1024)) $((peak / 1024)) "$(echo "$peak * 1024 / ($body * $N)" | bc -l)" $((after / 1024))
