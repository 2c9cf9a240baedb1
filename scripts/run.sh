#!/usr/bin/env bash
# The main job: sets up and builds, then opens the game where there is a display, or renders the temple
# scene offscreen to a PNG (and prints its path) where there is none.
#   scripts/run.sh [SCENE]
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh build
SCENE="${1:-data/scenes/temple.scene.yaml}"
[ -f "$SCENE" ] || SCENE=data/scenes/first.scene.yaml
if { [ -n "${DISPLAY:-}" ] || [ -n "${WAYLAND_DISPLAY:-}" ]; } && [ -x build/bin/tessera ]; then
  exec build/bin/tessera "$SCENE"
fi
mkdir -p out
OUT="out/$(basename "$SCENE" .scene.yaml).png"
build/bin/render "$SCENE" --out "$OUT" --size 1280x720 --stats >&2
echo "$(pwd)/$OUT"
