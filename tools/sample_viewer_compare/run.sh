#!/bin/sh
# Tessera vs the Khronos glTF Sample Viewer: installs what is missing (Debian's chromium, the pinned npm
# packages), then renders, compares and writes docs/gltf_compare/. Arguments go to compare.mjs
# (--models A,B  --size WxH  --out DIR  --reuse-tessera  --reuse-khronos  --no-docs). Not part of CI.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
if [ ! -x "$root/build/bin/render" ]; then
    echo "run.sh: $root/build/bin/render not found: build the project first" >&2
    exit 1
fi
if [ ! -x "${CHROMIUM:-/usr/bin/chromium}" ]; then
    echo "run.sh: installing chromium (apt-get)" >&2
    SUDO=""; [ "$(id -u)" -eq 0 ] || SUDO=sudo
    $SUDO apt-get update
    $SUDO apt-get install -y --no-install-recommends chromium
fi
if [ ! -d "$here/node_modules/@khronosgroup/gltf-viewer" ] || [ ! -d "$here/node_modules/puppeteer-core" ] || [ ! -d "$here/node_modules/pngjs" ]; then
    echo "run.sh: installing npm packages" >&2
    (cd "$here" && if [ -f package-lock.json ]; then npm ci --no-audit --no-fund; else npm install --no-audit --no-fund; fi)
fi
cd "$root"
exec nice -n 10 node "$here/compare.mjs" "$@"
