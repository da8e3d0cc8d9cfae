#!/usr/bin/env bash
# Where a primary-only render's instructions go, against the packet walk inside it and its
# exact primitive tests: the
# heightfield view of `raytree bench-rays` (its exported view.json: the mesh as a binary PLY,
# 1920x1080, no lights, max_depth 0) rendered under callgrind on one thread, and the
# instructions per ray of the render loop (render_rect, inclusive) and of the packet walk
# (Geometry::closest_packet).
# Counts that do not move with the machine's load: for judging a change to either.
#   usage: bench/render-path.sh   (after cargo build --release; needs valgrind; BIN=... for
#   another build's binary, whose sources must still be where it was built: the counts are read
#   from the annotated sources; builds before 2026-12-24's `bench-rays --triangles` do not
#   write view.json)
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-$PWD/target/release/raytree}
OUT=bench/out/render-path
mkdir -p "$OUT"
# The export writes the view as a scene too: view.json, its mesh the binary PLY view.ply.
$BIN bench-rays --mesh heightfield --export "$OUT" >/dev/null
RAYON_NUM_THREADS=1 valgrind --tool=callgrind --callgrind-out-file="$OUT/callgrind.out" \
  "$BIN" render "$OUT/view.json" -o "$OUT/view.png" >/dev/null 2>&1
rays=$((1920 * 1080))
# The annotated sources, whose call lines (`=> FILE:FUNCTION (Nx)`) give each call site's
# inclusive cost: summed, a function's whole cost (its own summary lines are split by the
# source file of the code inlined into it).
callgrind_annotate --auto=yes "$OUT/callgrind.out" 2>/dev/null > "$OUT/annotated.txt"
calls() { # FUNCTION-REGEX: "inclusive-cost calls", summed over its call sites
  grep -E "=> .*$1 \(" "$OUT/annotated.txt" \
    | sed -E 's/^ *([0-9,]+) .*\(([0-9,]+)x\).*/\1 \2/; s/,//g' \
    | awk '{ ir += $1; n += $2 } END { print ir + 0, n + 0 }'
}
per() { # a function's inclusive instructions per ray
  calls "$1" | awk -v r=$rays '{ printf "%.0f", $1 / r }'
}
printf "%-40s %s\n" "render loop (render_rect), per ray" "$(per 'frame::render_rect')"
printf "%-40s %s\n" "packet walk (closest_packet), per ray" "$(per 'query.rs:.*Geometry>::closest_packet')"
loop=$(per 'frame::render_rect')
walk=$(per 'query.rs:.*Geometry>::closest_packet')
prim=$(per 'tracer.rs:.*Tracer::primaries')
cam=$(per 'camera_rays.rs:.*camera_rays')
# Around the walk: the camera rays, the rest of a packet's tracing (its shade and
# bookkeeping), and the bands and tiles around the packets.
printf "%-40s %s\n" "camera rays (camera_rays), per ray" "$cam"
printf "%-40s %s\n" "packets' shade and bookkeeping, per ray" "$((prim - walk - cam))"
printf "%-40s %s\n" "bands and tiles around them, per ray" "$((loop - prim))"
printf "%-40s %s\n" "hit surfaces (Geometry::surface), per ray" "$(per 'prims.rs:.*Geometry>::surface')"
printf "%-40s %s\n" "local terms (Tracer::local), per ray" "$(per 'local.rs:.*Tracer>::local')"
printf "%-40s %s\n" "packet node tests (test_avx2), per ray" "$(per 'simd.rs:.*simd::test_avx2')"
# The exact f64 primitive tests: the calls of Geometry::intersect, and their cost.
read -r ir n < <(calls 'prims.rs:.*Geometry>::intersect')
printf "%-40s %s\n" "exact primitive tests (Geometry::intersect)" "$n, $((ir / rays)) a ray"
