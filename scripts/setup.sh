#!/usr/bin/env bash
# turf set-up: install the Debian 12 packages that are missing, configure and build Release.
#   scripts/setup.sh                    install + build
#   scripts/setup.sh run                install + build + run the default episode (embedded slalom)
#   scripts/setup.sh test               install + build + run the whole test suite
#   scripts/setup.sh ci-tools           install only the CI tools (sanitizers, fuzzers, clean root)
#   scripts/setup.sh --print-packages   print the build/run packages, one per line (no install)
#   scripts/setup.sh --print-ci-packages  print the CI-only tools, one per line (no install)
#   scripts/setup.sh --print-test-packages  print the test-only packages, one per line (no install)
# Idempotent: installs only what is missing and rebuilds incrementally. Works as root or via sudo.
# The two lists below are the single source of truth: scripts/check_deps.sh reads them through
# --print-packages / --print-ci-packages and checks every file CMake used against them.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${TURF_BUILD_DIR:-$here/build}"
jobs="${TURF_JOBS:-2}"

packages=(
  build-essential cmake pkg-config
  ccache                           # compiler cache: rebuilds of an unchanged tree take seconds
  libeigen3-dev                    # linear algebra, the interfaces' types
  libbullet-dev                    # physics and collision (world/)
  libosmesa6-dev libgl-dev         # headless CPU rendering of head cameras (world/)
  libopencv-dev                    # OpenCVConfig.cmake ships only here (pulls core, imgproc, imgcodecs, videoio)
  libompl-dev                      # sampling-based planners (planning/ompl/)
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev libode-dev  # OMPL's CMake config needs these
  libyaml-cpp-dev                  # scenario files with line numbers in errors
  libcli11-dev                     # the turf command line
  nlohmann-json3-dev               # result and report files, monitor messages
  libcpp-httplib-dev               # the live monitor's HTTP server + server-sent events (monitor/); no hand-written HTTP
  libgtest-dev libgmock-dev        # tests
  libbenchmark-dev                 # benchmarks
  ompl-demos sqlite3               # ompl_benchmark_statistics + sqlite3 (tests/cli/experiment_test.sh)
)

# Test-only packages (`scripts/setup.sh test` installs them): the browser test of the live monitor and the
# MCAP recording test (tests/browser/, npm packages from its package-lock.json via `npm ci`).
test_packages=(
  chromium fonts-dejavu-core       # headless browser driven by playwright-core (never a downloaded browser)
  nodejs npm                       # runs tests/browser/*.mjs (playwright-core, @mcap/core); npm skipped if present
)

# CI-only tools (.ci/run installs them with `scripts/setup.sh ci-tools`); a user never needs them.
ci_packages=(
  clang                            # clang++ for the ASan/UBSan tree and the libFuzzer targets
  libclang-rt-14-dev               # libFuzzer and the sanitizer runtimes (only recommended by clang)
  llvm                             # llvm-symbolizer (sanitizer reports with file:line); llvm-ar, -nm,
                                   # -ranlib, which CMake picks for clang when present
  lld                              # ld.lld, CMake's CMAKE_LINKER for clang when present
  debootstrap                      # scripts/clean_root_check.sh: a clean Debian 12 root
  git                              # scripts/clean_root_check.sh clones HEAD into that root
  clang-format                     # scripts/format_check.sh: the tree matches .clang-format
  slurm-wlm munge                  # tests/cli/slurm_test.sh: a one-node Slurm cluster (turf experiment --slurm)
)

case "${1:-}" in
  --print-packages)
    printf '%s\n' "${packages[@]}"
    exit 0
    ;;
  --print-ci-packages)
    printf '%s\n' "${ci_packages[@]}"
    exit 0
    ;;
  --print-test-packages)
    printf '%s\n' "${test_packages[@]}"
    exit 0
    ;;
  ci-tools) packages=("${ci_packages[@]}") ;;
  test) packages+=("${test_packages[@]}") ;;
esac

missing=()
for p in "${packages[@]}"; do
  # a Node.js that bundles npm (e.g. NodeSource's nodejs) conflicts with Debian's npm package
  if [ "$p" = npm ] && command -v npm >/dev/null; then continue; fi
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if ((${#missing[@]})); then
  echo "setup: installing ${missing[*]}"
  sudo_cmd=()
  if [ "$(id -u)" -ne 0 ]; then sudo_cmd=(sudo); fi
  t0=$(date +%s)
  "${sudo_cmd[@]}" apt-get update -qq
  DEBIAN_FRONTEND=noninteractive "${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
  echo "setup: packages fetched and installed in $(($(date +%s) - t0)) s"
else
  echo "setup: all packages present"
fi

if [[ "${1:-}" == ci-tools ]]; then exit 0; fi

cmake -S "$here" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$build" -j"$jobs"

case "${1:-}" in
  run)
    shift
    mkdir -p "$here/out"
    "$build/turf" run --start center --seed 1 --out "$here/out/slalom-center" "$@"
    ;;
  test)
    shift
    # the browser/recording tests' npm packages, exactly as locked (never downloads a browser)
    (cd "$here/tests/browser" && npm ci --no-audit --no-fund --loglevel=error)
    ctest --test-dir "$build" --output-on-failure -j"$jobs" "$@"
    ;;
  "") ;;
  *) echo "setup: unknown mode '$1' (use: run, test, ci-tools, --print-packages, --print-ci-packages)" >&2; exit 2 ;;
esac
