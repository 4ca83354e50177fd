"""--compat 2020, numpy: where numpy 1.24 (Debian 12) refuses what numpy
1.13 (the course's Ubuntu 18.04) ran.

- The names 1.24 removed, as 1.13 had them: np.int, np.float, np.bool,
  np.object, np.complex and np.str were the builtins int, float, bool,
  object, complex and str; np.long and np.unicode were Python 2's long and
  unicode (Python 3's int and str); np.asscalar(a) was a.item().
- A ragged nested sequence, np.array([a[0], a[1], 0]) with a[0] a
  1-element array: 1.13 made an object array of its items; 1.24 raises
  "inhomogeneous shape". np.array and np.asarray retry such a call with
  dtype=object when it named no dtype (with a dtype, 1.13 raised too).
  The first one writes one line to the log; each is counted for the result
  (the count goes with the script's next request to lynxstack).
The whole process's numpy is changed, the stand-ins' uses too: none of
theirs depends on what changed.
"""

import sys

_REMOVED = {"int": int, "float": float, "bool": bool, "object": object, "complex": complex,
            "str": str, "long": int, "unicode": str}

ragged_arrays = 0


def _caller():
    """file:line of the call into numpy, outside this module."""
    frame = sys._getframe(2)
    return "%s:%d" % (frame.f_code.co_filename, frame.f_lineno)


def _object_array_where_ragged(real, on_ragged):
    def call(*args, **kwargs):
        try:
            return real(*args, **kwargs)
        except ValueError as e:
            dtype = args[1] if len(args) > 1 else kwargs.get("dtype")
            if dtype is not None or "inhomogeneous" not in str(e):
                raise
            if len(args) > 1:  # the dtype given as None, by position
                args = args[:1] + (object,) + args[2:]
            else:
                kwargs = dict(kwargs, dtype=object)
            result = real(*args, **kwargs)
        global ragged_arrays
        ragged_arrays += 1
        if ragged_arrays == 1:
            print("lynxstack --compat 2020: %s: np.%s of a ragged sequence made an object "
                  "array, as numpy 1.13 did (numpy 1.24 raises); the result counts them"
                  % (_caller(), real.__name__), file=sys.stderr)
        on_ragged(ragged_arrays)
        return result
    call.__name__, call.__doc__ = real.__name__, real.__doc__
    return call


def install(on_ragged):
    """Changes numpy as above; on_ragged(count) after each ragged array."""
    import numpy
    for name, value in _REMOVED.items():
        setattr(numpy, name, value)
    numpy.asscalar = lambda a: a.item()
    numpy.array = _object_array_where_ragged(numpy.array, on_ragged)
    numpy.asarray = _object_array_where_ragged(numpy.asarray, on_ragged)
