#!/usr/bin/env bash
# Second and third CI stages (issue: robustness):
#  1. the core and filter C++ tests rebuilt with AddressSanitizer + UndefinedBehaviorSanitizer;
#  2. the libFuzzer target over the input path, for a bounded time (FUZZ_SECONDS, default 60).
# Run after scripts/build.sh (packages installed). Build folders: build-asan/, build-fuzz/.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
fuzz_seconds=${FUZZ_SECONDS:-60}

echo "== sanitizers: address,undefined"
cmake -S "$root" -B "$root/build-asan" -G Ninja \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER_LAUNCHER=ccache \
  -DISOTET_SANITIZE=address,undefined
cmake --build "$root/build-asan" -j "$(nproc)"
# Python/ParaView executables do not load the ASan runtime first: only C++ tests run here.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1 \
  ctest --test-dir "$root/build-asan" --output-on-failure -j 2 --timeout 1800 -L "core|filters"

echo "== fuzzing for ${fuzz_seconds}s"
CC=clang CXX=clang++ cmake -S "$root" -B "$root/build-fuzz" -G Ninja \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER_LAUNCHER=ccache \
  -DISOTET_CORE_ONLY=ON -DISOTET_FUZZ=ON
cmake --build "$root/build-fuzz" -j "$(nproc)" --target fuzz_surface
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp -r "$root/testing/fuzz/corpus" "$work/corpus"
# Fails (non-zero) on any crash, leak, timeout of one input or out-of-memory.
"$root/build-fuzz/bin/fuzz_surface" "$work/corpus" \
  -max_total_time="$fuzz_seconds" -timeout=30 -rss_limit_mb=4096 -print_final_stats=1 \
  -artifact_prefix="$work/" 2>&1 | tail -n 25
status=${PIPESTATUS[0]}
if [ "$status" -ne 0 ]; then
  echo "fuzzing found a failure; the reproducer is in $work (kept)"; trap - EXIT; exit "$status"
fi
echo "fuzzing: no crash, leak or timeout in ${fuzz_seconds}s"
