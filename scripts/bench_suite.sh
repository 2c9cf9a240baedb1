#!/usr/bin/env bash
# Runs every benchmark comparison of docs/benchmarks.md and writes one JSON per comparison into OUT_DIR.
#   scripts/bench_suite.sh OUT_DIR [BENCH_BINARY] [SIZE] [extra bench args...]
# Used here (llvmpipe, 960x540) and in the GPU bundle (NVIDIA, 1920x1080): .bundle/bench_suite.sh.
set -euo pipefail
OUT="$1"; BENCH="${2:-build/bin/bench}"; SIZE="${3:-960x540}"; shift 3 || true
mkdir -p "$OUT"
F="--warmup ${WARMUP:-2} --frames ${FRAMES:-5} --size $SIZE $*"
run() { local name="$1"; shift; echo "== $name" >&2; "$BENCH" "$@" $F --json "$OUT/$name.json" > "$OUT/$name.txt"; }
run temple_passes        data/scenes/temple.scene.yaml
run cube_methods         data/scenes/bench/cube_shadows.scene.yaml --set shadow_cache=off --compare cube_method=six_pass,geometry,instanced
run shadow_cache         data/scenes/bench/cube_shadows.scene.yaml --compare shadow_cache=off,on
run bloom_dof_variants   data/scenes/temple.scene.yaml --compare pipeline=data/pipelines/reference.pipeline.yaml,data/pipelines/forward.pipeline.yaml
run post_forms           data/scenes/temple.scene.yaml --compare post_form=fragment,compute
run post_forms_reference data/scenes/temple.scene.yaml --set pipeline=data/pipelines/reference.pipeline.yaml --compare post_form=fragment,compute
run terrain_smoothing    data/scenes/temple.scene.yaml --compare data/materials/island.material.yaml:smoothPerSample=1,0
run tessellation_modes   data/scenes/temple.scene.yaml --compare data/materials/island.material.yaml:tessMode=0,1
run shadow_cascades     data/scenes/temple.scene.yaml --set shadow_cache=off --compare shadow_cascades=1,2,4
run shadow_pcf          data/scenes/temple.scene.yaml --set shadow_cache=off --compare shadow_pcf=0,1,2
run light_count          data/scenes/bench/lights.scene.yaml --set shadow_cache=off --compare lights=1,2,4,8
run resolution           data/scenes/temple.scene.yaml --compare size=480x270,960x540,1920x1080
run temple_before_environment data/scenes/bench/temple_before_environment.scene.yaml
run environment_sky      data/scenes/materials.scene.yaml --set environment_rebuild=on --compare environment_size=128,256,512
run environment_hdr      data/scenes/materials_hdr.scene.yaml --set environment_rebuild=on --compare environment_size=128,256,512
run pbr_vs_seed          data/scenes/bench_material.scene.yaml --compare material=data/materials/brick.material.yaml,data/materials/pbr/brick.material.yaml
# Many objects (#16): generated scenes. OBJECTS and OBJECT_SIZE: 100..4000 at 160x90 here (llvmpipe), the
# bundle runs 100..100000 at 1920x1080.
OBJ="--warmup ${WARMUP:-2} --frames ${FRAMES:-5} --size ${OBJECT_SIZE:-160x90}"
objects() { local name="$1"; shift; echo "== $name" >&2; "$BENCH" generated "$@" $OBJ --json "$OUT/$name.json" > "$OUT/$name.txt"; }
objects objects_cached     --compare "scene.objects=${OBJECTS:-100,1000,4000}"
objects objects_uncached   --set shadow_cache=off --compare "scene.objects=${OBJECTS:-100,1000,4000}"
objects objects_instancing --set "scene.objects=${OBJECTS_MANY:-4000}" --set shadow_cache=off --compare instancing=on,off
objects objects_submission --set "scene.objects=${OBJECTS_MANY:-4000}" --set scene.view=inside --set shadow_cache=off --compare submission=cpu,gpu
# Many lights (#17): generated scenes of N lights over 200 objects (N counts the sun and the lamp).
LIGHTS_LIST="${LIGHTS:-6,62,254,1022}"
LF="--warmup ${WARMUP:-2} --frames ${FRAMES:-5} --size ${LIGHT_SIZE:-$SIZE}"
lights() { local name="$1"; shift; echo "== $name" >&2; "$BENCH" generated --set scene.objects=200 "$@" $LF --json "$OUT/$name.json" > "$OUT/$name.txt"; }
lights lights_clustered        --set lighting=clustered --compare "scene.lights=$LIGHTS_LIST"
lights lights_clustered_scaled --set lighting=clustered --set scene.light_ranges=scaled --compare "scene.lights=$LIGHTS_LIST"
lights lights_reference        --set lighting=reference --compare "scene.lights=${LIGHTS_REFERENCE:-$LIGHTS_LIST}"
run temple_lighting      data/scenes/temple.scene.yaml --compare lighting=reference,clustered
run temple_prepass       data/scenes/temple.scene.yaml --compare depth_prepass=off,on
run temple_quality       data/scenes/temple.scene.yaml --compare quality=high,low
run night_lighting       data/scenes/night.scene.yaml --compare lighting=clustered,reference
# glTF import and load (bench --load): a Khronos sample from assimp-testmodels and a generated large asset.
ENGINE=/usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb
GEN="$(dirname "$BENCH")/tessera_gen_assets"
if [ -f "$ENGINE" ]; then "$BENCH" "$ENGINE" --load --frames 5 --json "$OUT/gltf_load_2cylinder_engine.json" > "$OUT/gltf_load_2cylinder_engine.txt"; fi
if [ -x "$GEN" ]; then
  "$GEN" --large-glb /tmp/tessera_large.glb --triangles 1000000 --materials 200 >/dev/null
  "$BENCH" /tmp/tessera_large.glb --load --frames 3 --json "$OUT/gltf_load_large.json" > "$OUT/gltf_load_large.txt"
fi
