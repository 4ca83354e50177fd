#!/usr/bin/env bash
# Builds build-asan/ (the whole project under AddressSanitizer and
# UndefinedBehaviorSanitizer, -O1 -g1, benchmarks off) and runs its test
# suite there. scripts/setup.sh calls it when CI=true or LYNXSTACK_SANITIZE=1;
# the suite in build/ then runs build-asan's as one test
# (Sanitizers.WholeSuiteUnderAsanAndUbsan).
#
#   bash scripts/sanitize.sh build     # configure and build build-asan/
#   bash scripts/sanitize.sh test      # run its suite (after build); exits 77
#                                      # (skipped) when build-asan/ was not built
set -euo pipefail
cd "$(dirname "$0")/.."
# Eigen's allocator must be the one the prebuilt libraries use (Ceres and
# KDL, Debian's, compiled without sanitizers): under ASan (__SANITIZE_ADDRESS__)
# Eigen otherwise switches to its own aligned malloc, and a matrix that
# our instantiation of resize() allocated and Ceres' inlined code freed
# (or the reverse, as the linker picks one of the two definitions) is a
# bad free: seen in ceres::Covariance under the unity build. glibc's and
# ASan's malloc are 16-byte aligned on x86-64, all Eigen asks for without
# AVX; Eigen's own assertion (on in these Debug builds) checks it.
flags="-O1 -g1 -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined -DEIGEN_MALLOC_ALREADY_ALIGNED=1"
case "${1:-}" in
  build)
    cmake -S . -B build-asan -DCMAKE_BUILD_TYPE=Debug -DLYNXSTACK_BUILD_BENCHMARKS=OFF \
      "-DCMAKE_CXX_FLAGS=$flags" "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined" >/dev/null
    cmake --build build-asan -j"${LYNXSTACK_JOBS:-2}"
    ;;
  test)
    # build-asan's own suite holds this test too: it must not run itself.
    if [ -n "${LYNXSTACK_IN_SANITIZED_SUITE:-}" ]; then
      echo "sanitize.sh: skipped: already inside the sanitized suite" >&2
      exit 77
    fi
    if [ ! -f build-asan/CTestTestfile.cmake ]; then
      echo "sanitize.sh: skipped: build-asan/ is not built (CI=true or LYNXSTACK_SANITIZE=1 bash scripts/setup.sh builds it)" >&2
      exit 77
    fi
    # Every finding fails its test: UBSan stops at the first, ASan reports
    # leaks at exit.
    export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:strict_string_checks=1}
    export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
    # Every test that exercises lynxstack's own code, but for those that
    # drive outside tools, whose lynxstack part other tests here run too
    # (docs/HARDENING.md lists them): the formatting and notebook tests (no
    # C++ of ours); the replay page in chromium (its page is written by
    # ReplayCli.*); the GNU parallel and Slurm shards (the same shards and
    # merge as TrialsCli.*); the install consumer (CMake's install rules).
    # Not the fuzz runs either (build/'s suite runs them from build-fuzz/,
    # sanitized already), nor this one.
    export LYNXSTACK_IN_SANITIZED_SUITE=1
    ctest --test-dir build-asan --output-on-failure -j2 \
      -E "^(Format\\.|Notebooks\\.|Viewer\\.|Trials\\.(GnuParallel|Slurm)|install_consumer$|Sanitizers\\.|Fuzz\\.)"
    ;;
  *)
    echo "sanitize.sh: usage: sanitize.sh build|test" >&2
    exit 2
    ;;
esac
