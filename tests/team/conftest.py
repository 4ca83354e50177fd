"""Runs lynxstack matches with team scripts written by the tests.

LYNXSTACK_BIN is the lynxstack binary (ctest sets it); the scripts run on
Debian's /usr/bin/python3 (numpy from python3-numpy).
"""

import json
import os
import shutil
import subprocess
import textwrap

import pytest

BIN = os.environ.get("LYNXSTACK_BIN", "lynxstack")
SOURCE = os.environ.get(
    "LYNXSTACK_SOURCE", os.path.dirname(os.path.dirname(os.path.dirname(__file__))))
PYTHON = "/usr/bin/python3"
EXAMPLE = os.path.join(SOURCE, "examples", "team_final", "final.py")


class Match:
    def __init__(self, proc, folder, result):
        self.proc = proc
        self.folder = folder
        self.result = result

    def team(self, colour):
        return self.result[colour]

    def log(self, colour="red"):
        with open(self.team(colour)["script"]["log"]) as f:
            return f.read()

    def measured(self, name="measured.json"):
        """What a test script wrote with record()."""
        with open(os.path.join(self.folder, name)) as f:
            return json.load(f)


# Every test script may call record(obj) to leave what it measured for the test.
PRELUDE = """\
import json as _json
def record(obj, name="measured.json"):
    with open(name, "w") as _f:
        _json.dump(obj, _f)
"""


@pytest.fixture
def example(tmp_path):
    """A copy of examples/team_final, as a team's submission folder."""
    folder = tmp_path / "submission"
    folder.mkdir()
    shutil.copy(EXAMPLE, folder / "final.py")
    return str(folder / "final.py")


@pytest.fixture
def write_script(tmp_path):
    def write(text, name="final.py", folder=None):
        folder = tmp_path if folder is None else folder
        os.makedirs(folder, exist_ok=True)
        path = os.path.join(folder, name)
        with open(path, "w") as f:
            f.write(PRELUDE + textwrap.dedent(text))
        return path
    return write


def run(args, cwd, timeout=300):
    return subprocess.run([BIN] + args, cwd=cwd, capture_output=True, text=True,
                          timeout=timeout)


@pytest.fixture
def match(tmp_path):
    """match(red=..., blue=..., *extra): plays `lynxstack match --json` in
    tmp_path; a script is given by its path."""
    def play(red="none", blue="none", duration=3, clock="lockstep", extra=(), check=True,
             python=PYTHON):
        def name(p):
            return p if p in ("optimal", "seed", "none", "sweeper", "rammer") else "script:" + p
        args = ["match", "--red", name(red), "--blue", name(blue), "--duration", str(duration),
                "--clock", clock, "--python", python, "--json",
                "--replay", str(tmp_path / "replay.jsonl")] + list(extra)
        proc = run(args, tmp_path)
        if check:
            assert proc.returncode == 0, proc.stderr
        result = json.loads(proc.stdout) if proc.returncode == 0 else None
        return Match(proc, str(tmp_path), result)
    return play
