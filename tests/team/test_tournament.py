"""lynxstack tournament: a round robin of built-in policies and script
folders, stopped by Ctrl-C and gone on with to the same standings as a run
that was not stopped; its page in headless Chromium, linked to the games'
replay pages; shards merged as one run; bad input refused."""

import csv
import json
import os
import re
import shutil
import signal
import subprocess
import time

import pytest

from conftest import BIN, SOURCE

# Shortened games: the tournament's machinery, not the policies, is tested.
DURATION = "10"


@pytest.fixture
def teams(tmp_path):
    """Two script folders, as teams hand them in: the example, and the
    example written in 2020's Python 2.7 (with --compat 2020)."""
    folders = []
    for name in ("team_final", "team_2020"):
        folder = tmp_path / name
        shutil.copytree(os.path.join(SOURCE, "examples", name), folder)
        folders.append(str(folder))
    return folders


def tournament(entrants, out, *extra):
    return [BIN, "tournament", *entrants, "--seeds", "1-2", "--out", str(out), "--jobs", "2",
            "--duration", DURATION, "--compat", "2020", *extra]


def games_in(out):
    path = os.path.join(out, "games.csv")
    if not os.path.exists(path):
        return []
    with open(path, newline="") as f:
        return [r for r in csv.DictReader(f)]


def without_wall_time(rows):
    """A game's row but what depends on the wall clock: its time, and how a
    script still running at the end ended (within 2 s, or SIGTERM)."""
    wall = {"wall_time_s", "red_script_exit", "blue_script_exit"}
    return sorted(({k: v for k, v in r.items() if k not in wall} for r in rows),
                  key=lambda r: int(r["game"]))


def browser(tmp_path, url):
    return subprocess.run(
        ["timeout", "120", "chromium", "--headless=new", "--no-sandbox", "--disable-gpu-sandbox",
         "--use-angle=swiftshader", "--enable-unsafe-swiftshader", "--no-first-run",
         "--disable-extensions", "--user-data-dir=" + str(tmp_path / "profile"),
         "--host-resolver-rules=MAP * ~NOTFOUND", "--dump-dom", url],
        capture_output=True, text=True, check=True).stdout


def test_a_stopped_tournament_goes_on_to_the_same_standings(teams, tmp_path):
    entrants = ["optimal", "seed"] + teams
    whole = tmp_path / "whole"
    done = subprocess.run(tournament(entrants, whole, "--json", "--replays"),
                          capture_output=True, text=True, timeout=900)
    assert done.returncode == 0, done.stderr
    standings = json.loads(done.stdout)
    assert standings["games"] == 24, "6 pairings, 2 seeds, both colours"
    assert sorted(standings["entrants"]) == sorted(["optimal", "seed", "team_final", "team_2020"])
    for s in standings["standings"]:
        assert s["played"] == 12 and s["wins"] + s["draws"] + s["losses"] == 12
    rows = games_in(whole)
    assert all(r["status"] == "ok" for r in rows)
    # The scripts played to the end: none raised (exit 1); one still running
    # when its game ended exited 0 (or, on a loaded machine, was sent SIGTERM).
    exits = {r[c + "_script_exit"] for r in rows for c in ("red", "blue")}
    assert exits <= {"", "exit 0", "signal SIGTERM"} and "exit 0" in exits, exits

    # Ctrl-C as a terminal sends it: to the whole process group, the
    # workers and the scripts' supervisors too.
    stopped = tmp_path / "stopped"
    p = subprocess.Popen(tournament(entrants, stopped, "--json", "--replays"),
                         stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                         start_new_session=True)
    while len(games_in(stopped)) < 6 and p.poll() is None:
        time.sleep(0.1)
    os.killpg(p.pid, signal.SIGINT)
    out, err = p.communicate(timeout=120)
    assert p.returncode == 130, err
    assert "stopped (Ctrl-C)" in err and "run the same command to go on" in err
    partial = games_in(stopped)
    assert 6 <= len(partial) < 24
    assert all(r["status"] == "ok" for r in partial), "no game cut short and recorded"
    # A kill mid-write leaves a row cut short: it is dropped and played again.
    with open(stopped / "games.csv", "a") as f:
        f.write("999,1,optimal,se")
    again = subprocess.run(tournament(entrants, stopped, "--json", "--replays"),
                           capture_output=True, text=True, timeout=900)
    assert again.returncode == 0, again.stderr
    assert json.loads(again.stdout) == standings
    assert without_wall_time(games_in(stopped)) == without_wall_time(rows)

    # The page: the standings and every game, each linked to its replay page.
    page = browser(tmp_path, "file://%s/index.html" % whole)
    assert page.count('class="standing"') == 4 and page.count('class="game"') == 24
    links = re.findall(r'href="(replays/game-\d{4}\.html)"', page)
    assert len(links) == 24
    replay = browser(tmp_path, "file://%s/%s" % (whole, links[5]))
    assert 'data-ready="1"' in replay, "the linked replay page loaded"


def test_shards_merge_to_the_whole_and_another_tournament_s_dir_is_refused(tmp_path):
    def run(out, *extra):
        return subprocess.run([BIN, "tournament", "optimal", "none", "rammer", "--seeds", "3",
                               "--out", str(out), "--duration", "4", "--jobs", "2", "--json",
                               *extra], capture_output=True, text=True, timeout=300)
    whole = run(tmp_path / "whole")
    assert whole.returncode == 0, whole.stderr
    for k in (1, 2):
        assert run(tmp_path / ("shard%d" % k), "--shard", "%d/2" % k).returncode == 0
    merged = subprocess.run([BIN, "tournament", "merge", str(tmp_path / "shard1"),
                             str(tmp_path / "shard2"), "--out", str(tmp_path / "merged"),
                             "--json"], capture_output=True, text=True)
    assert merged.returncode == 0, merged.stderr
    assert json.loads(merged.stdout) == json.loads(whole.stdout)
    assert without_wall_time(games_in(tmp_path / "merged")) == \
        without_wall_time(games_in(tmp_path / "whole"))
    alone = subprocess.run([BIN, "tournament", "merge", str(tmp_path / "shard1"), "--out",
                            str(tmp_path / "m1")], capture_output=True, text=True)
    assert alone.returncode == 2 and "shard 2/2 is missing" in alone.stderr
    twice = subprocess.run([BIN, "tournament", "merge", str(tmp_path / "shard1"),
                            str(tmp_path / "shard1"), "--out", str(tmp_path / "m2")],
                           capture_output=True, text=True)
    assert twice.returncode == 2 and "comes twice" in twice.stderr
    for different in (["optimal", "seed"], ["optimal", "none", "rammer", "--sensing", "exact"]):
        other = subprocess.run([BIN, "tournament", *different, "--seeds", "3", "--duration", "4",
                                "--out", str(tmp_path / "whole")], capture_output=True, text=True)
        assert other.returncode == 2 and "holds another tournament" in other.stderr


@pytest.mark.parametrize("args,message", [
    (["optimal"], "at least two ENTRANTs"),
    (["optimal", "bogus"], "ENTRANT 'bogus': not a built-in policy"),
    (["optimal", "optimal"], "two entrants named 'optimal'"),
    (["optimal", "seed", "--seeds", "5-2"], "--seeds"),
])
def test_bad_input_is_one_line_and_exit_2(tmp_path, args, message):
    r = subprocess.run([BIN, "tournament", *args, "--out", str(tmp_path / "t")],
                       capture_output=True, text=True)
    assert r.returncode == 2 and message in r.stderr, r.stderr
    assert len(r.stderr.strip().splitlines()) == 1
