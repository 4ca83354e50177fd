from _record import record

record([0777, 0xffL, 10L, 2 ** 64L])
