import numpy as np
from _record import record

record([round(2.5), round(-2.5), round(0.5), round(1.5), round(-0.5), round(2.675, 2),
        round(1225.0, -1), round(7), type(round(7)).__name__, round(np.float64(3.5))])
