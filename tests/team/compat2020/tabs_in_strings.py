from _record import record


def f(x):
	if x:
		return """a
	b"""
        return "c\
	d"  # the string's tab stays; the indent is a tab's 8 columns


record([f(True), f(False)])
