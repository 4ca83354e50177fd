"""--compat 2020: each fixture in compat2020/ (one per thing the option
emulates) plays a short lockstep match as a script team, with the option
and without. With it, what it records is what Python 2.7 and numpy 1.13
gave, written down from their documentation (the Python 2.7 language
reference and library, numpy 1.13's release notes for what 1.24 removed);
without it, it behaves as Python 3.11 and numpy 1.24 do: the values they
give, or the error they raise, with the hint that names --compat 2020.
A course-style Python 2 submission (examples/team_2020) plays to the end.
"""

import json
import os
import shutil

import pytest

from conftest import SOURCE

FIXTURES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "compat2020")
HINT = "(this looks like Python 2 code, as the course's was in 2020: --compat 2020 runs it)"

# fixture: (what Python 2.7 and numpy 1.13 gave, what Python 3.11 and numpy
# 1.24 give: a value, or the start of the error the script raises)
CASES = {
    "print_statement.py": ("a 1\nb c\n('d', 2)\n\ne 3.5\n", "SyntaxError: Missing parentheses"),
    "except_comma.py": ("bad", "SyntaxError"),
    "backticks.py": ("[1, 'a']", "SyntaxError"),
    "not_equal.py": ([True, False], "SyntaxError"),
    "exec_statement.py": ([42, 5], "SyntaxError: Missing parentheses in call to 'exec'"),
    "literals.py": ([511, 255, 10, 2 ** 64], "SyntaxError"),
    "unicode_raw.py": (["a\\b", "caf\u00e9"], "SyntaxError"),
    "tabs.py": ([1, 2], "TabError"),
    "tabs_in_strings.py": (["a\n\tb", "c\td"], "TabError"),
    "line_numbers.py": ([3, 6], "SyntaxError"),
    "relative/final.py": ([42, 42], "ModuleNotFoundError: No module named 'helper'"),
    "added_path/final.py": ("7!", "SyntaxError: Missing parentheses in call to 'print'"),
    "division.py": (
        dict(ints=[3, -4, 0], floats=[3.5, 3.5], numpy_scalar=3.0, numpy_scalars=3.0,
             numpy_array=[3, -4], numpy_float=[3.5], in_place=[4, 4], k=4, lst=[10, 6],
             float_in_place=[0.5, 1.5], old=["div", "rdiv"], future=3.5,
             types=["int", "int64", "int64", "float"]),
        dict(ints=[3.5, -3.5, 0.5], floats=[3.5, 3.5], numpy_scalar=3.5, numpy_scalars=3.5,
             numpy_array=[3.5, -3.5], numpy_float=[3.5], in_place="TypeError", k=4.5,
             lst=[10, 20 / 3], float_in_place=[0.5, 1.5], old="TypeError", future=3.5,
             types=["float", "float64", "float64", "float"])),
    "round_py2.py": ([3.0, -3.0, 1.0, 2.0, -1.0, 2.67, 1230.0, 7.0, "float", 4.0],
                     [2, -2, 0, 2, 0, 2.67, 1220.0, 7, "int", 4.0]),
    "lists.py": (
        dict(types=["list"] * 7,
             values=[[2, 4], [1, 2], [[1, "a"], [2, "b"]], [0, 1, 2], ["a"], [1], [["a", 1]]]),
        ["map", "filter", "zip", "range", "dict_keys", "dict_values", "dict_items"]),
    "py2_names.py": (
        dict(has_key=True, iteritems=[["a", 1], ["b", 2]], itervalues=[1, 2], xrange=[0, 1],
             unicode="x", basestring=True, long=3, cmp=[-1, 0, 1], unichr="\u00e9", reduce=6,
             raw_input="EOFError"),
        "AttributeError: 'dict' object has no attribute 'has_key'"),
    "renamed_modules.py": (dict(queue=5, pickle=[1, 2], stringio="hi"),
                           "ModuleNotFoundError: No module named 'Queue'"),
    "numpy_names.py": (dict(aliases=[True] * 6, long=7, unicode="u", asscalar=2.5, dtype="i"),
                       "AttributeError: module 'numpy' has no attribute 'int'"),
    "ragged.py": (dict(dtype="object", shape=[3], first=[1.0], s=["object", 2],
                       rectangular="int64", typed="ValueError"),
                  "ValueError: setting an array element with a sequence"),
}
# Those that need the hint: every Python 2 error but the implicit relative
# import's (its ModuleNotFoundError is any missing module's).
NO_HINT = {"relative/final.py"}


