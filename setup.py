"""Builds the lynxstack package's compiled part, _lynxstack, with the
project's CMake: the `lynxstack_python` target in the project's build tree
(build/, as scripts/setup.sh configures it; LYNXSTACK_BUILD_DIR names
another), configured here first if it is not yet. Only that target is
built, on what the tree has built already; the module it makes is put into
the package. Why not scikit-build: Debian 12 packages scikit-build classic
only, which configures and builds the whole project again in a tree of its
own; this reuses the tree the README's set-up built, offline.

The metadata is in pyproject.toml."""
import importlib.util
import os
import shutil
import subprocess
import sys

from setuptools import Extension, setup
from setuptools.command.build_ext import build_ext

ROOT = os.path.dirname(os.path.abspath(__file__))

# The module is built for Debian's /usr/bin/python3 (its headers and ABI,
# with Debian's numpy): pip must run in a venv made from it. Another
# interpreter first on PATH (pyenv, conda) lacks numpy and wheel offline, or
# is another version: say so in one line.
DEBIAN_PYTHON = "/usr/bin/python3"
_debian = subprocess.run([DEBIAN_PYTHON, "-c", "import sys; print(*sys.version_info[:2])"],
                         capture_output=True, text=True).stdout.split()
_missing = [m for m in ("numpy", "wheel") if importlib.util.find_spec(m) is None]
if _missing or _debian != [str(sys.version_info[0]), str(sys.version_info[1])]:
    sys.exit(f"setup.py: lynxstack builds for Debian's {DEBIAN_PYTHON} and its numpy; "
             f"{sys.executable} (Python {sys.version.split()[0]}) "
             f"{'lacks ' + ', '.join(_missing) if _missing else 'is another version'}: "
             f"make the venv with {DEBIAN_PYTHON} -m venv --system-site-packages V")


class CMakeExtension(Extension):
    def __init__(self, name):
        super().__init__(name, sources=[])


class CMakeBuild(build_ext):
    def build_extension(self, ext):
        build_dir = os.environ.get("LYNXSTACK_BUILD_DIR") or os.path.join(ROOT, "build")
        jobs = os.environ.get("LYNXSTACK_JOBS", "2")
        if not os.path.exists(os.path.join(build_dir, "CMakeCache.txt")):
            self._run(["cmake", "-S", ROOT, "-B", build_dir, "-DCMAKE_BUILD_TYPE=Release"])
        self._run(["cmake", "--build", build_dir, "--target", "lynxstack_python", "-j", jobs])
        built = os.path.join(build_dir, "python", "lynxstack")
        modules = [f for f in os.listdir(built) if f.startswith("_lynxstack.") and f.endswith(".so")]
        if len(modules) != 1:
            sys.exit(f"setup.py: expected one _lynxstack module in {built}, found {modules}")
        target = self.get_ext_fullpath(ext.name)
        os.makedirs(os.path.dirname(target), exist_ok=True)
        shutil.copyfile(os.path.join(built, modules[0]), target)

    @staticmethod
    def _run(command):
        print("setup.py:", " ".join(command), flush=True)
        subprocess.run(command, check=True)


setup(
    ext_modules=[CMakeExtension("lynxstack._lynxstack")],
    cmdclass={"build_ext": CMakeBuild},
    # setuptools' own files beside the CMake tree's, not among them.
    options={"build": {"build_base": os.path.join("build", "python-package")},
             "egg_info": {"egg_base": os.path.join("build", "python-package")}},
)
