import sys
from _record import record

total = reduce(lambda a, b: a + b, [1, 2])
try:
    raise ValueError, "here"
except ValueError:
    line = sys.exc_info()[2].tb_lineno
record([total, line])
