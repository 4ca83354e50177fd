from _record import record

try:
    raise ValueError, "bad"
except ValueError, e:
    record(str(e))
