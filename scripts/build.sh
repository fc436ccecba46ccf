#!/usr/bin/env bash
# Installs the Debian packages (scripts/install-deps.sh), configures and builds IsoTet.
# Build folder: $ISOTET_BUILD_DIR, default ./build. ISOTET_BENCHMARKS=ON also builds the
# benchmark programs (CGAL's make_mesh_3 as the peer), which the test suite runs.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${ISOTET_BUILD_DIR:-$root/build}

bash "$root/scripts/install-deps.sh"

# mpiexec refuses to run as root without these flags (the MPI tests run pvbatch).
preflags=""
if [ "$(id -u)" -eq 0 ]; then preflags="--allow-run-as-root;--oversubscribe"; fi

cmake -S "$root" -B "$build" -G Ninja \
  -DCMAKE_BUILD_TYPE=Release \
  -DCMAKE_CXX_COMPILER_LAUNCHER=ccache \
  "-DMPIEXEC_PREFLAGS=$preflags" \
  "-DISOTET_BUILD_BENCHMARKS=${ISOTET_BENCHMARKS:-OFF}"
cmake --build "$build" -j "$(nproc)"
