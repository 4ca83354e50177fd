import numpy as np
from _record import record
from true_division import seven_halves


class Old:
    def __div__(self, other):
        return "div"

    def __rdiv__(self, other):
        return "rdiv"


x = np.array([8, 9])
alias = x
try:
    x /= 2  # in place
except TypeError:
    alias = "TypeError"
k = 9
k /= 2
lst = [10, 20]
lst[1] /= 3
y = np.array([1.0, 3.0])
y_alias = y
y /= 2
try:
    old = [Old() / 2, 2 / Old()]
except TypeError:
    old = "TypeError"
record(dict(ints=[7 / 2, -7 / 2, True / 2], floats=[7.0 / 2, 7 / 2.0],
            numpy_scalar=float(np.int64(7) / 2), numpy_scalars=float(np.int32(7) / np.int64(2)),
            numpy_array=(np.array([7, -7]) / 2).tolist(), numpy_float=(np.array([7.0]) / 2).tolist(),
            in_place=alias if isinstance(alias, str) else alias.tolist(), k=k, lst=lst,
            float_in_place=y_alias.tolist(), old=old, future=seven_halves,
            # JSON cannot tell 3 from 3.0: the types can
            types=[type(7 / 2).__name__, type(np.int64(7) / 2).__name__,
                   (np.array([7]) / 2).dtype.name, type(7 / 2.0).__name__]))
