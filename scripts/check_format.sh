#!/usr/bin/env bash
# Fails (exit 1) if any C++ source of the project differs from what
# clang-format makes of it under .clang-format (Google, 100 columns), and
# names the files. Run by the test suite (Format.SourcesAreClangFormatted).
#
#   bash scripts/check_format.sh          # check
#   bash scripts/check_format.sh --fix    # rewrite the files in place
set -euo pipefail
cd "$(dirname "$0")/.."

formatter=""
for c in clang-format-14 clang-format; do
  if command -v "$c" >/dev/null 2>&1; then formatter="$c"; break; fi
done
if [ -z "$formatter" ]; then
  echo "check_format: clang-format not found (Debian package clang-format; scripts/setup.sh installs it)" >&2
  exit 2
fi

# The project's own sources: the module directories, not build trees or
# uncommitted experiments.
mapfile -t files < <(find api app bench control estimators include match ocp python sim src team tests trials \
  -type f \( -name '*.cc' -o -name '*.h' \) | LC_ALL=C sort)

if [ "${1:-}" = "--fix" ]; then
  "$formatter" -i --style=file "${files[@]}"
  exit 0
fi

# One run over all of them; it names each place that would change.
report=$("$formatter" --style=file --dry-run -Werror "${files[@]}" 2>&1 >/dev/null || true)
mapfile -t bad < <(printf '%s\n' "$report" | sed -n 's/^\([^:]*\):[0-9]*:[0-9]*: error:.*/\1/p' | LC_ALL=C sort -u)
if ((${#bad[@]})); then
  echo "check_format: ${#bad[@]} of ${#files[@]} files are not clang-formatted (bash scripts/check_format.sh --fix):" >&2
  printf '  %s\n' "${bad[@]}" >&2
  exit 1
fi
echo "check_format: ${#files[@]} files clang-formatted"
