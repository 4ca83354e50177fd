import numpy as np
from _record import record

a = np.array([1.0, 2.0])
r = np.array([a[0:1], a[1:2], 0])
s = np.asarray([[1, 2], [3]])
try:
    np.array([[1, 2], [3]], dtype=float)
    typed = "no error"
except ValueError:
    typed = "ValueError"
record(dict(dtype=str(r.dtype), shape=list(r.shape), first=r[0].tolist(), s=[str(s.dtype), len(s)],
            rectangular=str(np.array([[1, 2], [3, 4]]).dtype), typed=typed))
