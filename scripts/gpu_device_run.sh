#!/usr/bin/env bash
# Runs on the NVIDIA device machine, from the bundle (scripts/gpu_bundle.sh copies it there as device_run.sh):
#   .bundle/device_run.sh OUT_DIR SECTION...     SECTION: rebuilds | reshape | skinning | methods | objects | lights | temple | taa | aa | dof | lod | deferred | cross | suite
# Every bench writes OUT_DIR/NAME.json and NAME.txt; at the end OUT_DIR/results.tar.gz holds them all (the
# device tool brings back at most 8 files).
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
OUT="$(mkdir -p "$1" && cd "$1" && pwd)"; shift
cd "$here"
B="$here/bench"
F="--warmup ${WARMUP:-3} --frames ${FRAMES:-10} --size ${SIZE:-1920x1080}"
run() { local name="$1"; shift; echo "== $name $(date +%T)" >&2; timeout "${LIMIT:-240}" "$B" "$@" $F --json "$OUT/$name.json" > "$OUT/$name.txt" 2> "$OUT/$name.err" || echo "   $name failed rc=$?" >&2; }
# The forward pipeline with its scene target at 1 sample a pixel (the file's default is 4).
sed 's/hdr: {format: rgba16f, scale: 1.0, depth: true, samples: 4}/hdr: {format: rgba16f, scale: 1.0, depth: true}/' \
  data/pipelines/forward.pipeline.yaml > data/pipelines/forward_msaa1.pipeline.yaml
