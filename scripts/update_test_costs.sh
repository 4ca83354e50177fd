#!/usr/bin/env bash
# Writes tests/test_costs.txt from the last runs of build-asan/'s and
# build/'s suites: every test of a second or more, with its time in
# build-asan/ where its last run ran it (the sanitized suite is the one whose
# order matters most), else in build/. A fresh tree copies the file into
# Testing/Temporary/CTestCostData.txt (tests/CMakeLists.txt), so that ctest
# -j2 starts the longest tests first instead of in declaration order; a
# tree's own runs then keep their own costs. A fuzz run skipped (a tree
# without build-fuzz/) is given 30 s.
#
#   bash scripts/update_test_costs.sh    # after a CI=true run of the suite
set -euo pipefail
cd "$(dirname "$0")/.."
out=tests/test_costs.txt
costs() { [ -f "$1/Testing/Temporary/CTestCostData.txt" ] && sed '/^---$/q' "$1/Testing/Temporary/CTestCostData.txt" | grep -v '^---$'; }
{
  {
    # build-asan/'s costs of the tests its last run ran (the others, left
    # out of the sanitized suite, keep their copied cost there).
    ran=$(awk '/^[0-9]+\/[0-9]+ Test: /{print $3}' build-asan/Testing/Temporary/LastTest.log 2>/dev/null || true)
    costs build-asan | awk -v ran="$ran" 'BEGIN {n = split(ran, r, "\n"); for (i = 1; i <= n; ++i) ok[r[i]] = 1}
                                          ($1 in ok) {print "asan", $0}'
    costs build | awk '{print "release", $0}'
  } | awk '
      { name = $2; cost = $4 + 0
        if (name ~ /^Fuzz\./ && cost < 1) cost = 30
        if (!(name in seen)) { seen[name] = 1; c[name] = cost; order[++n] = name } }
      END { for (i = 1; i <= n; ++i) if (c[order[i]] >= 1) printf "%s 1 %.1f\n", order[i], c[order[i]] }' |
    sort -k3,3 -rn
  echo "---"
} >"$out"
echo "update_test_costs: $(($(wc -l <"$out") - 2)) tests in $out"
