#!/usr/bin/env bash
# raytree against Embree on the same million-triangle mesh and the same rays:
# `raytree bench-rays --export` writes both, then raytree, Embree 3 called from C
# (bench/embree/embree3.c against Debian's libembree-dev: rtcIntersect16/8/1, rtcOccluded1)
# and Embree 4 through Python (embreex, from PyPI: rtcIntersect1/rtcOccluded1) run in
# alternation, ROUNDS times each (each run itself best of 3), and the best of each figure is
# kept. Two threads each. Missing Embree 3 headers or embreex: that column is left out.
#   usage: bench/embree/compare.sh [sphere|heightfield] [ROUNDS]   (after cargo build --release)
set -euo pipefail
cd "$(dirname "$0")/../.."
MESH=${1:-heightfield}
ROUNDS=${2:-3}
BIN=target/release/raytree
VENV=bench/embree/.venv
OUT=bench/embree/out
DATA=$OUT/$MESH
mkdir -p "$DATA"
C3=""
if [ -f /usr/include/embree3/rtcore.h ]; then
  cc -O2 -fopenmp bench/embree/embree3.c -lembree3 -lm -o "$OUT/embree3"
  C3="$OUT/embree3"
else
  echo "no Embree 3 headers (apt-get install libembree-dev): its column is left out" >&2
fi
PY=""
if [ -x "$VENV/bin/python" ] || { python3 -m venv "$VENV" && "$VENV/bin/pip" install -q embreex numpy; }; then
  PY="$VENV/bin/python"
fi
# Written every time: the files follow the ray sets of this build (camera rays in 8×8 blocks).
$BIN bench-rays --mesh "$MESH" --export "$DATA"
declare -A rt c3 ex
keep() { # array figure value: keep the larger rate
  local -n a=$1
  if [ -z "${a[$2]:-}" ] || (( $(echo "$3 > ${a[$2]}" | bc -l) )); then a[$2]=$3; fi
}
for _ in $(seq "$ROUNDS"); do
  while read -r k v _; do keep rt "$k" "$v"; done < <($BIN bench-rays --mesh "$MESH" | grep _mrays)
  if [ -n "$C3" ]; then
    while read -r k v _; do keep c3 "$k" "$v"; done < <(OMP_NUM_THREADS=2 "$C3" "$DATA" 3 | grep _mrays)
  fi
  if [ -n "$PY" ]; then
    while read -r k v _; do keep ex "$k" "$v"; done < <("$PY" bench/embree/trace.py "$DATA" | grep _mrays)
  fi
done
ratio() { if [ -n "${2:-}" ]; then printf "%8.2f" "$(echo "$1 / $2" | bc -l)"; else printf "%8s" "-"; fi; }
rate() { if [ -n "${1:-}" ]; then printf "%10.3f" "$1"; else printf "%10s" "-"; fi; }
echo "$MESH mesh, M rays/s (ratio: raytree over the other; above 1, raytree is faster)"
printf "%-34s %10s %10s %8s %10s %8s\n" "rays" raytree "embree3 C" ratio embreex ratio
# Each raytree figure against Embree's nearest: camera packets against rtcIntersect16, one by
# one against rtcIntersect1, the full render of the view against rtcIntersect16 too.
row() { # label raytree-key embree3-key embreex-key
  local r=${rt[$2]:-} c=${c3[$3]:-} e=${ex[$4]:-}
  printf "%-34s %s %s %s %s %s\n" "$1" "$(rate "$r")" "$(rate "$c")" "$(ratio "$r" "$c")" "$(rate "$e")" "$(ratio "$r" "$e")"
}
row "camera, packets (64 / rtcIntersect16)" camera_closest_mrays camera_packet16_closest_mrays none
row "camera, packets (64 / rtcIntersect8)" camera_closest_mrays camera_packet8_closest_mrays none
row "camera, one by one" camera_single_closest_mrays camera_closest_mrays camera_closest_mrays
row "random, closest hit" random_closest_mrays random_closest_mrays random_closest_mrays
row "random, any hit" random_any_mrays random_any_mrays random_any_mrays
row "render of the view / rtcIntersect16" render_mrays camera_packet16_closest_mrays none
