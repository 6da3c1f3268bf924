#!/usr/bin/env bash
# collmap's one build script.
#   ./build.sh demo    install what is missing, build (Release), run `collmap demo`
#   ./build.sh test    install what is missing, build (Release), run the whole test suite
#   ./build.sh bench   install what is missing, build (Release), run collmap_bench
#   ./build.sh build   install what is missing, build (Release) only
#   ./build.sh sanitize  the whole test suite built with ASan + UBSan (build-sanitize/)
#   ./build.sh fuzz    the libFuzzer harnesses (clang, build-fuzz/), a short run of each
# Missing Debian packages are installed with apt-get (through sudo when not root).
# CI=true turns compiler warnings into errors.
set -euo pipefail
cd "$(dirname "$0")"

PACKAGES=(cmake ninja-build g++ ccache
  libfcl-dev libccd-dev libeigen3-dev libassimp-dev libompl-dev
  libcgal-dev libgmp-dev libmpfr-dev libboost-dev libboost-serialization-dev
  libgtest-dev libbenchmark-dev libcli11-dev nlohmann-json3-dev libyaml-cpp-dev
  libtinyxml2-dev liburdfdom-dev chromium chromium-driver fonts-dejavu-core ompl-demos
  clang-14 libclang-rt-14-dev
  pybind11-dev python3-dev python3-numpy python3-pytest)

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

werror=OFF
[ "${CI:-}" = "true" ] && werror=ON
# ccache: the same objects from any clone folder (debug info of the sanitizer and fuzz builds
# then names the folder that compiled first).
export CCACHE_NOHASHDIR=true
# ... and from any sibling folder: paths below the parent folder are hashed relative to it.
export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$(dirname "$PWD")}"

build() {
  install_missing "${PACKAGES[@]}"
  # The Python package is built for Debian's interpreter, the one python3-numpy and
  # python3-pytest install into (another python3 may come first on the PATH).
  local python=()
  [ -x /usr/bin/python3 ] && python=(-DPython3_EXECUTABLE=/usr/bin/python3)
  cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release -DCOLLMAP_WERROR="$werror" \
    "${python[@]}" >/dev/null
  cmake --build build -j "$(nproc)"
}

# Every test, with every target built with AddressSanitizer and UndefinedBehaviorSanitizer (any
# report fails the test). The benchmark is left out: it measures, it does not check.
sanitize() {
  install_missing "${PACKAGES[@]}"
  cmake -S . -B build-sanitize -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCOLLMAP_SANITIZE=ON \
    -DCOLLMAP_BUILD_BENCHMARKS=OFF -DCOLLMAP_WERROR="$werror" >/dev/null
  cmake --build build-sanitize -j "$(nproc)"
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=0:strict_string_checks=1 \
  UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1:suppressions=$PWD/tests/sanitizer_suppressions.txt" \
  LSAN_OPTIONS="suppressions=$PWD/tests/lsan_suppressions.txt" \
    ctest --test-dir build-sanitize --output-on-failure -j "$(nproc)"
}

# The libFuzzer harnesses (tests/fuzz), built with clang-14, each run for a fixed number of inputs
# (scenario 200 000, mesh 400, report 25 000: 73 s, 20 s, 8 s here) from its seed corpus with seed 1;
# any crash, leak, sanitizer report, slow input (> 10 s) or
# allocation over the limits is a finding: it is saved in build-fuzz/findings/ and fails the run.
fuzz() {
  install_missing "${PACKAGES[@]}"
  cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_COMPILER=clang++-14 -DCOLLMAP_FUZZ=ON -DCOLLMAP_BUILD_TESTS=OFF \
    -DCOLLMAP_BUILD_BENCHMARKS=OFF -DCOLLMAP_INSTALL=OFF -DCOLLMAP_WERROR="$werror" >/dev/null
  local harnesses=(scenario mesh report) targets=() h
  # Measured here: scenario 200 000 in 73 s, mesh 400 in 20 s (assimp's OBJ reader is slow),
  # report 25 000 in 8 s.
  declare -A runs=([scenario]=200000 [mesh]=400 [report]=25000)
  for h in "${harnesses[@]}"; do targets+=("collmap_${h}_fuzzer"); done
  cmake --build build-fuzz -j "$(nproc)" --target "${targets[@]}"
  for h in "${harnesses[@]}"; do
    rm -rf "build-fuzz/corpus/$h"
    mkdir -p "build-fuzz/corpus/$h" build-fuzz/findings
    echo "build.sh: fuzzing $h: ${runs[$h]} inputs from seed 1" >&2
    # A fixed number of inputs from a fixed seed (a time limit alone would stop at load-dependent
    # points; it only bounds a slow machine). That is nearly, not exactly, the same run on every
    # machine, so a finding may show on one and not on another.
    # LeakSanitizer reads the suppressions of the sanitize stage: leaks inside assimp and OMPL
    # themselves (see the file) are theirs; every other leak is a finding.
    LSAN_OPTIONS="suppressions=$PWD/tests/lsan_suppressions.txt" \
    "build-fuzz/tests/fuzz/collmap_${h}_fuzzer" -seed=1 -runs="${runs[$h]}" \
      -max_total_time="${FUZZ_SECONDS:-120}" \
      -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 -print_final_stats=1 \
      -artifact_prefix="build-fuzz/findings/$h-" "build-fuzz/corpus/$h" \
      "tests/fuzz/corpus/$h" "tests/fuzz/regressions/$h" 2> "build-fuzz/$h.log" ||
      { tail -n 60 "build-fuzz/$h.log" >&2; echo "build.sh: the $h fuzzer found a bug" >&2; exit 1; }
    grep -E "^(#[0-9]+ *DONE|Done|stat::number_of_executed_units)" "build-fuzz/$h.log" >&2 || true
  done
}

case "${1:-}" in
  demo)  build; shift; ./build/apps/collmap demo "$@" ;;
  test)  build; ctest --test-dir build --output-on-failure -j "$(nproc)" ;;
  bench) build; shift; ./build/apps/collmap_bench "$@" ;;
  build) build ;;
  sanitize) sanitize ;;
  fuzz) fuzz ;;
  *) echo "usage: ./build.sh demo|test|bench|build|sanitize|fuzz" >&2; exit 2 ;;
esac