@pytest.fixture
def fixtures(tmp_path):
    folder = tmp_path / "compat2020"
    shutil.copytree(FIXTURES, folder)
    for sub in ("relative", "added_path"):
        shutil.copy(folder / "_record.py", folder / sub)
    return folder


def play(match, fixtures, name, compat):
    extra = ["--compat", "2020"] if compat else []
    m = match(red=str(fixtures / name), duration=0.2, extra=extra)
    script = m.team("red")["script"]
    measured = os.path.join(os.path.dirname(str(fixtures / name)), "measured.json")
    value = None
    if os.path.exists(measured):
        with open(measured) as f:
            value = json.load(f)
    return script, value, m


@pytest.mark.parametrize("name", sorted(CASES))
def test_with_compat_2020_it_runs_as_python_2_did(match, fixtures, name):
    script, value, m = play(match, fixtures, name, compat=True)
    assert script["error"] == "" and script["exit"] == "exit 0", m.log()
    assert script["compat"] == "2020"
    assert value == CASES[name][0]


@pytest.mark.parametrize("name", sorted(CASES))
def test_without_it_python_3_runs_it(match, fixtures, name):
    script, value, m = play(match, fixtures, name, compat=False)
    assert script["compat"] is None and script["ragged_arrays"] == 0
    python3 = CASES[name][1]
    if isinstance(python3, str) and python3.split(":")[0].endswith("Error"):
        assert value is None and script["exit"] == "exit 1"
        assert script["error"].startswith(python3), script["error"]
        assert script["error"].endswith(HINT) != (name in NO_HINT), script["error"]
    elif name == "lists.py":
        assert value["types"] == python3
    else:
        assert script["error"] == "", m.log()
        assert value == python3


def test_each_ragged_array_is_counted_and_the_first_logged(match, fixtures):
    script, _, m = play(match, fixtures, "ragged.py", compat=True)
    assert script["ragged_arrays"] == 2, "np.array's and np.asarray's, not the typed one's"
    lines = [line for line in m.log().splitlines() if "ragged" in line]
    assert len(lines) == 1 and "ragged.py:5: np.array of a ragged sequence" in lines[0], lines


def test_a_module_that_is_not_python_2_either_fails_at_its_line(match, write_script):
    script = write_script("x = 1\ndef f(:\n    pass\n")
    m = match(red=script, duration=0.2, extra=["--compat", "2020"])
    r = m.team("red")["script"]
    assert r["exit"] == "exit 1" and r["error"] == "SyntaxError: invalid syntax (as Python 2.7)"
    assert 'final.py", line 6' in m.log(), "the prelude's 4 lines, then the file's second"


def test_no_hint_for_what_python_2_would_not_run_either(match, write_script):
    script = write_script("def f(:\n    pass\n")
    r = match(red=script, duration=0.2).team("red")["script"]
    assert r["error"].startswith("SyntaxError") and HINT not in r["error"]


@pytest.mark.parametrize("clock", ["lockstep", "realtime"])
def test_a_course_style_python_2_submission_plays_to_the_end(match, tmp_path, clock):
    folder = tmp_path / "team_2020"
    shutil.copytree(os.path.join(SOURCE, "examples", "team_2020"), folder)
    # Its first block is placed about 10 s into the match, its fourth at 37 s.
    duration = 60 if clock == "lockstep" else 13
    m = match(red=str(folder / "final.py"), duration=duration, clock=clock,
              extra=["--compat", "2020"])
    red = m.team("red")
    assert red["script"]["exit"] == "exit 0" and red["script"]["error"] == "", m.log()
    assert red["script"]["failure"] == ""
    assert "cube_static6 first" in m.log(), "len(names) / 2 indexed as an int"
    stacked = 4 if clock == "lockstep" else 1
    assert "stacked: %d high" % stacked in m.log()
    assert red["score"] >= (12 if clock == "lockstep" else 2)
    plain = match(red=str(folder / "final.py"), duration=1, clock=clock).team("red")["script"]
    assert plain["exit"] == "exit 1" and plain["error"].endswith(HINT)
