#!/usr/bin/env bash
# Two builds' ray rates side by side on a noisy machine: `raytree bench-rays --mesh MESH
# --repeat 3` of build A, then of build B, ROUNDS times in alternation, and per rate the
# ratio B / A of each round's pair: its median and its range (a range straddling 1 means the
# machine's noise is larger than the change).
#   usage: bench/ab-rays.sh A_BINARY B_BINARY [ROUNDS] [MESH]
set -euo pipefail
A=$1 B=$2 ROUNDS=${3:-8} MESH=${4:-heightfield}
out=$(mktemp)
for _ in $(seq "$ROUNDS"); do
  for bin in "$A" "$B"; do
    # The rates: the second field of each `*_mrays` line, in order.
    echo "$bin $("$bin" bench-rays --mesh "$MESH" --repeat 3 | awk '$1 ~ /_mrays$/ {printf "%s=%s ", $1, $2}')"
  done
done >"$out"
python3 - "$A" "$B" "$out" <<'PY'
import statistics, sys
a, b, path = sys.argv[1:]
runs = {a: [], b: []}
for line in open(path):
    binary, *rates = line.split()
    runs[binary].append(dict(r.split("=") for r in rates))
print(f"{'rate':32} {'A median':>9} {'B median':>9} {'B/A median':>11} {'B/A range':>12}")
for name in runs[a][0]:
    xs = [float(r[name]) for r in runs[a]]
    ys = [float(r[name]) for r in runs[b]]
    ratios = [y / x for x, y in zip(xs, ys)]
    print(f"{name:32} {statistics.median(xs):9.2f} {statistics.median(ys):9.2f} "
          f"{statistics.median(ratios):11.3f} {min(ratios):5.2f}-{max(ratios):.2f}")
PY
rm -f "$out"
