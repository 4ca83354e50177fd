"""--compat 2020: a team's own modules read as Python 2.7 read them
(_lynxstack_py2_source), numpy as 1.13 behaved (_lynxstack_numpy113).

The team's own modules are the script and every .py file imported from its
folder or from a folder it adds to sys.path, never one under the standard
library, site-packages or lynxstack's stand-ins. An import hook first on
sys.meta_path finds such a module as Python 3's path finder would and
gives it a loader that compiles it as Python 2.7 (never from a cached .pyc,
which a run without --compat may have written).

Without --compat, hint() names --compat 2020 for an exception the way
2020's code fails on Python 3.11 and numpy 1.24.
"""

import importlib.machinery
import os
import site
import sys
import sysconfig
import types


def _real(path):
    return os.path.realpath(path) + os.sep


def _library_dirs():
    dirs = {sysconfig.get_paths()[k] for k in ("stdlib", "platstdlib", "purelib", "platlib")}
    dirs.update(site.getsitepackages())
    dirs.add(site.getusersitepackages())
    dirs.update(p for p in sys.path
                if os.path.basename(p.rstrip(os.sep)) in ("site-packages", "dist-packages"))
    return [_real(d) for d in dirs if d]


class _Py2Loader(importlib.machinery.SourceFileLoader):
    def get_code(self, fullname):
        import _lynxstack_py2_source as source
        path = self.get_filename(fullname)
        return source.compile_py2(self.get_data(path), path,
                                  in_package="." in fullname or self.is_package(fullname))


class _TeamFinder:
    """Finds the team's own modules (see the module's doc) for _Py2Loader."""

    def __init__(self, script_dir, standins_dir):
        self.base_path = [p for p in sys.path if _real(p) != _real(script_dir)]
        self.team_dir = _real(script_dir)
        self.excluded = _library_dirs() + [_real(standins_dir)]

    def _is_team_file(self, origin):
        f = os.path.realpath(origin)
        if any(f.startswith(d) for d in self.excluded):
            return False
        added = [_real(p) for p in sys.path if p not in self.base_path]
        return any(f.startswith(d) for d in [self.team_dir] + added)

    def find_spec(self, name, path, target=None):
        spec = importlib.machinery.PathFinder.find_spec(name, path, target)
        if spec is None or type(spec.loader) is not importlib.machinery.SourceFileLoader or \
                not self._is_team_file(spec.origin):
            return None
        spec.loader = _Py2Loader(spec.loader.name, spec.loader.path)
        return spec

    def invalidate_caches(self):
        pass


def install(script, standins_dir, on_ragged):
    """From here on the team's modules import as Python 2.7, numpy as 1.13."""
    import _lynxstack_numpy113
    _lynxstack_numpy113.install(on_ragged)
    # Where Python 3's path finder stands: built-in and frozen modules (sys,
    # math, ...) are still found first, as they were by Python 2.
    at = next((i for i, f in enumerate(sys.meta_path)
               if f is importlib.machinery.PathFinder), len(sys.meta_path))
    sys.meta_path.insert(at, _TeamFinder(os.path.dirname(script), standins_dir))


def run_main(script):
    """runpy.run_path(script, run_name="__main__"), compiled as Python 2.7."""
    import _lynxstack_py2_source as source
    with open(script, "rb") as f:
        code = source.compile_py2(f.read(), script)
    main = types.ModuleType("__main__")
    main.__file__ = script
    main.__builtins__ = __builtins__
    sys.modules["__main__"] = main
    exec(code, main.__dict__)


# How 2020's code stops on Python 3.11 and numpy 1.24 (the first line of the
# exception), and what --compat 2020 does about it.
# A SyntaxError (TabError included) looks like 2020's when its file reads as
# Python 2.7.
_PY2_SIGNS = (
    (AttributeError, "module 'numpy' has no attribute '"),
    (AttributeError, "object has no attribute 'has_key'"),
    (AttributeError, "object has no attribute 'iteritems'"),
    (AttributeError, "object has no attribute 'itervalues'"),
    (AttributeError, "object has no attribute 'iterkeys'"),
    (ValueError, "inhomogeneous shape"),
    (ModuleNotFoundError, "No module named 'Queue'"),
    (ModuleNotFoundError, "No module named 'cPickle'"),
    (ModuleNotFoundError, "No module named 'StringIO'"),
    (ModuleNotFoundError, "No module named 'cStringIO'"),
    (ModuleNotFoundError, "No module named 'urllib2'"),
)
_PY2_NAMES = ("xrange", "raw_input", "unicode", "basestring", "long", "unichr", "reduce",
              "execfile", "cmp", "file")


def _reads_as_python2(path):
    import _lynxstack_py2_source as source
    try:
        with open(path, "rb") as f:
            source.translate(f.read(), path, in_package=False)
        return True
    except Exception:  # unreadable, not Python 2 either, or no lib2to3 in this python
        return False


def hint(exc):
    """' (...: --compat 2020 runs it)' for an exception 2020's code raises on
    Python 3, else ''."""
    text = str(exc)
    if isinstance(exc, SyntaxError):
        looks_2020 = bool(exc.filename) and _reads_as_python2(exc.filename)
    elif isinstance(exc, NameError):
        looks_2020 = any(text.startswith("name '%s' is not" % n) for n in _PY2_NAMES)
    else:
        looks_2020 = any(isinstance(exc, kind) and sign in text for kind, sign in _PY2_SIGNS)
    if not looks_2020:
        return ""
    return " (this looks like Python 2 code, as the course's was in 2020: --compat 2020 runs it)"
