#!/usr/bin/env bash
# Where a CI run's time went: the phases scripts/setup.sh logged (apt and
# npm, each build tree), the suite, the sanitized suite and the fuzz runs
# inside it, and the slowest tests of build/ and of build-asan/. .ci/run
# prints it at the end of every run; docs/BENCHMARKS.md ("CI") has one.
#
#   bash scripts/ci_phases.sh PHASE_LOG RUN_START RUN_END
#
# PHASE_LOG: the lines setup.sh appends when LYNXSTACK_PHASE_LOG names a
# file: "NAME<TAB>START<TAB>END", epoch seconds. RUN_START, RUN_END: the
# run's own, epoch seconds. The tests' times are ctest's own
# (Testing/Temporary/LastTest.log of each tree).
set -uo pipefail
cd "$(dirname "$0")/.."
log=${1:?usage: ci_phases.sh PHASE_LOG RUN_START RUN_END}
run_start=${2:?}
run_end=${3:?}

# "NAME SECONDS" for every test of a tree's last ctest run.
test_times() {
  local last=$1/Testing/Temporary/LastTest.log
  [ -f "$last" ] || return 0
  awk '/^[0-9]+\/[0-9]+ Test: /{name=$3}
       /^Test time = /{if (name != "") print name, $4; name=""}' "$last"
}

# b - a, for epoch seconds with fractions (no bc on a fresh machine).
minus() { awk -v a="$2" -v b="$1" 'BEGIN {print b - a}'; }

setup_end=$run_start
printf '\nci: where the time went\n'
printf '  %-50s %8s\n' phase seconds
if [ -f "$log" ]; then
  while IFS=$'\t' read -r name start end; do
    printf '  %-50s %8.0f\n' "$name" "$(minus "$end" "$start")"
    setup_end=$end
  done <"$log"
fi
printf '  %-50s %8.0f\n' "suite (ctest -j2 in build/)" "$(minus "$run_end" "$setup_end")"
times=$(test_times build)
sanitized=$(awk '$1 == "Sanitizers.WholeSuiteUnderAsanAndUbsan" {print $2}' <<<"$times")
printf '  %-50s %8.0f\n' "  of which the sanitized suite (alone)" "${sanitized:-0}"
fuzz=$(awk '$1 ~ /^Fuzz\./ {s += $2; n++} END {printf "%d %.0f", n, s}' <<<"$times")
printf '  %-50s %8s\n' "  of which the fuzz runs (${fuzz% *}, sum, 2 at a time)" "${fuzz#* }"
printf '  %-50s %8.0f\n' total "$(minus "$run_end" "$run_start")"

for tree in build build-asan; do
  [ -f "$tree/Testing/Temporary/LastTest.log" ] || continue
  printf '\nci: the 10 slowest tests of %s/ (s)\n' "$tree"
  test_times "$tree" | sort -k2,2 -rn | head -10 | awk '{printf "  %-60s %8.1f\n", $1, $2}'
done
