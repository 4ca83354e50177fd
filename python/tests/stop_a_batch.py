"""Run by test_module.py: starts a long batch (trials or bench match) in
this interpreter, for the test to interrupt with SIGINT; reports how it
stopped, how many of its worker processes are left, and plays a match after
to show the interpreter still works."""
import os, sys, time
import lynxstack

def children():
    """This process's live children (from /proc: ppid is stat's 4th field)."""
    me = str(os.getpid()); n = 0
    for p in os.listdir("/proc"):
        if p.isdigit():
            try:
                with open(f"/proc/{p}/stat") as f:
                    if f.read().rsplit(")", 1)[1].split()[1] == me: n += 1
            except OSError: pass
    return n

kind = sys.argv[1]
print("start", flush=True)
t0 = time.time()
try:
    if kind == "trials":
        lynxstack.trials(test="match", trials=40, jobs=2)
    else:
        lynxstack.bench_match(first=1, last=100)
    print("finished", flush=True)
except KeyboardInterrupt:
    print(f"interrupted after {time.time() - t0:.1f} s; children {children()}", flush=True)
m = lynxstack.match(seed=1, duration=1)
print("after", m["red"]["policy"], flush=True)
