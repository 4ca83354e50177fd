import os
import sys

sys.path.append(os.getcwd() + "/lib")  # as the course's scripts added ../Core
import oldmod
from _record import record

record(oldmod.shout(7))
