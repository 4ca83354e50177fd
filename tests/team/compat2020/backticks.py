from _record import record

record(`[1, 'a']`)
