#!/usr/bin/env bash
# collmap's one build script.
#   ./build.sh demo    install what is missing, build (Release), run `collmap demo`
#   ./build.sh test    install what is missing, build (Release), run the whole test suite
#   ./build.sh bench   install what is missing, build (Release), run collmap_bench
#   ./build.sh build   install what is missing, build (Release) only
# Missing Debian packages are installed with apt-get (through sudo when not root).
# CI=true turns compiler warnings into errors.
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(cmake ninja-build g++ ccache
  libfcl-dev libccd-dev libeigen3-dev libassimp-dev libompl-dev
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev libboost-serialization-dev
  libgtest-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev libyaml-cpp-dev
  libtinyxml2-dev chromium chromium-driver fonts-dejavu-core ompl-demos)

install_missing() {
  local missing=()
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  local sudo=""
  [ "$(id -u)" -ne 0 ] && sudo="sudo"
  echo "build.sh: installing ${missing[*]}" >&2
  $sudo apt-get update -qq
  $sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >&2
}

build() {
  install_missing "${PACKAGES[@]}"
  local werror=OFF
  [ "${CI:-}" = "true" ] && werror=ON
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DCOLLMAP_WERROR="$werror" >/dev/null
  cmake --build build -j "$(nproc)"
}

case "${1:-}" in
  demo)  build; shift; ./build/apps/collmap demo "$@" ;;
  test)  build; ctest --test-dir build --output-on-failure -j "$(nproc)" ;;
  bench) build; shift; ./build/apps/collmap_bench "$@" ;;
  build) build ;;
  *) echo "usage: ./build.sh demo|test|bench|build" >&2; exit 2 ;;
esac
