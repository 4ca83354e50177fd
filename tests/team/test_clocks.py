"""Both clocks: the course-style example scores on each, against every
built-in policy and against itself; lockstep is repeatable byte for byte."""

import filecmp
import shutil

import pytest

from conftest import EXAMPLE


@pytest.fixture
def example(tmp_path):
    """A copy of examples/team_final, as a team's submission folder."""
    folder = tmp_path / "submission"
    folder.mkdir()
    shutil.copy(EXAMPLE, folder / "final.py")
    return str(folder / "final.py")


def test_the_example_stacks_its_statics_in_lockstep(example, match):
    m = match(red=example, duration=60)
    red = m.team("red")
    assert red["score"] >= 12, "at least three statics stacked"
    assert red["script"]["exit"] == "exit 0" and red["script"]["failure"] == ""
    assert red["script"]["error"] == "" and red["script"]["malformed"] == 0
    assert red["commands_held"] == {"non_finite": 0, "out_of_limit": 0}
    assert "stacked: 3 high" in m.log()


def test_the_example_scores_in_real_time(example, match):
    # Its first block is placed about 10 s into the match.
    m = match(red=example, duration=13, clock="realtime")
    assert m.team("red")["score"] >= 2
    assert m.result["wall_time_s"] >= 13.0, "match time at the wall clock's pace"
    assert "stacked: 1 high" in m.log()


@pytest.mark.parametrize("opponent", ["optimal", "seed", "sweeper", "rammer", "script"])
def test_the_example_plays_every_opponent(example, match, opponent):
    blue = example if opponent == "script" else opponent
    m = match(red=example, blue=blue, duration=12)
    red = m.team("red")["script"]
    assert red["exit"] == "exit 0" and red["failure"] == "" and red["commands"] > 0
    if opponent == "script":
        assert m.team("blue")["script"]["commands"] > 0
        assert m.team("blue")["score"] >= 2 and m.team("red")["score"] >= 2
    if opponent in ("seed", "none"):
        assert m.team("red")["score"] >= 2


def test_lockstep_is_repeatable_byte_for_byte(example, match, tmp_path):
    first = match(red=example, blue="seed", duration=15)
    shutil.copy(tmp_path / "replay.jsonl", tmp_path / "first.jsonl")
    shutil.copy(first.team("red")["script"]["log"], tmp_path / "first.log")
    second = match(red=example, blue="seed", duration=15)
    assert filecmp.cmp(tmp_path / "replay.jsonl", tmp_path / "first.jsonl", shallow=False)
    assert filecmp.cmp(second.team("red")["script"]["log"], tmp_path / "first.log",
                       shallow=False)
    first.result.pop("wall_time_s")
    second.result.pop("wall_time_s")
    assert first.result == second.result
