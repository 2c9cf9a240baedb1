#!/usr/bin/env bash
# Builds a self-contained bundle for a machine with only an NVIDIA driver and the glvnd EGL loader:
# static libstdc++/libgcc, no OSMesa, no GLFW; shared libraries the binaries need (Assimp, yaml-cpp, ...)
# copied next to them; data/ and shaders/. Run there with:  .bundle/run.sh bench SCENE ...  or the device
# machine's measurements (issues #16-#18):  .bundle/device_run.sh OUT_DIR objects lights temple aa
#   scripts/gpu_bundle.sh [OUT_DIR]     (default .bundle)
# A device machine without libEGL (session 14's): download glvnd's packages here once (amd64: libegl1 libglvnd0
# libopengl0 libgl1 libglx0 libgles2, `apt-get download` into the git-ignored .gl/), carry .gl with the bundle and
# run `for f in .gl/*.deb; do dpkg -x $f /; done; ldconfig` there before the bundle.
set -euo pipefail
cd "$(dirname "$0")/.."
OUT="${1:-.bundle}"
scripts/setup.sh build-bundle -DTESSERA_STATIC_RUNTIME=ON -DTESSERA_WITH_OSMESA=OFF -DTESSERA_WITH_WINDOW=OFF -DTESSERA_BUILD_TESTS=OFF \
  -DCMAKE_BUILD_TYPE=Release >/dev/null
rm -rf "$OUT"
mkdir -p "$OUT/bin" "$OUT/lib"
cp build-bundle/bin/bench build-bundle/bin/render build-bundle/bin/validate "$OUT/bin/"
# Shared libraries, minus the C runtime and the GL/EGL stack (those come from the target's driver).
for lib in $(ldd build-bundle/bin/bench build-bundle/bin/render | awk '/=> \//{print $3}' | sort -u); do
  case "$(basename "$lib")" in
    libc.so*|libm.so*|libdl.so*|libpthread.so*|librt.so*|ld-linux*|libEGL*|libGL*|libOpenGL*|libGLdispatch*) ;;
    *) cp -L "$lib" "$OUT/lib/" ;;
  esac
done
cp -r data shaders schemas "$OUT/"
mkdir -p "$OUT/tests" && cp -r tests/data "$OUT/tests/"  # the scenes of the goldens the device renders (cross)
# The skinning benchmark's figure with and without its skin (device_run.sh skinning).
GEN=build-bundle/bin/tessera_gen_assets; [ -x "$GEN" ] || GEN=build/bin/tessera_gen_assets
"$GEN" --skinned-character "$OUT/data/models/bench_figure_skinned.gltf" >/dev/null
"$GEN" --skinned-character "$OUT/data/models/bench_figure_rigid.gltf" --rigid >/dev/null
cat > "$OUT/run.sh" <<'RUN'
#!/usr/bin/env bash
# Runs a bundled tool with the bundled libraries, headless through the EGL device platform.
here="$(cd "$(dirname "$0")" && pwd)"
tool="$1"; shift
cd "$here"
LD_LIBRARY_PATH="$here/lib${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" exec "$here/bin/$tool" --backend egl "$@"
RUN
chmod +x "$OUT/run.sh"
# bench as one executable for scripts that take a bench binary (bench_suite.sh), and the device's run script.
printf '#!/usr/bin/env bash\nexec "$(dirname "$0")/run.sh" bench "$@"\n' > "$OUT/bench"
chmod +x "$OUT/bench"
cp scripts/bench_suite.sh "$OUT/bench_suite.sh"
cp scripts/gpu_device_run.sh "$OUT/device_run.sh"
cp scripts/cross_driver.sh "$OUT/cross_driver.sh"
du -sh "$OUT"
