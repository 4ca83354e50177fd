from _record import record


def f(x):
	if x:
		return 1
        return 2  # eight spaces: one tab, as Python 2 counted


record([f(True), f(False)])
