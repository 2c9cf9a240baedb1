#!/bin/sh
# Tessera's glTF checks vs the Khronos glTF-Validator: installs the pinned npm package if missing, then runs both
# on a corpus and prints where their verdicts differ. Arguments go to compare.mjs (FILE|FOLDER... , --json OUT).
# Default corpus: tests/data/fuzz/gltf, tests/data/models/khronos, data/models, ../shared/gltf-samples and
# Debian's assimp-testmodels glTF2 folder where present. Not part of CI.
set -eu
here=$(cd "$(dirname "$0")" && pwd)
root=$(cd "$here/../.." && pwd)
if [ ! -x "$root/build/bin/validate" ]; then
    echo "run.sh: $root/build/bin/validate not found: build the project first" >&2
    exit 1
fi
if [ ! -d "$here/node_modules/gltf-validator" ]; then
    echo "run.sh: installing npm packages" >&2
    (cd "$here" && if [ -f package-lock.json ]; then npm ci --no-audit --no-fund; else npm install --no-audit --no-fund; fi)
fi
cd "$root"
exec node "$here/compare.mjs" "$@"
