#!/usr/bin/env bash
# Installs (only what is missing) every Debian 12 package Vizir needs, then configures and builds.
# Idempotent. Usage: scripts/setup.sh [--no-gui] [--no-build]
set -euo pipefail
cd "$(dirname "$0")/.."

gui=ON; build=1
for a in "$@"; do
  case "$a" in
    --no-gui) gui=OFF ;;
    --no-build) build=0 ;;
    *) echo "setup.sh: unknown option $a" >&2; exit 2 ;;
  esac
done

core_pkgs=(build-essential cmake ninja-build ccache pkg-config git
           libeigen3-dev libgeographiclib-dev liberfa-dev nlohmann-json3-dev libpugixml-dev
           libgtest-dev libgmock-dev googletest libbenchmark-dev librapidcheck-dev clang
           python3 parallel python3-sgp4)  # python3: tests/app/readback (standard library only);
           # parallel: scripts/cluster; python3-sgp4: SGP4's verification set and Vallado's
           # reference output (sgp4_test)
gui_pkgs=(qt6-base-dev qt6-base-private-dev qt6-3d-dev libqt6opengl6-dev qt6-charts-dev
          libosmesa6-dev libgl-dev xvfb xauth xplanet-images fonts-dejavu-core
          libxkbcommon-dev libfontconfig-dev ffmpeg)  # ffmpeg: render --video
pkgs=("${core_pkgs[@]}")
[ "$gui" = ON ] && pkgs+=("${gui_pkgs[@]}")

missing=()
for p in "${pkgs[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup.sh: installing ${missing[*]}" >&2
  sudo_cmd=""; [ "$(id -u)" -ne 0 ] && sudo_cmd=sudo
  export DEBIAN_FRONTEND=noninteractive
  $sudo_cmd apt-get update -qq
  $sudo_cmd apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
fi

# CesiumJS for the CZML test (tests/cesium, from the npm registry; needs Node.js >= 20): installed
# when npm is there, else that one test says it is skipped.
if command -v npm >/dev/null && node -e 'process.exit(Number(process.versions.node.split(".")[0]) >= 20 ? 0 : 1)' 2>/dev/null; then
  if [ ! -d tests/cesium/node_modules/cesium ] || [ tests/cesium/package-lock.json -nt tests/cesium/node_modules ]; then
    npm ci --prefix tests/cesium --no-audit --no-fund --loglevel=error >/dev/null || echo "setup.sh: npm ci in tests/cesium failed: the CesiumJS test will be skipped" >&2
  fi
fi

[ "$build" = 1 ] || exit 0
builddir=build
# Release: -O2 without debug info compiles faster; with CCACHE_BASEDIR the compiler cache is
# shared between clones of the repository (paths are hashed relative to it).
export CCACHE_BASEDIR="$PWD"
cmake -S . -B "$builddir" -G Ninja -DCMAKE_BUILD_TYPE="${VIZIR_BUILD_TYPE:-Release}" \
      -DVIZIR_GUI="$gui" -DCMAKE_CXX_COMPILER_LAUNCHER=ccache >/dev/null
cmake --build "$builddir" -j "$(nproc)"
