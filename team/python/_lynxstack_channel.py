"""The channel between a team script and lynxstack (docs/TEAM_SCRIPTS.md).

One request at a time: a line of JSON out, {"op": ..., ...}, and its reply
line back, {"ok": true|false, "t": match time, ...}. The script only runs
between a reply and its next request, which is what makes lockstep matches
repeatable. When lynxstack ends the match it closes the channel: the next
request raises MatchOver, a SystemExit, and the script ends with status 0.
"""

import json
import math
import os
import select
import socket
import time as _time

CLOCK = os.environ.get("LYNXSTACK_CLOCK", "lockstep")
LOCKSTEP = CLOCK == "lockstep"
# time.time() in lockstep: match time after this epoch (2020-12-01 00:00 UTC),
# the same in every match.
EPOCH_S = 1606780800.0

_real_sleep = _time.sleep
_sock = None
_reader = None
shutdown = False  # the match is over, stop() was called or a node shut down
last_t = 0.0  # the match time of the last reply
# --compat 2020: ragged arrays made object arrays so far, carried by the
# next request once it changes (no request of its own: the count may grow
# on a thread or in a loop).
ragged_arrays = 0
_ragged_sent = 0


class MatchOver(SystemExit):
    """The match ended: lynxstack closed the channel."""

    def __init__(self):
        super().__init__(0)


def connect(color):
    """The launcher's first request, before the script runs."""
    global _sock, _reader
    path = os.environ.get("LYNXSTACK_SOCKET")
    if path:  # --red external: a script started by hand
        _sock = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        _sock.connect(path)
    else:
        _sock = socket.socket(fileno=int(os.environ["LYNXSTACK_CHANNEL_FD"]))
    _reader = _sock.makefile("rb")
    return request("hello", color=color)


def request(op, **fields):
    global last_t, shutdown, _ragged_sent
    if _sock is None:
        raise RuntimeError("lynxstack: not connected (run the script with lynxstack match)")
    message = dict(op=op, **fields)
    count = ragged_arrays
    if count != _ragged_sent:
        message["ragged_arrays"] = count
    line = b""
    try:
        _sock.sendall((json.dumps(message, allow_nan=False) + "\n").encode())
        _ragged_sent = count
        line = _reader.readline()
    except OSError:
        pass
    if not line:
        shutdown = True
        raise MatchOver()
    reply = json.loads(line)
    last_t = reply.get("t", last_t)
    if not reply.get("ok", False):
        raise RuntimeError("lynxstack: " + reply.get("error", "request refused"))
    return reply


def vector(what, values):
    """Six floats, None where one is not finite (the command guard holds it)."""
    try:
        q = [float(v) for v in values]
    except (TypeError, ValueError) as e:
        raise TypeError("%s: expected 6 numbers (%s)" % (what, e)) from None
    if len(q) != 6:
        raise ValueError("%s: expected 6 values, got %d" % (what, len(q)))
    return [v if math.isfinite(v) else None for v in q]


def match_time():
    return request("time")["t"]


def _checked(seconds):
    seconds = float(seconds)
    if math.isnan(seconds):
        raise ValueError("Invalid value NaN (not a number)")
    if seconds < 0:
        raise ValueError("sleep length must be non-negative")
    return min(seconds, 1e6)


def sleep_match(seconds):
    """rospy.sleep: in match time on both clocks (rospy on Gazebo's sim time)."""
    request("sleep", s=_checked(seconds))


def sleep(seconds):
    """time.sleep: match time in lockstep, the wall's in realtime."""
    global shutdown
    seconds = _checked(seconds)
    if LOCKSTEP:
        request("sleep", s=seconds)
    elif _sock is None:
        _real_sleep(seconds)
    else:
        # The wall's time, but woken when lynxstack closes the channel (it
        # sends nothing unasked, so readable means the match is over).
        if select.select([_sock], [], [], seconds)[0]:
            shutdown = True
            raise MatchOver()


def patch_time():
    """Lockstep: the script's clock is the match's. Realtime: the wall's,
    with a sleep that ends when the match does."""
    _time.sleep = sleep
    if LOCKSTEP:
        _time.time = lambda: EPOCH_S + match_time()
        _time.monotonic = match_time


def flush_counts():
    """The launcher, as the script ends: a count not yet sent goes now."""
    if ragged_arrays != _ragged_sent and not shutdown:
        try:
            request("time")
        except BaseException:  # the match may be over already
            pass


def report_error(text):
    try:
        request("error", text=text[:500])
    except BaseException:  # the match may be over already
        pass
