#!/usr/bin/env bash
# raytree against Embree 3 (C) as the mesh grows: heightfields of about 20k, 200k, 1M, 4M and
# 10M triangles under the same camera (1920x1080). For each size, ROUNDS times in alternation
# (best kept): `raytree bench-rays --triangles N` (camera rays in packets, and the primary-only
# render of the view through the whole render path) and the C harness bench/embree/embree3.c
# on the same exported rays (rtcIntersect16), two threads each. Then the peak resident memory
# of `raytree render` of the exported view (the mesh read from its binary PLY) and of the C
# harness (Embree's scene with its input arrays and the rays).
#   usage: bench/embree/sweep.sh [ROUNDS [SIZE...]]   (after cargo build --release; needs
#   libembree-dev; the larger sizes write ~0.5 GB each under bench/embree/out/sweep)
set -euo pipefail
cd "$(dirname "$0")/../.."
ROUNDS=${1:-2}
shift || true
SIZES=${*:-20000 200000 1000000 4000000 10000000}
BIN=target/release/raytree
OUT=bench/embree/out/sweep
C3=bench/embree/out/embree3
mkdir -p "$OUT"
cc -O2 -fopenmp bench/embree/embree3.c -lembree3 -lm -o "$C3"
field() { awk -v k="$1" '$1 == k { print $2 }'; }
max() { if [ -z "$1" ] || (( $(echo "$2 > $1" | bc -l) )); then echo "$2"; else echo "$1"; fi; }
echo "M rays/s, best of $ROUNDS alternating rounds; ratios raytree over Embree (above 1: raytree faster)"
printf "%10s %9s %9s %9s %7s %7s %9s %9s %7s %7s\n" triangles packets render embree16 pk/em \
  rd/em "rt MiB" "em MiB" "rt B/t" "em B/t"
for n in $SIZES; do
  d=$OUT/$n
  $BIN bench-rays --mesh heightfield --triangles "$n" --export "$d" >/dev/null
  tris=$(($(stat -c %s "$d/triangles.u32") / 12))
  pk="" rd="" em=""
  for _ in $(seq "$ROUNDS"); do
    out=$($BIN bench-rays --mesh heightfield --triangles "$n")
    pk=$(max "$pk" "$(field camera_closest_mrays <<<"$out")")
    rd=$(max "$rd" "$(field render_mrays <<<"$out")")
    e=$(OMP_NUM_THREADS=2 "$C3" "$d" 3 | field camera_packet16_closest_mrays)
    em=$(max "$em" "$e")
  done
  rt_kb=$(/usr/bin/time -f %M "$BIN" render "$d/view.json" -o "$d/view.png" 2>&1 >/dev/null | tail -1)
  em_kb=$(OMP_NUM_THREADS=2 /usr/bin/time -f %M "$C3" "$d" 1 2>&1 >/dev/null | tail -1)
  printf "%10d %9.2f %9.2f %9.2f %7.2f %7.2f %9.0f %9.0f %7.0f %7.0f\n" "$tris" "$pk" "$rd" "$em" \
    "$(echo "$pk / $em" | bc -l)" "$(echo "$rd / $em" | bc -l)" "$((rt_kb / 1024))" \
    "$((em_kb / 1024))" "$(echo "$rt_kb * 1024 / $tris" | bc -l)" "$(echo "$em_kb * 1024 / $tris" | bc -l)"
done
