import Queue
import StringIO
import cPickle
from _record import record

q = Queue.Queue()
q.put(5)
s = StringIO.StringIO()
s.write("hi")
record(dict(queue=q.get(), pickle=cPickle.loads(cPickle.dumps([1, 2])), stringio=s.getvalue()))
