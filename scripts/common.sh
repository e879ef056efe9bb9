# shellcheck shell=bash
# Shared by run.sh and test.sh: install what the build needs (Debian 12, as root), then
# configure and build into build/. Safe to run again: installed packages are skipped and the
# build is incremental.
set -euo pipefail

TABLESHADE_ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
TABLESHADE_BUILD=${TABLESHADE_BUILD:-$TABLESHADE_ROOT/build}

# ParaView 5.11 and its bundled VTK 9.2 (the one VTK of the build), the dev packages its CMake
# config looks for, the toolchain, GLM, Highway, GoogleTest, Google Benchmark, zlib (the PNG
# check), Chromium (the image report's test looks at the page in it), Xvfb for
# rendering without a display, and ImageMagick for looking at images.
TABLESHADE_PACKAGES=(
  build-essential cmake ninja-build pkg-config git
  paraview paraview-dev python3-paraview python3-dev
  qtbase5-dev qttools5-dev libqt5svg5-dev libqt5opengl5-dev
  libhdf5-dev libutfcpp-dev libdouble-conversion-dev libgl2ps-dev libglew-dev libnetcdf-dev
  libtheora-dev libgdal-dev liblz4-dev libtiff-dev libopenmpi-dev openmpi-bin libavcodec-dev
  libavformat-dev libswscale-dev libavutil-dev libgl-dev libopengl-dev libx11-dev libeigen3-dev
  libglm-dev libhwy-dev libgtest-dev libgmock-dev libbenchmark-dev zlib1g-dev
  clang libclang-rt-14-dev gnuplot-nox bc
  xvfb xauth libgl1-mesa-dri imagemagick
  chromium
)

tableshade_install_packages() {
  local missing=()
  local package
  for package in "${TABLESHADE_PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "ok installed"; then
      missing+=("$package")
    fi
  done
  if [ ${#missing[@]} -eq 0 ]; then
    return 0
  fi
  echo "tableshade: installing ${missing[*]}" >&2
  if [ "$(id -u)" -ne 0 ]; then
    echo "tableshade: installing packages needs root (run as root, or install them first)" >&2
    exit 1
  fi
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq "${missing[@]}" >/dev/null
}

tableshade_build() {
  local generator=()
  [ -f "$TABLESHADE_BUILD/CMakeCache.txt" ] || generator=(-G Ninja)
  cmake -S "$TABLESHADE_ROOT" -B "$TABLESHADE_BUILD" "${generator[@]}" \
    -DCMAKE_BUILD_TYPE=Release -DTABLESHADE_BUILD_TESTING=ON "$@"
  cmake --build "$TABLESHADE_BUILD" --parallel "$(nproc)"
}

# Runs a command with an X server: both VTK builds on Debian are X11-only, offscreen too.
# -noreset: by default Xvfb resets itself whenever its last client disconnects, and a client
# connecting meanwhile is dropped (VTK then aborts: "bad X server connection"). Test processes
# come and go, so that happened now and then: three parallel loops of xdpyinfo beside two busy
# loops failed 68 of 1,200 connections without it, none with it.
tableshade_with_display() {
  xvfb-run -a -s "-screen 0 1920x1080x24 -noreset" "$@"
}
