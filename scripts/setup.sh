#!/usr/bin/env bash
# Sets lynxstack up on Debian 12: installs the Debian packages it needs (only
# those missing), then configures build/ (Release, -O2) and builds the
# lynxstack command, or with --all every target (-j2).
# Nothing is downloaded at build time; everything comes from these packages
# and, for the replay page, three.js from the npm registry (pinned).
#
#   bash scripts/setup.sh            # install what is missing, build the lynxstack command
#   bash scripts/setup.sh --all      # ... and the tests and benchmarks (what ctest runs)
#   LYNXSTACK_JOBS=1 bash scripts/setup.sh
#   LYNXSTACK_SANITIZE=1 bash scripts/setup.sh --all   # also build-asan/ and build-fuzz/ (as CI=true does)
#
# With LYNXSTACK_PHASE_LOG naming a file, each phase appends a line
# "NAME<TAB>START<TAB>END" (epoch seconds) to it: .ci/run prints them as a
# table (scripts/ci_phases.sh).
set -euo pipefail
cd "$(dirname "$0")/.."

all=false
case "${1:-}" in
  "") ;;
  --all) all=true ;;
  *)
    echo "setup.sh: unknown argument '$1' (setup.sh [--all])" >&2
    exit 2
    ;;
esac

# phase NAME COMMAND...: runs COMMAND and logs its wall time as NAME (as
# "NAME (failed)" when it fails, and then setup stops with its status).
# COMMAND runs where bash ignores set -e (the left of ||): the functions
# below chain their steps with && instead.
phase() {
  local name=$1 start status=0
  shift
  start=$(date +%s.%N)
  "$@" || status=$?
  if ((status)); then name="$name (failed)"; fi
  if [ -n "${LYNXSTACK_PHASE_LOG:-}" ]; then
    printf '%s\t%s\t%s\n' "$name" "$start" "$(date +%s.%N)" >>"$LYNXSTACK_PHASE_LOG"
  fi
  return "$status"
}

packages=(
  g++ cmake make pkg-config git
  libeigen3-dev               # linear algebra (all modules)
  libceres-dev                # turntable estimator
  coinor-libipopt-dev         # trajectory optimisation (MUMPS inside)
  libnlopt-cxx-dev            # SLSQP, the OCP benchmark's peer
  libbullet-dev               # physics; the project links bullet-float64
  libgtest-dev libgmock-dev   # test suites
  libbenchmark-dev            # benchmarks
  liborocos-kdl-dev           # kinematics benchmark's peer
  libcli11-dev                # command-line parsing
  nlohmann-json3-dev          # JSON files
  clang-format                # the formatting test (scripts/check_format.sh)
  clang libclang-rt-14-dev    # the libFuzzer targets (scripts/fuzz.sh; libFuzzer is in compiler-rt)
  parallel                    # trials over hosts: the GNU parallel example and its test
  slurm-wlm munge             # trials on Slurm: the job-array script and its single-node test
  chromium python3-pil        # the replay page's test in a real browser, and its screenshots
  python3-matplotlib python3-pandas jupyter-nbconvert python3-ipykernel  # the notebooks
  python3-numpy python3-pytest  # team scripts (the stand-ins need numpy) and their tests
  python3-lib2to3             # --compat 2020: a team's Python 2.7 read with lib2to3's fixers
  python3-dev pybind11-dev    # the lynxstack Python package (python/)
  python3-venv python3-setuptools python3-wheel python3-build  # ... installed by pip, offline; a wheel
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

# npm for the replay page's three.js (any npm will do: Debian's, or the one
# a NodeSource nodejs brings).
if ! command -v npm >/dev/null; then missing+=(npm); fi

install_missing() {
  ((${#missing[@]})) || return 0
  echo "setup: installing ${missing[*]}"
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then sudo=(sudo); fi
  "${sudo[@]}" apt-get update -qq &&
    DEBIAN_FRONTEND=noninteractive "${sudo[@]}" apt-get install -y -qq --no-install-recommends \
    "${missing[@]}" >/dev/null
}
phase "apt-get (${#missing[@]} packages missing)" install_missing

# three.js from the npm registry, pinned by viewer/package-lock.json (and
# its integrity hash); compiled into the lynxstack command, never fetched
# when a page is opened.
npm_ci() {
  [ ! -f viewer/node_modules/three/build/three.min.js ] || return 0
  echo "setup: npm ci in viewer/ (three.js for the replay page)"
  (cd viewer && npm ci --ignore-scripts --no-audit --no-fund --loglevel=error >/dev/null)
}
phase "npm ci (viewer/)" npm_ci

# The run command needs only the lynxstack command (and the libraries it
# links); the tests, benchmarks and fuzz-corpus programs come with --all.
targets=(--target lynxstack)
if $all; then targets=(); fi
build_release() {
  cmake -S . -B build -DCMAKE_BUILD_TYPE=Release >/dev/null &&
    cmake --build build -j"${LYNXSTACK_JOBS:-2}" "${targets[@]}"
}
phase "build/ (Release$($all && echo ', all targets' || echo ', lynxstack'))" build_release

# CI (and anyone who asks) also builds the whole project under AddressSanitizer
# and UndefinedBehaviorSanitizer in build-asan/; the suite in build/ runs its
# tests as Sanitizers.WholeSuiteUnderAsanAndUbsan.
# And the libFuzzer targets in build-fuzz/ (clang), which the suite runs
# for a bounded time each as Fuzz.NAME.
if $all && { [ "${CI:-}" = true ] || [ "${LYNXSTACK_SANITIZE:-0}" = 1 ]; }; then
  phase "build-asan/ (ASan + UBSan)" bash scripts/sanitize.sh build
  phase "build-fuzz/ (libFuzzer)" bash scripts/fuzz.sh build
fi
