#!/usr/bin/env bash
# Cross-driver goldens (issue #18): renders the goldens that the `render` tool makes exactly as the GL tests make
# them (their size, time and switches, quality high), and compares renders from another driver with the llvmpipe
# goldens in tests/golden (per channel within 3/255, the tests' tolerance). tests/golden/CROSS_DRIVER.md says per
# golden what may differ between drivers and why, with the last measurement.
#   scripts/cross_driver.sh render OUT_DIR [RENDER...]   RENDER: the render command (default build/bin/render)
#   scripts/cross_driver.sh compare DIR [IMGDIFF]         prints, per golden, the share of pixels that agree
set -uo pipefail
mode="${1:?render or compare}"; dir="${2:?directory}"; shift 2
goldens="$(cd "$(dirname "$0")/.." && pwd)/tests/golden"
case "$mode" in
  render)
    [ $# -gt 0 ] || set -- build/bin/render
    mkdir -p "$dir"
    R() {
      local name="$1"; shift
      timeout 300 "$@" --quality high --out "$dir/$name.png" > /dev/null 2> "$dir/$name.err" || echo "cross_driver: $name failed (see $dir/$name.err)" >&2
    }
    R first "$@" data/scenes/first.scene.yaml --size 320x180
    R temple "$@" data/scenes/temple.scene.yaml --size 320x180 --switch bloom=off --switch dof=off
    R temple_post "$@" data/scenes/temple.scene.yaml --size 320x180
    R terrain "$@" tests/data/scenes/crack_terrain.scene.yaml --size 320x180
    R ocean "$@" tests/data/scenes/ocean_shore.scene.yaml --size 320x180 --time 2.5
    R materials "$@" data/scenes/materials.scene.yaml --size 256x144 --switch bloom=off --switch dof=off
    R materials_hdr "$@" data/scenes/materials_hdr.scene.yaml --size 256x144 --switch bloom=off --switch dof=off
    R gltf_lantern "$@" data/models/lantern.gltf --size 240x135 --time 0.5 ;;
  compare)
    imgdiff="${1:-build/bin/imgdiff}"
    for png in "$dir"/*.png; do
      name="$(basename "$png" .png)"
      [ -f "$goldens/$name.png" ] || continue
      printf '%-16s %s\n' "$name" "$("$imgdiff" "$goldens/$name.png" "$png" --tolerance 3 --min-matching 0 --diff "$dir/$name.diff.png" 2>&1 | tail -1)"
    done ;;
  *) echo "usage: $0 render|compare DIR ..." >&2; exit 2 ;;
esac
