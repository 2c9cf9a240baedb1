#!/usr/bin/env bash
# Installs the Debian packages Tessera needs (only those missing) and builds it.
#   scripts/setup.sh [BUILD_DIR] [extra cmake args...]     (TESSERA_SETUP_TESTS=1: the test data packages too)
# Idempotent: with everything installed and built it finishes in a few seconds.
set -euo pipefail
cd "$(dirname "$0")/.."

PACKAGES=(build-essential cmake ninja-build pkg-config python3-glad
          libglfw3-dev libglm-dev libimgui-dev libstb-dev libassimp-dev libyaml-cpp-dev nlohmann-json3-dev
          libosmesa6-dev libegl-dev libegl1-mesa-dev libgl1-mesa-dri libgtest-dev libgmock-dev zlib1g-dev
          libmeshoptimizer-dev libwebp-dev)
# Test data: Khronos glTF sample models (and invalid ones) in /usr/share/assimp/models; scripts/test.sh asks for it.
if [ "${TESSERA_SETUP_TESTS:-0}" = 1 ]; then PACKAGES+=(assimp-testmodels); fi

missing=()
for p in "${PACKAGES[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

BUILD_DIR="${1:-build}"
shift || true
if [ ! -f "$BUILD_DIR/build.ninja" ]; then
  cmake -S . -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@" >/dev/null
fi
echo "setup: building in $BUILD_DIR"
cmake --build "$BUILD_DIR" -j "$(nproc)"
