#!/usr/bin/env bash
# Writes the compressed and quantized forms of data/models/pastry.gltf that tests/unit/asset/gltf_import_test.cpp
# compares with it, with gltfpack 0.21 from npm (the meshoptimizer project's packer, the same codec version as
# Debian's libmeshoptimizer 0.18 decodes). The pastry's texture is left out (only geometry is compared).
#   pastry_quantized.gltf/.bin   KHR_mesh_quantization (positions 14 bits, normals 8, uv 12: gltfpack's defaults)
#   pastry_meshopt.glb           the same, EXT_meshopt_compression (gltfpack -c)
#   pastry_meshopt_cc.gltf/.bin  EXT_meshopt_compression with filters (gltfpack -cc: octahedral normals, ...)
set -euo pipefail
cd "$(dirname "$0")"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
(cd "$work" && npm install --silent --no-save gltfpack@0.21.0 >/dev/null)
python3 - "$work/pastry.gltf" <<'PY'
import json, sys
d = json.load(open("../../../../data/models/pastry.gltf"))
for m in d.get("materials", []):
    m.get("pbrMetallicRoughness", {}).pop("baseColorTexture", None)
for key in ("textures", "images", "samplers"):
    d.pop(key, None)
json.dump(d, open(sys.argv[1], "w"))
PY
pack="$work/node_modules/.bin/gltfpack"
"$pack" -i "$work/pastry.gltf" -o pastry_quantized.gltf
"$pack" -i "$work/pastry.gltf" -o pastry_meshopt.glb -c
"$pack" -i "$work/pastry.gltf" -o pastry_meshopt_cc.gltf -cc
