#!/usr/bin/env bash
# Instructions per ray under valgrind --tool=callgrind: counts that do not move with the
# machine's load, to judge a change to the tracer. For each scene: the whole command's
# instructions at 640x480 minus those at 1x1 (parsing, building, writing the PNG: the same in
# both), over the rays the render reports. For the mesh: closest-hit traversal alone, over
# every 20th ray of `bench-rays` (heightfield and sphere): single rays (camera and random),
# and camera rays in packets (every 20th packet of 64).
#   usage: bench/callgrind.sh   (after cargo build --release; needs valgrind; BIN=... for
#   another build's binary)
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-target/release/raytree}
OUT=bench/out/callgrind
mkdir -p "$OUT"
ir() { # total instructions of a command (one rayon thread)
  RAYON_NUM_THREADS=1 valgrind --tool=callgrind --callgrind-out-file=/dev/null "$@" 2>&1 >/dev/null \
    | sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
}
sized() { # scene w h out
  python3 - "$1" "$2" "$3" "$4" <<'PY'
import json, sys
s = json.load(open(sys.argv[1])); s["camera"]["width"], s["camera"]["height"] = int(sys.argv[2]), int(sys.argv[3])
s.get("render", {}).pop("adaptive", None); s.setdefault("render", {})["samples"] = 1
json.dump(s, open(sys.argv[4], "w"))
PY
}
$BIN generate --level 4 -o "$OUT/sphereflake-4.json" >/dev/null
printf "%-16s %12s %14s %10s\n" scene rays instructions "per ray"
for s in scenes/whitted.json "$OUT/sphereflake-4.json" scenes/mesh.json scenes/dispersion.json; do
  name=$(basename "$s" .json)
  sized "$s" 640 480 "$OUT/$name-640.json"
  sized "$s" 1 1 "$OUT/$name-1.json"
  rays=$($BIN render "$OUT/$name-640.json" -o "$OUT/$name.png" 2>&1 | sed -n 's/.*: \([0-9]*\) rays.*/\1/p')
  big=$(ir $BIN render "$OUT/$name-640.json" -o "$OUT/$name.png")
  small=$(ir $BIN render "$OUT/$name-1.json" -o "$OUT/$name-1.png")
  printf "%-16s %12d %14d %10.0f\n" "$name" "$rays" $((big - small)) "$(echo "($big - $small) / $rays" | bc -l)"
done
for mesh in heightfield sphere; do
  # Rays of a set: the count after "of" on its line of bench-rays.
  count() { $BIN bench-rays --mesh $mesh --repeat 1 --every 20 | awk -v k="$1" '$1 == k {gsub("[);]","",$6); print $6}'; }
  under() { # instructions inside one function
    RAYON_NUM_THREADS=1 valgrind --tool=callgrind --callgrind-out-file=/dev/null \
      --toggle-collect="*Geometry*::$1" $BIN bench-rays --mesh $mesh --repeat 1 --every 20 2>&1 >/dev/null \
      | sed -n 's/.*Collected : \([0-9]*\).*/\1/p'
  }
  single=$(( $(count camera_single_closest_mrays) + $(count random_closest_mrays) ))
  total=$(under closest)
  printf "%-16s %12d %14d %10.0f\n" "$mesh mesh" "$single" "$total" "$(echo "$total / $single" | bc -l)"
  packets=$(count camera_closest_mrays)
  total=$(under closest_packet)
  printf "%-16s %12d %14d %10.0f\n" "$mesh, packets" "$packets" "$total" "$(echo "$total / $packets" | bc -l)"
done
