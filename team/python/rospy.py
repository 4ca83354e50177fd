"""lynxstack's stand-in for what team scripts used of rospy, on the match clock.

get_time() and Time.now() are match time (s since the start signal);
sleep() and Rate.sleep() wait in match time on both clocks, as rospy did on
Gazebo's simulated time: they end at the first tick at or after their end
(in realtime, if the simulator falls behind the wall clock, they wait for it).
"""

import sys

import _lynxstack_channel as _channel


class ROSException(Exception):
    pass


class ROSInterruptException(ROSException, KeyboardInterrupt):
    pass


def _nanoseconds(secs, nsecs):
    return int(round(secs * 1e9)) + int(nsecs)


class Duration:
    def __init__(self, secs=0, nsecs=0):
        total = _nanoseconds(secs, nsecs)
        self.secs, self.nsecs = divmod(total, 1000000000)

    @classmethod
    def from_sec(cls, seconds):
        return cls(0, _nanoseconds(seconds, 0))

    def to_sec(self):
        return self.secs + self.nsecs * 1e-9

    def to_nsec(self):
        return self.secs * 1000000000 + self.nsecs

    def __add__(self, other):
        return Duration(0, self.to_nsec() + other.to_nsec())

    def __sub__(self, other):
        return Duration(0, self.to_nsec() - other.to_nsec())

    def __mul__(self, k):
        return Duration.from_sec(self.to_sec() * k)

    def __lt__(self, other):
        return self.to_nsec() < other.to_nsec()

    def __eq__(self, other):
        return isinstance(other, Duration) and self.to_nsec() == other.to_nsec()

    def __hash__(self):
        return hash(self.to_nsec())

    def __repr__(self):
        return "rospy.Duration[%d]" % self.to_nsec()


class Time(Duration):
    @classmethod
    def now(cls):
        return cls.from_sec(get_time())

    def __add__(self, other):
        return Time(0, self.to_nsec() + other.to_nsec())

    def __sub__(self, other):
        if isinstance(other, Time):
            return Duration(0, self.to_nsec() - other.to_nsec())
        return Time(0, self.to_nsec() - other.to_nsec())

    def __repr__(self):
        return "rospy.Time[%d]" % self.to_nsec()


def init_node(name, *args, **kwargs):
    pass


def get_time():
    return _channel.match_time()


def get_rostime():
    return Time.now()


def sleep(duration):
    seconds = duration.to_sec() if isinstance(duration, Duration) else float(duration)
    if seconds > 0:
        _channel.sleep_match(seconds)


class Rate:
    """rospy.Rate: sleep() keeps a period from the previous wake-up."""

    def __init__(self, hz):
        self._period = 1.0 / float(hz)
        self._last = get_time()

    def sleep(self):
        now = get_time()
        if self._last > now:
            self._last = now
        sleep(self._period - (now - self._last))
        self._last += self._period
        if now - self._last > 2 * self._period:
            self._last = now

    def remaining(self):
        return Duration.from_sec(max(0.0, self._last + self._period - get_time()))


def is_shutdown():
    return _channel.shutdown


def signal_shutdown(reason=""):
    _channel.shutdown = True


def on_shutdown(hook):
    pass


def _log(level, stream, message, *args):
    text = message % args if args else str(message)
    print("[%s] [%.3f]: %s" % (level, _channel.last_t, text), file=stream)


def logdebug(message, *args):
    pass


def loginfo(message, *args):
    _log("INFO", sys.stdout, message, *args)


def logwarn(message, *args):
    _log("WARN", sys.stderr, message, *args)


def logerr(message, *args):
    _log("ERROR", sys.stderr, message, *args)


logfatal = logerr