grep -q "samples: 4" data/pipelines/forward_msaa1.pipeline.yaml && echo "msaa pipeline edit failed" >&2
nvidia-smi --query-gpu=name,driver_version --format=csv,noheader > "$OUT/gpu.txt" 2>&1
# A renderer rebuilt in one context must draw what the first drew (issue #33): bench --check-rebuilds exits 2 if not.
check() { local name="$1"; shift; echo "== $name $(date +%T)" >&2; timeout "${LIMIT:-240}" "$B" "$@" --warmup 2 --size "${SIZE:-1920x1080}" --check-rebuilds 5 > "$OUT/$name.txt" 2> "$OUT/$name.err"; local rc=$?; echo "   $name rc=$rc" >&2; echo "rc=$rc" >> "$OUT/$name.txt"; }
for section in "$@"; do
  case "$section" in
    rebuilds)
      check rebuilds_temple      data/scenes/temple.scene.yaml
      check rebuilds_temple_low  data/scenes/temple.scene.yaml --set quality=low
      check rebuilds_points      generated --set scene.objects=100 --set scene.sun=off --set scene.shadows=off --set scene.lights=8
      check rebuilds_lights1024  generated --set scene.objects=200 --set scene.sun=off --set scene.lights=1022 --set lighting=clustered
      check rebuilds_objects     generated --set scene.objects=10000 ;;
    reshape)
      # A refactor's before/after (issue #34): bin/bench_before (put into the bundle by hand: the binary of the
      # commit before) against this bundle's bench, alternating, on the temple, 10 000 objects and 1022 lights.
      before() { local name="$1"; shift; echo "== $name $(date +%T)" >&2; timeout "${LIMIT:-240}" "$here/run.sh" bench_before "$@" $F --json "$OUT/$name.json" > "$OUT/$name.txt" 2> "$OUT/$name.err" || echo "   $name failed rc=$?" >&2; }
      L="--set scene.objects=200 --set lighting=clustered --set scene.lights=1022"
      for k in 1 2; do
        before reshape_temple_before$k data/scenes/temple.scene.yaml; run reshape_temple_after$k data/scenes/temple.scene.yaml
        before reshape_objects_before$k generated --set scene.objects=10000; run reshape_objects_after$k generated --set scene.objects=10000
        before reshape_lights_before$k generated $L; run reshape_lights_after$k generated $L
      done ;;
    methods)
      # The `auto` choices of method_choice.cpp, each --compare with its first value repeated last.
      run methods_cube            data/scenes/temple.scene.yaml --compare cube_method=geometry,instanced,six_pass,geometry
      run methods_post            data/scenes/temple.scene.yaml --compare post_form=fragment,compute,fragment
      run methods_submission      generated --set scene.objects=10000 --compare submission=cpu,gpu,cpu
      run methods_prepass_medium  data/scenes/temple.scene.yaml --set quality=medium --compare depth_prepass=off,on,off
      run methods_prepass_objects generated --set scene.objects=10000 --compare depth_prepass=off,on,off
      run methods_prepass_pbr     generated --set scene.objects=200 --set scene.surface=pbr --set scene.lights=254 --compare depth_prepass=off,on,off
      run methods_prepass_gltf    data/scenes/gltf.scene.yaml --compare depth_prepass=off,on,off
      run methods_prepass_night   data/scenes/night.scene.yaml --compare depth_prepass=off,on,off ;;
    skinning)
      # Skinning's cost (issue #35): N copies of a 10k-vertex figure skinned to 16 bones against the same mesh without
      # its skin, each from its own animation offset (gpu_bundle.sh generates both); the first value repeated last.
      S=data/models/bench_figure_skinned.gltf; R=data/models/bench_figure_rigid.gltf
      for n in 1 100 1000; do
        LIMIT=400 run skinning_$n generated --set scene.objects=$n --set scene.surface=pbr --set scene.model=$S --compare scene.model=$S,$R,$S
      done ;;
    objects)
      run objects_cached     generated --compare scene.objects=100,1000,10000,100000
      run objects_uncached   generated --set shadow_cache=off --compare scene.objects=100,1000,10000,100000
      run objects_instancing generated --set scene.objects=10000 --set shadow_cache=off --compare instancing=on,off
      run objects_submission generated --set scene.objects=10000 --set shadow_cache=off --compare submission=cpu,gpu
      run objects_culling    generated --set scene.objects=10000 --set scene.view=inside --compare culling=on,off ;;
    lights)
      run lights_clustered        generated --set scene.objects=200 --set lighting=clustered --compare scene.lights=6,62,254,1022
      run lights_clustered_scaled generated --set scene.objects=200 --set lighting=clustered --set scene.light_ranges=scaled --compare scene.lights=6,62,254,1022
      run lights_reference        generated --set scene.objects=200 --set lighting=reference --compare scene.lights=6,62,254,1022
      run night_lighting          data/scenes/night.scene.yaml --compare lighting=clustered,reference ;;
    temple)
      run temple_passes   data/scenes/temple.scene.yaml
      run temple_quality  data/scenes/temple.scene.yaml --compare quality=high,medium,low
      run temple_lighting data/scenes/temple.scene.yaml --compare lighting=reference,clustered
      run temple_prepass  data/scenes/temple.scene.yaml --compare depth_prepass=off,on ;;
    taa)
      # Temporal AA (issue #37): the taa preset against MSAA (high) and FXAA (medium), its passes, and its post passes
      # in their fragment and compute forms (at one sample the passes into hdr may run compute).
      run temple_taa           data/scenes/temple.scene.yaml --compare quality=high,taa,medium
      run temple_taa_passes    data/scenes/temple.scene.yaml --set quality=taa
      run temple_taa_post_form data/scenes/temple.scene.yaml --set quality=taa --compare post_form=fragment,compute ;;
    aa)
      run temple_aa       data/scenes/temple.scene.yaml --compare pipeline=data/pipelines/forward_msaa1.pipeline.yaml,data/pipelines/forward.pipeline.yaml
      run temple_fxaa     data/scenes/temple.scene.yaml --compare switch:fxaa=off,on ;;
    dof)
      # The half-resolution gather and composite (the default) against the one-pass full-resolution gather.
      sed 's#effect: data/effects/dof_half.effect.yaml#effect: data/effects/dof_gather.effect.yaml#; s#output: dof_half#output: dof#' \
        data/pipelines/forward.pipeline.yaml > data/pipelines/forward_dof_full.pipeline.yaml
      run temple_dof data/scenes/temple.scene.yaml --compare pipeline=data/pipelines/forward.pipeline.yaml,data/pipelines/forward_dof_full.pipeline.yaml
      run temple_dof_compute data/scenes/temple.scene.yaml --set post_form=compute --compare pipeline=data/pipelines/forward.pipeline.yaml,data/pipelines/forward_dof_full.pipeline.yaml ;;
    lod)
      # Levels of detail within a pixel against whole meshes (the first value repeated last).
      for n in 100 10000 100000; do
        run lod_objects_$n generated --set scene.objects=$n --compare lod_pixel_error=0,1,0
      done
      run lod_objects_10000_uncached generated --set scene.objects=10000 --set shadow_cache=off --compare lod_pixel_error=0,1,0 ;;
    deferred)
      # Deferred shading (#17) against forward at one sample (the medium preset), the first value repeated last
      # (the first configuration of a --compare has measured slow on this device).
      for n in 6 254 1022; do
        run deferred_pbr_lights_$n generated --set scene.objects=200 --set scene.surface=pbr --set scene.lights=$n --set quality=medium \
          --compare switch:deferred=off,on,off
      done
      run deferred_gltf   data/scenes/gltf.scene.yaml --set quality=medium --compare switch:deferred=off,on,off
      run deferred_temple data/scenes/temple.scene.yaml --set quality=medium --compare switch:deferred=off,on,off
      run deferred_temple_low data/scenes/temple.scene.yaml --set quality=low --compare switch:deferred=off,on,off ;;
    cross) "$here/cross_driver.sh" render "$OUT/cross" "$here/run.sh" render ;;
    suite) "$here/bench_suite.sh" "$OUT/suite" "$B" "${SIZE:-1920x1080}" ;;
  esac
done
tar czf "$OUT/results.tar.gz" -C "$OUT" --exclude results.tar.gz .
ls -la "$OUT"
