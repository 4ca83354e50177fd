from _record import record

record([1 <> 2, 1 <> 1])
