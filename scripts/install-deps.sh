#!/usr/bin/env bash
# Installs every Debian 12 package IsoTet needs to build, run and test.
# Idempotent: when everything is present it only checks and returns.
set -euo pipefail

PACKAGES=(
  # toolchain
  build-essential cmake ninja-build ccache git ca-certificates pkg-config
  libgtest-dev
  # sanitizer and fuzzing builds (libFuzzer ships with clang's runtime)
  clang libclang-rt-14-dev
  # core
  libcgal-dev libeigen3-dev libgmp-dev libmpfr-dev libboost-dev libtbb-dev
  # ParaView SDK and what its CMake package needs to configure
  paraview paraview-dev python3-paraview
  qtbase5-dev qttools5-dev libqt5svg5-dev libqt5x11extras5-dev libqt5opengl5-dev
  qtxmlpatterns5-dev-tools libavcodec-dev libavformat-dev libavutil-dev libswscale-dev
  libdouble-conversion-dev libexpat1-dev libfreetype-dev libgdal-dev libgl-dev libgl2ps-dev
  libglew-dev libglu1-mesa-dev libhdf5-mpi-dev libjpeg-dev libjsoncpp-dev liblz4-dev
  libnetcdf-dev libpng-dev libpython3-dev libtheora-dev libtiff-dev libutfcpp-dev libx11-dev
  libxml2-dev zlib1g-dev liblzma-dev mpi-default-dev mpi-default-bin python3-mpi4py libxt-dev
  # headless GUI tests
  xvfb xauth
  # the comparison (testing/bench/compare.sh): the peers, and GNU time for peak memory
  tetgen gmsh time
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#PACKAGES[@]} packages present"
  exit 0
fi

echo "install-deps: installing ${#missing[@]} packages: ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
echo "install-deps: done"
