from _record import record

d = {"a": 1, "b": 2}
out = {"has_key": d.has_key("a"), "iteritems": sorted(d.iteritems()),
       "itervalues": sorted(d.itervalues()), "xrange": list(xrange(2)), "unicode": unicode("x"),
       "basestring": isinstance("x", basestring), "long": long(3),
       "cmp": [cmp(1, 2), cmp(2, 2), cmp(3, 2)], "unichr": unichr(233),
       "reduce": reduce(lambda a, b: a + b, [1, 2, 3])}
try:
    raw_input()
except EOFError:  # stdin is /dev/null
    out["raw_input"] = "EOFError"
record(out)
