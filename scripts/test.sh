#!/usr/bin/env bash
# Everything CI checks, on a fresh Debian 12 machine or an existing checkout:
# installs missing packages, checks formatting, builds (Release), runs every
# test through ctest (GUI tests under Xvfb), then builds the backend with
# ASan+UBSan and runs the backend tests again.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/install-deps.sh
# The reference MCAP reader for the interoperability test (npm registry).
npm ci --prefix tests/interop --no-audit --no-fund --loglevel=error
scripts/check-format.sh

scripts/build.sh build -DCMAKE_BUILD_TYPE=Release
# Every test, including the evaluations on whole real data sets and the
# following scenarios (label "evaluation", about 2 min with -j2).
(cd build && xvfb-run -a -s '-screen 0 1280x800x24' \
  ctest --output-on-failure -j2 --timeout 900)

# Sanitizer pass: the backend only (no GUI, no benchmarks), its tests
# labelled "backend" except the evaluations on whole real data sets (Release only).
# -O1 -g1 (asserts on): line tables are enough for the reports and the build is much cheaper.
scripts/build.sh build-asan -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DATTENDANT_SANITIZE=address \
  -DATTENDANT_BUILD_GUI=OFF -DATTENDANT_BUILD_BENCH=OFF
(cd build-asan && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  ctest -L backend -LE evaluation --output-on-failure -j2 --timeout 1800)
