import sys
from _record import record, captured

with captured() as out:
    print "a", 1
    print "b",
    print "c"
    print ("d", 2)
    print
    print >>sys.stdout, "e", 3.5
record(out.getvalue())
