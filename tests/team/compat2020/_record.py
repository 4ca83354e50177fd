# What a fixture saw, for test_compat.py: valid Python 2.7 and 3.11 alike.
import contextlib
import io
import json


def record(obj):
    with open("measured.json", "w") as f:
        json.dump(obj, f, default=repr)


@contextlib.contextmanager
def captured():
    out = io.StringIO()
    with contextlib.redirect_stdout(out):
        yield out
