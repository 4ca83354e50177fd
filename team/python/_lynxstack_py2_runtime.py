"""--compat 2020, the runtime: what a module read as Python 2.7 calls where
Python 3 means something else (_lynxstack_py2_source binds these names).

Each follows the Python 2.7 documentation and its C source:
- `/` (div, idiv): between integers, Python's or numpy's (scalars and
  arrays of an integer dtype), it floors, as `//` does; otherwise it is
  true division, or a class's own __div__ / __rdiv__ / __idiv__ where it
  has them (Python 3 never calls those).
- round(x, n=0): rounds the exact binary value of float(x) to n decimal
  places, halves away from zero, and returns a float (Python 3 rounds
  halves to even and returns an int for round(x)). round(2.5) is 3.0,
  round(-0.5) is -1.0, round(2.675, 2) is 2.67 (2.675 is 2.67499... in
  binary, as in Python 2.7).
- cmp(a, b): -1, 0 or 1; file: open; reduce, intern, reload: where
  Python 3 moved them (functools, sys, importlib).
"""

import decimal
import functools
import importlib
import math
import numbers
import operator
import sys

__all__ = ["round", "cmp", "file", "reduce", "intern", "reload", "__lynxstack_div__",
           "__lynxstack_idiv__"]


def _integral(x):
    if isinstance(x, numbers.Integral):  # int, bool, numpy's integer scalars
        return True
    return getattr(getattr(x, "dtype", None), "kind", None) in ("i", "u")


def _dunder(a, name, b):
    method = getattr(type(a), name, None)
    return NotImplemented if method is None else method(a, b)


def __lynxstack_div__(a, b):
    # A class's own __div__ first (an int subclass may have one), then the
    # integers' floor.
    result = _dunder(a, "__div__", b)
    if result is NotImplemented:
        result = _dunder(b, "__rdiv__", a)
    if result is not NotImplemented:
        return result
    return a // b if _integral(a) and _integral(b) else a / b


def __lynxstack_idiv__(a, b):
    """What `a /= b` assigns back to a (in place where a is mutable)."""
    result = _dunder(a, "__idiv__", b)
    if result is not NotImplemented:
        return result
    if hasattr(type(a), "__div__") or hasattr(type(b), "__rdiv__"):
        return __lynxstack_div__(a, b)
    if _integral(a) and _integral(b):
        return operator.ifloordiv(a, b)
    return operator.itruediv(a, b)


# Python 2.7's bounds (bltinmodule.c): beyond them every double is unchanged,
# or rounds to zero.
_NDIGITS_MAX, _NDIGITS_MIN = 323, -308
# Enough digits for any double's integer part (309) and 323 decimals.
_HALF_AWAY = decimal.Context(prec=1000, rounding=decimal.ROUND_HALF_UP)


def round(number, ndigits=0):  # noqa: A001 (Python 2's, by design)
    x = float(number)
    n = int(ndigits)
    if not math.isfinite(x) or x == 0.0 or n > _NDIGITS_MAX:
        return x
    if n < _NDIGITS_MIN:
        return 0.0 * x
    quantum = decimal.Decimal(1).scaleb(-n)
    y = float(decimal.Decimal(x).quantize(quantum, context=_HALF_AWAY))
    if math.isinf(y):
        raise OverflowError("rounded value too large to represent")
    return y


def cmp(a, b):
    return (a > b) - (a < b)


file = open
reduce = functools.reduce
intern = sys.intern
reload = importlib.reload
