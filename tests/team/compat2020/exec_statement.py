from _record import record

ns = {}
exec "x = 6 * 7" in ns
exec "z = 5"
record([ns["x"], z])
