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

# ParaView's packages conflict with Debian's own VTK (python3-paraview with python3-vtk9, which
# libvtk9-dev needs): installing them would remove it. Where Debian's VTK is installed, the
# build is the VTK-only configuration against it (no plugin), and ParaView is not installed.
TABLESHADE_PARAVIEW_PACKAGES=(paraview paraview-dev python3-paraview
  qtbase5-dev qttools5-dev libqt5svg5-dev libqt5opengl5-dev)

tableshade_installed() {
  dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "ok installed"
}

tableshade_debian_vtk() {
  if [ -z "${TABLESHADE_DEBIAN_VTK:-}" ]; then
    TABLESHADE_DEBIAN_VTK=no
    if tableshade_installed libvtk9-dev || tableshade_installed python3-vtk9; then
      TABLESHADE_DEBIAN_VTK=yes
    fi
  fi
  [ "$TABLESHADE_DEBIAN_VTK" = yes ]
}

# The packages this machine needs: all of them, or, beside Debian's VTK, all but ParaView's.
tableshade_wanted_packages() {
  local package
  for package in "${TABLESHADE_PACKAGES[@]}"; do
    if tableshade_debian_vtk && printf '%s\n' "${TABLESHADE_PARAVIEW_PACKAGES[@]}" | grep -qxF "$package"; then
      continue
    fi
    echo "$package"
  done
}

# The CMake options of this machine's configuration.
tableshade_configuration() {
  if tableshade_debian_vtk; then
    echo "-DTABLESHADE_BUILD_PLUGIN=OFF"
  fi
}

tableshade_install_packages() {
  local missing=()
  local package
  if tableshade_debian_vtk; then
    echo "tableshade: Debian's VTK (libvtk9-dev) is installed: building the VTK-only configuration against it, without ParaView (whose packages would remove it)" >&2
  fi
  mapfile -t wanted < <(tableshade_wanted_packages)
  for package in "${wanted[@]}"; do
    if ! tableshade_installed "$package"; then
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
  # Never removes what is installed: apt refuses rather than remove a conflicting package.
  apt-get install -y -qq --no-remove "${missing[@]}" >/dev/null
}

tableshade_build() {
  local generator=()
  [ -f "$TABLESHADE_BUILD/CMakeCache.txt" ] || generator=(-G Ninja)
  local configuration=()
  mapfile -t configuration < <(tableshade_configuration)
  cmake -S "$TABLESHADE_ROOT" -B "$TABLESHADE_BUILD" "${generator[@]}" \
    -DCMAKE_BUILD_TYPE=Release -DTABLESHADE_BUILD_TESTING=ON "${configuration[@]}" "$@"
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
