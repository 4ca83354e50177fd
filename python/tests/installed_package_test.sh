#!/usr/bin/env bash
# The package as a user installs it: a venv on Debian's python3 with its
# system packages (numpy, pytest), `pip install --no-build-isolation
# --no-index` of the source tree (offline; the module built in BUILD_DIR),
# then, from /, the README's one-liner, the public names and a docstring,
# the version, the Python tests against the installed package, and a wheel.
#
#   installed_package_test.sh SOURCE_DIR BUILD_DIR LYNXSTACK_BIN
set -euo pipefail
source_dir=$1 build_dir=$2 bin=$3
venv="$build_dir/python-venv"
rm -rf "$venv" "$build_dir/python-dist"
/usr/bin/python3 -m venv --system-site-packages "$venv"
LYNXSTACK_BUILD_DIR="$build_dir" "$venv/bin/pip" install --quiet --no-build-isolation --no-index \
  "$source_dir"
cd /
unset PYTHONPATH
winner=$("$venv/bin/python" -c "import lynxstack; print(lynxstack.match(seed=1)['winner'])")
case "$winner" in red | blue | tie) ;; *) echo "match(seed=1)['winner'] is '$winner'" >&2; exit 1 ;; esac
"$venv/bin/python" - "$venv" "$bin" <<'PY'
import pydoc, subprocess, sys
import lynxstack
venv, binary = sys.argv[1], sys.argv[2]
assert lynxstack.__file__.startswith(venv), f"imported from {lynxstack.__file__}, not the venv"
public = {"Simulator", "bench_match", "calibrate", "course", "fk", "ik", "match", "read_replay",
          "score", "tournament", "trials"}
assert set(lynxstack.__all__) == public, lynxstack.__all__
assert {n for n in dir(lynxstack) if not n.startswith("_")} == public, dir(lynxstack)
text = pydoc.render_doc(lynxstack.match, renderer=pydoc.plaintext)
assert "duration: the match's length, s of match time" in text, text
from importlib.metadata import version
cli = subprocess.run([binary, "--version"], capture_output=True, text=True, check=True).stdout
assert version("lynxstack") in cli, (version("lynxstack"), cli)
print(f"installed: {lynxstack.__file__}; match(seed=1) won by red or blue; version {version('lynxstack')}")
PY
LYNXSTACK_BIN="$bin" LYNXSTACK_EXPECT_INSTALLED="$venv" "$venv/bin/python" -m pytest -q \
  -p no:cacheprovider "$source_dir/python/tests"
# A wheel, as `python3 -m build` makes it (from the source tree: its own
# build/ folder would shadow the build module from /).
cd "$source_dir"
LYNXSTACK_BUILD_DIR="$build_dir" /usr/bin/python3 -m build --no-isolation --wheel \
  --outdir "$build_dir/python-dist" >/dev/null
ls "$build_dir"/python-dist/lynxstack-*.whl
