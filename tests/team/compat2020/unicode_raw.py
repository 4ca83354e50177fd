from _record import record

record([ur"a\b", u"caf\xe9"])
