#!/usr/bin/env bash
# Installs the Debian packages (scripts/install-deps.sh), configures and builds IsoTet.
# Build folder: $ISOTET_BUILD_DIR, default ./build.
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
  "-DMPIEXEC_PREFLAGS=$preflags"
cmake --build "$build" -j "$(nproc)"
