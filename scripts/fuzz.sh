#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz) with clang, ASan and UBSan in build-fuzz, and runs each for SECONDS
# (default 60) from a seed corpus of the project's own files. A crash leaves its input in build-fuzz/crashes/;
# turn it into a regression test. Prints each target's executions per second and coverage.
#   scripts/fuzz.sh [SECONDS] [TARGET...]        (targets: descriptors glsl models gltf hdr)
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_EACH="${1:-60}"; shift || true
TARGETS=("$@"); [ ${#TARGETS[@]} -eq 0 ] && TARGETS=(descriptors glsl models gltf hdr)
TESSERA_SETUP_TESTS=1 scripts/setup.sh build >/dev/null  # the packages (and clang below)
command -v clang++ >/dev/null || { SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"; $SUDO apt-get install -y -qq --no-install-recommends clang >/dev/null; }
if [ ! -f build-fuzz/build.ninja ]; then
  CC=clang CXX=clang++ cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG" -DTESSERA_FUZZ=ON -DTESSERA_BUILD_TESTS=OFF \
    -DTESSERA_WITH_WINDOW=OFF >/dev/null
fi
cmake --build build-fuzz --target "${TARGETS[@]/#/fuzz_}" >/dev/null
mkdir -p build-fuzz/crashes
seed() {  # seed corpus: the first byte picks the kind, as the targets read it
  local out="build-fuzz/corpus/$1"; mkdir -p "$out"
  case "$1" in
    descriptors)
      local i=0
      for f in $(find data tests/data -name '*.yaml' -o -name '*.json' | sort); do
        local k=0
        case "$f" in *.effect.*) k=1;; *.material.*) k=2;; *.pipeline.*) k=3;; esac
        case "$f" in *.json) k=$((k + 4));; esac
        { printf "\\x$(printf %02x $k)"; cat "$f"; } > "$out/seed_$i"; i=$((i + 1))
      done;;
    glsl)
      local i=0
      for f in $(find shaders -name '*.glsl' -o -name '*.frag' -o -name '*.vert' | sort | head -60); do cp "$f" "$out/seed_$i"; i=$((i + 1)); done
      cp tests/data/fuzz/glsl/* "$out/";;  # what it once crashed on (replayed by tests/unit/effect too)
    models)
      local i=0
      for f in data/models/*.gltf $(find /usr/share/assimp/models/glTF2 -name '*.gltf' -size -200k 2>/dev/null | sort | head -20); do
        { printf '\x00'; cat "$f"; } > "$out/seed_$i"; i=$((i + 1)); done
      for f in $(find /usr/share/assimp/models/glTF2 -name '*.glb' -size -200k 2>/dev/null | sort | head -5); do
        { printf '\x01'; cat "$f"; } > "$out/seed_$i"; i=$((i + 1)); done
      for f in data/models/*.obj; do { printf '\x02'; head -c 100000 "$f"; } > "$out/seed_$i"; i=$((i + 1)); done;;
    gltf)  # structure-aware: documents with embedded buffers, and the hostile cases of #39 (tests/data/fuzz/gltf)
      local i=0
      for f in data/models/*.gltf tests/data/models/khronos/*/*.gltf tests/data/fuzz/gltf/*; do
        [ "$(stat -c %s "$f")" -le 200000 ] && cp "$f" "$out/seed_$i"; i=$((i + 1)); done;;
    hdr)  # the first byte is the width kept (0: all)
      local i=0
      for f in data/environments/*.hdr tests/data/fuzz/hdr/*; do
        for k in 0 16; do { printf "\\x$(printf %02x $k)"; cat "$f"; } > "$out/seed_$i"; i=$((i + 1)); done; done;;
  esac
}
status=0
for t in "${TARGETS[@]}"; do
  seed "$t"
  echo "== fuzz_$t for $SECONDS_EACH s"
  # Leaks inside Mesa/Assimp/yaml-cpp globals are not ours; ASan still reports every memory error.
  if ! ASAN_OPTIONS="detect_leaks=0:abort_on_error=1" build-fuzz/fuzz/fuzz_"$t" -max_total_time="$SECONDS_EACH" -max_len=200000 -timeout=20 \
       -rss_limit_mb=3000 -artifact_prefix=build-fuzz/crashes/"$t"- -print_final_stats=1 build-fuzz/corpus/"$t" 2> build-fuzz/fuzz_"$t".log; then
    echo "fuzz_$t FOUND A PROBLEM (see build-fuzz/fuzz_$t.log and build-fuzz/crashes/)"; status=1
  fi
  grep -E "^stat::number_of_executed_units|^stat::average_exec_per_sec|^stat::peak_rss_mb" build-fuzz/fuzz_"$t".log | sed 's/^/  /'
  grep -E "#[0-9]+.*(DONE|cov:)" build-fuzz/fuzz_"$t".log | tail -1 | sed 's/^/  /'
done
exit $status
