#!/usr/bin/env bash
# raytree against POV-Ray 3.7 on the same machine: the sphereflake (SPD "balls") at levels
# 3, 4 and 5 and the Whitted scene (1280x960 and 1920x1080), same camera, lights and materials, anti-aliasing off,
# two threads. The two programs run in alternation, REPS times each; the best time counts.
# "net" subtracts each program's start-up, measured on a 1×1 render of an empty scene.
#   usage: bench/povray/compare.sh [REPS]   (after cargo build --release; needs povray)
set -euo pipefail
cd "$(dirname "$0")/../.."
REPS=${1:-3}
BIN=target/release/raytree
OUT=bench/povray/out
mkdir -p "$OUT"
command -v povray >/dev/null || { echo "povray is not installed (apt-get install povray)" >&2; exit 1; }

now() { date +%s.%N; }
best() { # best wall time of a command, REPS runs
  local b=999999 s e t
  for _ in $(seq "$REPS"); do
    s=$(now); "$@" >/dev/null 2>&1; e=$(now)
    t=$(echo "$e - $s" | bc -l); if (( $(echo "$t < $b" | bc -l) )); then b=$t; fi
  done
  echo "$b"
}
pov() { povray "+I$1" "+O$2" "+W$3" "+H$4" -A +WT2 -D -V -GA +FN; }

# Start-up: an empty scene at 1×1.
echo 'camera { location <0,0,-1> look_at <0,0,0> } background { rgb 0 }' > "$OUT/empty.pov"
echo '{"camera": {"width": 1, "height": 1}, "objects": []}' > "$OUT/empty.json"
pov_start=$(best pov "$OUT/empty.pov" "$OUT/empty-pov.png" 1 1)
rt_start=$(best $BIN render "$OUT/empty.json" -o "$OUT/empty-rt.png")

printf "%-14s %-9s %9s %9s %9s %9s %8s %8s\n" scene size pov_s pov_net rt_s rt_net ratio ratio_net
run() { # name json pov w h
  local name=$1 json=$2 povf=$3 w=$4 h=$5 p r
  p=999999; r=999999
  for _ in $(seq "$REPS"); do  # alternate the two programs
    local t; t=$(REPS=1 best pov "$povf" "$OUT/$name-pov.png" "$w" "$h"); (( $(echo "$t < $p" | bc -l) )) && p=$t
    t=$(REPS=1 best $BIN render "$json" -o "$OUT/$name-rt.png"); (( $(echo "$t < $r" | bc -l) )) && r=$t
  done
  local pn rn
  pn=$(echo "$p - $pov_start" | bc -l); rn=$(echo "$r - $rt_start" | bc -l)
  printf "%-14s %-9s %9.3f %9.3f %9.3f %9.3f %8.2f %8.2f\n" "$name" "${w}x$h" "$p" "$pn" "$r" "$rn" \
    "$(echo "$p / $r" | bc -l)" "$(echo "$pn / $rn" | bc -l)"
}
for level in 3 4 5; do
  for size in 640x480 1280x960; do
    w=${size%x*}; h=${size#*x}
    $BIN generate --level "$level" --width "$w" --height "$h" -o "$OUT/sf$level-$size.json" --pov "$OUT/sf$level-$size.pov"
    run "sphereflake-$level" "$OUT/sf$level-$size.json" "$OUT/sf$level-$size.pov" "$w" "$h"
  done
done
# The Whitted scene at the issue's 1280x960 and at 1920x1080.
for size in 1280x960 1920x1080; do
  w=${size%x*}; h=${size#*x}
  python3 - "$OUT/whitted-$size.json" "$w" "$h" <<'PY'
import json, sys
s = json.load(open("scenes/whitted.json")); s["camera"]["width"], s["camera"]["height"] = int(sys.argv[2]), int(sys.argv[3])
json.dump(s, open(sys.argv[1], "w"))
PY
  $BIN pov "$OUT/whitted-$size.json" -o "$OUT/whitted-$size.pov"
  run whitted "$OUT/whitted-$size.json" "$OUT/whitted-$size.pov" "$w" "$h"
done
echo "pictures: $OUT/*-pov.png and $OUT/*-rt.png; start-up: povray ${pov_start}s, raytree ${rt_start}s"
