#!/usr/bin/env bash
# Sets up, builds and runs the whole test suite: a regular build, then an AddressSanitizer + UBSan build, then
# the libFuzzer targets for 15 s each (TESSERA_FUZZ_SECONDS).
#   scripts/test.sh            both builds
#   scripts/test.sh --quick    the regular build only
set -euo pipefail
cd "$(dirname "$0")/.."
start=$(date +%s)
export TESSERA_SETUP_TESTS=1  # assimp-testmodels: the glTF sample models the tests render
# Line tables only (-g1): backtraces keep file and line, and the build takes half the time of full -g.
scripts/setup.sh build "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG" "-DCMAKE_C_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG"
(cd build && ctest --output-on-failure -j 2 --timeout 600)
if [ "${1:-}" != "--quick" ]; then
  # Mesa and LLVM keep allocations alive for the process lifetime; only our own leaks count.
  export ASAN_OPTIONS="detect_leaks=1:abort_on_error=0"
  export LSAN_OPTIONS="suppressions=$(pwd)/tests/lsan.supp:print_suppressions=0"
  export UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  # Under the sanitizers the GL tests run on EGL; OSMesa (run in full above) keeps the tests of its own context,
  # reload and readback paths here - the rest would only repeat the same engine code at twice the time.
  osmesa="Foundation.*:HotReload.*:Gltf.CamerasFrameWhatTheFileSays:HostileInput.*"
  scripts/setup.sh build-asan -DTESSERA_SANITIZE=ON -DCMAKE_BUILD_TYPE=Debug "-DCMAKE_CXX_FLAGS_DEBUG=-g1 -O1" "-DCMAKE_C_FLAGS_DEBUG=-g1 -O1" -DTESSERA_WITH_WINDOW=OFF "-DTESSERA_OSMESA_TEST_FILTER=$osmesa"
  # Four whole-temple renders are left to the regular stage (both backends): under ASan 95% of their time is
  # llvmpipe's geometry-stage output buffer, which Mesa reallocs inside every cube-shadow draw (a fresh mmap
  # each under ASan: 6 million page faults a render), 6 of the 30 CI minutes. Temple.TempleMatchesGolden keeps
  # the whole temple under ASan; the same engine paths run in the smaller Shadows, Post and Terrain tests.
  heavy="egl\.Shadows\.EditingTheIslandsAmplitudeReRendersTheSunsMap|egl\.Post\.ComputeAndFragmentFormsGiveTheSameImage|egl\.Post\.TempleWithBloomAndDepthOfFieldMatchesGolden|egl\.LightClusters\.DepthPrepassGivesTheSameFrame"
  (cd build-asan && ctest --output-on-failure -j 2 --timeout 900 -E "$heavy")
  # The parsers under libFuzzer for a bounded time (scripts/fuzz.sh 600 for a longer run); a crash fails the run.
  scripts/fuzz.sh "${TESSERA_FUZZ_SECONDS:-15}"
fi
echo "test.sh: all tests passed in $(( $(date +%s) - start )) s"
