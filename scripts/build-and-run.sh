#!/usr/bin/env bash
# README command (a): install, build, and run the main job on the bundled default surface.
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build=${ISOTET_BUILD_DIR:-$root/build}
bash "$root/scripts/build.sh"
"$build/bin/isotet-mesh" "$root/testing/data/part.off" -o "$build/part.vtu" --features "$build/part-features.vtp"
echo "wrote $build/part.vtu and $build/part-features.vtp"
