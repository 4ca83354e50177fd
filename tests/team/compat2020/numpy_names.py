import numpy as np
from _record import record

record({"aliases": [np.int is int, np.float is float, np.bool is bool, np.object is object,
                    np.complex is complex, np.str is str],
        "long": np.long(7), "unicode": np.unicode("u"), "asscalar": np.asscalar(np.array([2.5])),
        "dtype": np.zeros(2, dtype=np.int).dtype.kind})
