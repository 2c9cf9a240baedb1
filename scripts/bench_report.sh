#!/usr/bin/env bash
# One command for docs/benchmarks.md: runs the benchmark suite on this machine (llvmpipe) into docs/bench/llvmpipe,
# then regenerates the report and plot from every device directory under docs/bench/ (the NVIDIA results come
# from the GPU bundle: scripts/gpu_bundle.sh, then .bundle/device_run.sh there, copied into docs/bench/nvidia/sessionN).
#   scripts/bench_report.sh            run here, then report
#   scripts/bench_report.sh --no-run   report only
set -euo pipefail
cd "$(dirname "$0")/.."
dpkg-query -W -f='${Status}' python3-matplotlib 2>/dev/null | grep -q "install ok installed" || {
  SUDO=""; [ "$(id -u)" -ne 0 ] && SUDO="sudo"
  $SUDO apt-get update -qq && DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq python3-matplotlib >/dev/null; }
if [ "${1:-}" != "--no-run" ]; then
  scripts/setup.sh build
  LP_NUM_THREADS=${LP_NUM_THREADS:-2} scripts/bench_suite.sh docs/bench/llvmpipe build/bin/bench 960x540 --backend egl
fi
# NVIDIA: the newest suite run (session 14 on an H200, issue #33; device_run.sh sections in docs/bench/nvidia/session14); the older docs/bench/nvidia/*.json were measured by renderers
# that shaded no clustered light and are kept only as history.
/usr/bin/python3 scripts/bench_report.py docs/bench/llvmpipe/ docs/bench/nvidia/session14_suite_h200/
