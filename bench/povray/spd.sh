#!/usr/bin/env bash
# raytree against POV-Ray 3.7 on the Standard Procedural Databases as Eric Haines' own
# generators write them: each database at its standard size (the generator's default -s),
# raytree reading the NFF (-r 1), POV-Ray the same generator's POV-Ray output (-r 4), both at
# 512x512 (the NFF's own resolution), anti-aliasing off, two threads. The two programs run in
# alternation, REPS times each; the best time counts. "net" subtracts each program's start-up,
# measured on a 1×1 render of an empty scene.
#   usage: bench/povray/spd.sh SPD_BIN [REPS]
# SPD_BIN: a folder holding the built generators (balls, gears, ...): tests/spd/README.md says
# how they were built. Needs povray; build raytree first (cargo build --release).
set -euo pipefail
cd "$(dirname "$0")/../.."
SPD=${1:?usage: bench/povray/spd.sh SPD_BIN [REPS]}
SPD=$(cd "$SPD" && pwd)
REPS=${2:-3}
BIN=$PWD/target/release/raytree
OUT=$PWD/bench/povray/out/spd
mkdir -p "$OUT"
command -v povray >/dev/null || { echo "povray is not installed (apt-get install povray)" >&2; exit 1; }

now() { date +%s.%N; }
once() { local s e; s=$(now); "$@" >/dev/null 2>&1; e=$(now); echo "$e - $s" | bc -l; }
pov() { (cd "$OUT" && povray "+I$1" "+O$2" "+W$3" "+H$3" -A +WT2 -D -V -GA +FN); }
best() { local b=999999 t; for _ in $(seq "$REPS"); do t=$(once "$@"); (( $(echo "$t < $b" | bc -l) )) && b=$t; done; echo "$b"; }

echo 'camera { location <0,0,-1> look_at <0,0,0> } background { rgb 0 }' > "$OUT/empty.pov"
echo '{"camera": {"width": 1, "height": 1}, "objects": []}' > "$OUT/empty.json"
pov_start=$(best pov "$OUT/empty.pov" "$OUT/empty-pov.png" 1)
rt_start=$(best "$BIN" render "$OUT/empty.json" -o "$OUT/empty-rt.png")

printf "| %-9s | %4s | %8s | %8s | %8s | %8s | %9s |\n" database size pov_s pov_net rt_s rt_net ratio_net
for g in balls gears jacks lattice mount nurbtst rings sample shells sombrero teapot tetra tree; do
  size=$(grep -E '^static[[:space:]]+int[[:space:]]+size_factor[[:space:]]*=' "$SPD/$g.c" 2>/dev/null | grep -oE '[0-9]+' | head -1 || true)
  (cd "$OUT" && "$SPD/$g" -r 1 > "$g.nff" && "$SPD/$g" -r 4 > "$g.pov")
  # sombrero writes the height field its POV-Ray file reads (hf000.tga) where it runs: $OUT.
  p=999999; r=999999
  for _ in $(seq "$REPS"); do
    t=$(once pov "$OUT/$g.pov" "$OUT/$g-pov.png" 512); (( $(echo "$t < $p" | bc -l) )) && p=$t
    t=$(once "$BIN" render "$OUT/$g.nff" -o "$OUT/$g-rt.png"); (( $(echo "$t < $r" | bc -l) )) && r=$t
  done
  pn=$(echo "$p - $pov_start" | bc -l); rn=$(echo "$r - $rt_start" | bc -l)
  printf "| %-9s | %4s | %8.3f | %8.3f | %8.3f | %8.3f | %9.2f |\n" "$g" "${size:-?}" "$p" "$pn" "$r" "$rn" \
    "$(echo "$pn / $rn" | bc -l)"
done
echo "pictures: $OUT/*-pov.png and $OUT/*-rt.png; start-up: povray ${pov_start}s, raytree ${rt_start}s"
