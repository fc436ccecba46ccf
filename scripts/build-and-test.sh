#!/usr/bin/env bash
# README command (b): install, build, and run every test.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${ISOTET_BUILD_DIR:-$root/build}
# The tests include the comparison against the peers (bench.*): build its programs too.
ISOTET_BENCHMARKS=ON bash "$root/scripts/build.sh"
ctest --test-dir "$build" --output-on-failure -j 2 --timeout 900
