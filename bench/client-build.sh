#!/usr/bin/env bash
# How long a program that only talks to a raytree server takes to build cold (a fresh target
# directory; the crates already downloaded), and a check that it pulls in neither the tracer's
# nor the server's crates. The program is clients/rust/example.
#
#   bash bench/client-build.sh [DIR]
#
# DIR (a temporary directory by default) keeps the build: DIR/target/release/raytree-client-example.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
dir=${1:-$(mktemp -d)}
mkdir -p "$dir"
cp -r "$root/clients/rust/example/." "$dir/"
sed -i "s|path = \"../../..\"|path = \"$root\"|" "$dir/Cargo.toml"
# The versions the project is tested with.
cp "$root/Cargo.lock" "$dir/Cargo.lock"
cd "$dir"
export CARGO_TARGET_DIR="$dir/target"
rm -rf "$CARGO_TARGET_DIR"
cargo fetch -q
start=$(date +%s.%N)
cargo build --release -q
end=$(date +%s.%N)
crates=$(cargo tree -e normal --prefix none | sed 's/ (.*//; s/ v[0-9].*//' | sort -u)
for heavy in axum rayon image redb redis clap mimalloc multer governor; do
  if grep -qx "$heavy" <<<"$crates"; then
    echo "the client build pulls in $heavy, a crate of the server" >&2
    exit 1
  fi
done
printf 'client build: %.1f s cold (release, %s cores, %s crates)\n' \
  "$(awk "BEGIN { print $end - $start }")" "$(nproc)" "$(wc -l <<<"$crates")"
