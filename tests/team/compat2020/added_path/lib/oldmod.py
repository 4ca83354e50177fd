def shout(x):
    print "shouting", x
    return `x` + "!"
