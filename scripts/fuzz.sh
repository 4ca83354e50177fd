#!/usr/bin/env bash
# The libFuzzer targets of tests/fuzz (one per parser; docs/HARDENING.md).
#
#   bash scripts/fuzz.sh build          # build-fuzz/: clang, libFuzzer, ASan + UBSan
#   bash scripts/fuzz.sh run NAME [S]   # fuzz NAME for S seconds (default
#                                       # LYNXSTACK_FUZZ_SECONDS, else 60 or 30) from
#                                       # tests/fuzz/corpus/NAME; exits 77
#                                       # (skipped) when build-fuzz/ was not built
#   bash scripts/fuzz.sh list
#
# scripts/setup.sh builds build-fuzz/ under CI=true or LYNXSTACK_SANITIZE=1,
# and the suite in build/ runs each target as Fuzz.NAME. What a run finds
# (a crash, an uncaught exception, a broken invariant, an input slower than
# 10 s, a leak) fails it; the input is kept in build-fuzz/findings/NAME/ and
# printed in base64. It then belongs in tests/fuzz/corpus/NAME/ (where
# FuzzCorpus.NAME replays it in the ordinary build), with the fix.
set -euo pipefail
cd "$(dirname "$0")/.."
targets=(sensing_log state_json replay trials_csv trials_settings command_line team_request)
# Eigen's allocator must be the one the prebuilt libraries use (Ceres and
# KDL, Debian's, compiled without sanitizers): under ASan (__SANITIZE_ADDRESS__)
# Eigen otherwise switches to its own aligned malloc, and a matrix that
# our instantiation of resize() allocated and Ceres' inlined code freed
# (or the reverse, as the linker picks one of the two definitions) is a
# bad free: seen in ceres::Covariance under the unity build. glibc's and
# ASan's malloc are 16-byte aligned on x86-64, all Eigen asks for without
# AVX; Eigen's own assertion (on in these Debug builds) checks it.
flags="-O1 -g1 -fno-omit-frame-pointer -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -DEIGEN_MALLOC_ALREADY_ALIGNED=1"
case "${1:-}" in
  build)
    CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=Debug \
      -DLYNXSTACK_BUILD_FUZZERS=ON -DLYNXSTACK_BUILD_TESTS=OFF -DLYNXSTACK_BUILD_BENCHMARKS=OFF \
      "-DCMAKE_CXX_FLAGS=$flags" "-DCMAKE_EXE_LINKER_FLAGS=-fsanitize=address,undefined" >/dev/null
    cmake --build build-fuzz --target fuzzers -j"${LYNXSTACK_JOBS:-2}"
    ;;
  list)
    printf '%s\n' "${targets[@]}"
    ;;
  run)
    name=${2:?usage: fuzz.sh run NAME [SECONDS]}
    # Each target's default time finds again, from its corpus without the
    # input that fixed it, the defect that target found (docs/HARDENING.md,
    # "Fuzzing"): trials_csv's quoting and the replay's type errors were
    # re-found at 26 s (seed 1, this 2-core machine), so 60 s for them, a
    # margin for a machine twice as slow; 30 s for the others.
    case "$name" in
      trials_csv | replay) default_seconds=60 ;;
      *) default_seconds=30 ;;
    esac
    seconds=${3:-${LYNXSTACK_FUZZ_SECONDS:-$default_seconds}}
    if [[ ! " ${targets[*]} " =~ " $name " ]]; then
      echo "fuzz.sh: no target '$name' (fuzz.sh list)" >&2
      exit 2
    fi
    binary=build-fuzz/bin/fuzz_$name
    if [ ! -x "$binary" ]; then
      echo "fuzz.sh: skipped: $binary is not built (CI=true or LYNXSTACK_SANITIZE=1 bash scripts/setup.sh builds it)" >&2
      exit 77
    fi
    work=$(mktemp -d)
    trap 'rm -rf "$work"' EXIT
    mkdir -p "$work/corpus" "$work/artifacts"
    dict=()
    if [ -f "tests/fuzz/$name.dict" ]; then dict=("-dict=tests/fuzz/$name.dict"); fi
    # A replay's header and a log's header with a few seconds of rows need
    # more than 8 KiB.
    max_len=8192
    case "$name" in replay | sensing_log) max_len=32768 ;; esac
    # New inputs go to the first directory (temporary); the checked-in corpus
    # is read only.
    export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
    export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
    status=0
    # A fixed seed: the same sequence of inputs in every run (how far it gets
    # in the time depends on the machine); LYNXSTACK_FUZZ_SEED=0 draws one.
    "$binary" -seed="${LYNXSTACK_FUZZ_SEED:-1}" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -max_len="$max_len" \
      -print_final_stats=1 -artifact_prefix="$work/artifacts/" "${dict[@]}" \
      "$work/corpus" "tests/fuzz/corpus/$name" >"$work/log" 2>&1 || status=$?
    grep -E "^(#[0-9]+ *DONE|stat::number_of_executed_units|stat::new_units_added)" "$work/log" || true
    if [ "$status" -ne 0 ]; then
      tail -60 "$work/log"
      mkdir -p "build-fuzz/findings/$name"
      for f in "$work"/artifacts/*; do
        [ -f "$f" ] || continue
        cp "$f" "build-fuzz/findings/$name/"
        echo "fuzz.sh: $name found $(basename "$f"), kept in build-fuzz/findings/$name/; base64: $(base64 -w0 "$f")"
      done
      exit 1
    fi
    echo "fuzz.sh: $name: ${seconds} s, no finding"
    ;;
  *)
    echo "fuzz.sh: usage: fuzz.sh build | run NAME [SECONDS] | list" >&2
    exit 2
    ;;
esac
