#!/usr/bin/env bash
# Executes every notebook in notebooks_data/notebooks/ headless on the
# checked-in data (Debian's jupyter nbconvert and python3 kernel), into a
# temporary folder: a notebook that raises, or whose data is missing or
# wrong, fails. The checked-in notebooks are left as they are.
#   bash notebooks_data/run_notebooks.sh
# With LYNXSTACK_SAVE_FIGURES=DIR the notebooks also write their figures there.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
export LYNXSTACK_NOTEBOOKS_DATA=$here
# matches_from_python imports the module from build/python (or LYNXSTACK_PYTHONPATH).
# The kernel is Debian's python3 (where python3-pandas and python3-matplotlib are),
# whatever python3 comes first on PATH.
export PATH=/usr/bin:$PATH
if [ -n "${LYNXSTACK_SAVE_FIGURES:-}" ]; then
  mkdir -p "$LYNXSTACK_SAVE_FIGURES"
  LYNXSTACK_SAVE_FIGURES=$(cd "$LYNXSTACK_SAVE_FIGURES" && pwd)
  export LYNXSTACK_SAVE_FIGURES
fi
status=0
for notebook in "$here"/notebooks/*.ipynb; do
  name=$(basename "$notebook")
  if /usr/bin/python3 -m nbconvert --to notebook --execute --ExecutePreprocessor.timeout=300 \
       --ExecutePreprocessor.kernel_name=python3 --output-dir "$tmp" "$notebook" \
       >"$tmp/$name.log" 2>&1; then
    echo "run_notebooks: $name ran"
  else
    echo "run_notebooks: $name failed:" >&2
    tail -20 "$tmp/$name.log" >&2
    status=1
  fi
done
exit $status
