#!/usr/bin/env bash
# Where a primary-only render's instructions go, against the packet walk inside it and its
# exact primitive tests: the
# heightfield view of `raytree bench-rays` (its exported mesh as a binary PLY, 1920x1080, no
# lights, max_depth 0) rendered under callgrind on one thread, and the instructions per ray of
# the render loop (render_rect, inclusive) and of the packet walk (Geometry::closest_packet).
# Counts that do not move with the machine's load: for judging a change to either.
#   usage: bench/render-path.sh   (after cargo build --release; needs valgrind; BIN=... for
#   another build's binary, whose sources must still be where it was built: the counts are read
#   from the annotated sources)
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-$PWD/target/release/raytree}
OUT=bench/out/render-path
mkdir -p "$OUT"
$BIN bench-rays --mesh heightfield --export "$OUT" >/dev/null
python3 - "$OUT" <<'PY'
import json, struct, sys
d = sys.argv[1]
pos = open(f"{d}/positions.f64", "rb").read()
tri = open(f"{d}/triangles.u32", "rb").read()
nv, nt = len(pos) // 24, len(tri) // 12
with open(f"{d}/view.ply", "wb") as f:
    f.write((f"ply\nformat binary_little_endian 1.0\nelement vertex {nv}\n"
             "property double x\nproperty double y\nproperty double z\n"
             f"element face {nt}\nproperty list uchar uint vertex_indices\nend_header\n").encode())
    f.write(pos)
    f.write(b"".join(b"\x03" + tri[12 * i:12 * i + 12] for i in range(nt)))
json.dump({"camera": {"eye": [0, 1.1, -1.6], "look_at": [0, -0.1, 0.1], "up": [0, 1, 0],
                      "fov_y": 45, "width": 1920, "height": 1080},
           "render": {"max_depth": 0}, "background": [0, 0, 0], "ambient": [0.1, 0.1, 0.1],
           "lights": [], "materials": {"m": {}},
           "objects": [{"type": "mesh", "file": "view.ply", "material": "m"}]},
          open(f"{d}/view.json", "w"))
PY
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
printf "%-40s %s\n" "hit surfaces (Geometry::surface), per ray" "$(per 'prims.rs:.*Geometry>::surface')"
printf "%-40s %s\n" "local terms (Tracer::local), per ray" "$(per 'local.rs:.*Tracer>::local')"
printf "%-40s %s\n" "packet node tests (test_avx2), per ray" "$(per 'simd.rs:.*simd::test_avx2')"
# The exact f64 primitive tests: the calls of Geometry::intersect, and their cost.
read -r ir n < <(calls 'prims.rs:.*Geometry>::intersect')
printf "%-40s %s\n" "exact primitive tests (Geometry::intersect)" "$n, $((ir / rays)) a ray"
