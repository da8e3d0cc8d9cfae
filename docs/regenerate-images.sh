#!/usr/bin/env bash
# Renders every scene of scenes/ into docs/images/NAME.png (the pictures of the README and docs/scenes.md),
# and the SPD scenes of scenes/spd/ into docs/images/spd-NAME.png;
# tests/scene/docs.rs fails when a committed picture is no longer what the renderer draws.
# (docs/images/explorer/ holds the explorer's screenshots: tests/browser/screenshots.sh
# makes them.)
set -euo pipefail
cd "$(dirname "$0")/.."
cargo build --release --quiet
for scene in scenes/*.json; do
  name=$(basename "$scene" .json)
  target/release/raytree render "$scene" -o "docs/images/$name.png"
done
for scene in scenes/spd/*.nff; do
  name=$(basename "$scene" .nff)
  target/release/raytree render "$scene" -o "docs/images/spd-$name.png"
done
