#!/usr/bin/env bash
# raytree against Embree 4 (embreex, from PyPI) on the same million-triangle mesh and the same
# rays: `raytree bench-rays --export` writes both, then the two programs run in alternation,
# ROUNDS times each (each run itself best of 3), and the best of each figure is kept.
#   usage: bench/embree/compare.sh [sphere|heightfield] [ROUNDS]   (after cargo build --release)
set -euo pipefail
cd "$(dirname "$0")/../.."
MESH=${1:-heightfield}
ROUNDS=${2:-3}
BIN=target/release/raytree
VENV=bench/embree/.venv
DATA=bench/embree/out/$MESH
if [ ! -x "$VENV/bin/python" ]; then
  python3 -m venv "$VENV"
  "$VENV/bin/pip" install -q embreex numpy
fi
mkdir -p "$DATA"
# Written every time: the files follow the ray sets of this build (camera rays in 8×8 blocks).
$BIN bench-rays --mesh "$MESH" --export "$DATA"
declare -A rt em
keep() { # array figure value: keep the larger rate
  local -n a=$1
  if [ -z "${a[$2]:-}" ] || (( $(echo "$3 > ${a[$2]}" | bc -l) )); then a[$2]=$3; fi
}
for _ in $(seq "$ROUNDS"); do
  while read -r k v _; do keep rt "$k" "$v"; done < <($BIN bench-rays --mesh "$MESH" | grep _mrays)
  while read -r k v _; do keep em "$k" "$v"; done < <("$VENV/bin/python" bench/embree/trace.py "$DATA" | grep _mrays)
done
printf "%-28s %12s %12s %8s\n" "$MESH mesh, M rays/s" raytree embree ratio
# raytree's camera rays twice: in packets of 64 (its render path) and one by one; Embree's
# one by one (rtcIntersect1) in the same order.
for k in camera_closest_mrays camera_single_closest_mrays random_closest_mrays random_any_mrays; do
  e=${k/camera_single/camera}
  printf "%-28s %12.3f %12.3f %8.2f\n" "$k" "${rt[$k]}" "${em[$e]}" "$(echo "${rt[$k]} / ${em[$e]}" | bc -l)"
done
