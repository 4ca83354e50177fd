"""Matches, series of matches and batches of trials."""
import csv as _csv
import os as _os
import tempfile as _tempfile

from . import _lynxstack


def match(red="optimal", blue=None, seed=1, duration=60.0, sensing="camera", fault=None,
          replay=None, clock=None, python=None, script_timeout=5.0, compat=None,
          script_log_mb=10.0, script_memory_mb=4096.0):
    """One simulated match, as `lynxstack match ... --json`: the same dict for
    the same arguments (the same seed, the same match, bit for bit).

    red, blue: the teams' policies: "optimal", "seed",
        "none", "sweeper", "rammer", "parker", "swinger", "hoverer",
        "script:PATH" (a team's Python script, docs/TEAM_SCRIPTS.md)
        or "external"; blue defaults to "seed" (or to the fault's policy
        for fault="sweeper" / "rammer", which take blue's place).
    seed: the world's seed (blocks and sensing).
    duration: the match's length, s of match time, in [0.02, 3600].
    sensing: "camera" (30 Hz, 50 ms latency, 1 mm and 1 degree noise, 2 %
        dropouts) or "exact" (the course's exact poses at 50 Hz).
    fault: None, "dropouts", "latency", "noise", "rate-step", "knock",
        "sweeper" or "rammer" (docs/HARDENING.md).
    replay: a path to write the replay to (JSON Lines, docs/REPLAY_FORMAT.md).
    clock: a script team's clock, "realtime" (the default) or "lockstep".
    python: the interpreter a script team runs on (None: Debian's
        /usr/bin/python3, else the first python3 on PATH); script_timeout: the wall
        time (s) a script may keep the match waiting for its next request.
    compat: None, or "2020": a script team's own modules read as Python 2.7
        and numpy as 1.13 behaved, as the course's 2020 code ran
        (docs/TEAM_SCRIPTS.md, "--compat 2020").
    script_log_mb, script_memory_mb: a script's caps (MB, 0 for none): of
        its output kept in its log (the rest dropped and counted), and of its
        address space, with every process it starts.

    Returns {"seed", "duration_s", "sensing", "fault", "red": {...},
    "blue": {...}, "winner", "tiebreak", "wall_time_s", "clock"}: each team's
    policy, score, blocks and statistics (docs/PYTHON.md)."""
    return _lynxstack.match(red, blue, int(seed), float(duration), sensing,
                            "none" if fault is None else fault,
                            "" if replay is None else _os.fspath(replay), clock, python or "",
                            compat or "", float(script_timeout), float(script_log_mb),
                            float(script_memory_mb))


def bench_match(red="optimal", blue="seed", first=1, last=50, duration=60.0, sensing="camera",
                blocks="all", per_match=True, vs_idle=False, tracker_solve_every=3, clock=None,
                python=None, script_timeout=5.0, compat=None, script_log_mb=10.0,
                script_memory_mb=4096.0):
    """Matches over the seeds first..last (inclusive), as `lynxstack bench
    match ... --json [--per-match]`: the same dict, each quantity over the
    matches with its spread ({"mean", "std", "min", "median", "max"}), every
    failure mode counted, and each match's row when per_match.

    red, blue, duration (s), sensing, clock, python, script_timeout (s),
    compat, script_log_mb and script_memory_mb as for match(); blocks:
    which blocks red may take, "all", "static" or "dynamic" (the seed
    report's tests 1 and 2); vs_idle: also play each
    seed with both arms idle right after it, for the wall time the
    controllers cost beside the physics; tracker_solve_every: the optimal
    policies' turntable trackers re-solve on every N-th update."""
    return _lynxstack.bench_match(red, blue, int(first), int(last), float(duration), sensing,
                                  blocks, bool(per_match), bool(vs_idle), int(tracker_solve_every),
                                  clock, python or "", compat or "", float(script_timeout),
                                  float(script_log_mb), float(script_memory_mb))


def trials(test="match", trials=50, seed=1, policy="optimal", opponent=None, sensing=None,
           fault="none", jobs=None, time_limit=300.0, out=None, shard=None, clock="lockstep",
           python=None, script_timeout=5.0, compat=None, script_log_mb=10.0,
           script_memory_mb=4096.0):
    """A batch of seeded trials, as `lynxstack trials ... --out DIR --json`:
    each trial in a worker process (`jobs` at once, default one per core),
    trial i on seed `seed` + i; progress on stderr.

    test: "static", "dynamic", "untimed", "match" (the seed report's four)
        or "intercept" (the interception sweep); trials: how many.
    policy, opponent: red's and blue's policies (opponent None: the test's
        default); sensing None: the test's default; fault as for match();
        time_limit: the wall time (s) a trial may take before it is killed
        and recorded as timed out; shard "K/N": only the K-th of N slices;
        clock, python, script_timeout (s), compat, script_log_mb and
        script_memory_mb as for match() (the clock
        lockstep by default). docs/TRIALS.md says more.
    out: the directory for trials.csv, summary.json and settings.json (a
        temporary one, removed after, by default).

    Returns the command's summary (the dict --json prints) with
      "rows": a dict per trial, trials.csv's columns (numbers as numbers,
              empty fields as None),
      "frame": the rows as a pandas DataFrame (when pandas is installed).
    Ctrl-C stops the batch: its workers are killed, KeyboardInterrupt is
    raised, and `out` keeps nothing of it but what was written before."""

    def run(directory):
        summary = _lynxstack.trials(test, int(trials), int(seed), policy,
                                    "" if opponent is None else opponent,
                                    "" if sensing is None else sensing, fault,
                                    0 if jobs is None else int(jobs), float(time_limit), directory,
                                    "" if shard is None else shard, clock, python or "",
                                    compat or "", float(script_timeout),
                                    float(script_log_mb), float(script_memory_mb))
        with open(_os.path.join(directory, "trials.csv"), newline="") as f:
            summary["rows"] = [{k: _csv_value(v) for k, v in row.items()}
                               for row in _csv.DictReader(f)]
        return summary

    return _with_frame(_run_in(out, run))


def _csv_value(text):
    """A trials.csv field as Python reads it: int, float, None if empty,
    else the text."""
    if text == "":
        return None
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


def tournament(entrants, seeds=(1, 1), out=None, jobs=None, sensing="camera", duration=60.0,
               replays=False, shard=None, time_limit=600.0, python=None, compat=None,
               script_timeout=5.0, script_log_mb=10.0, script_memory_mb=4096.0):
    """A round robin, as `lynxstack tournament ENTRANT... --seeds FIRST-LAST
    --out DIR --json`: every pairing of the entrants plays every seed in both
    colours, each game a lockstep match in a worker process (`jobs` at once,
    default one per core); progress on stderr. docs/TOURNAMENT.md says more.

    entrants: built-in policies ("optimal", "seed", "none", "sweeper", ...),
        team folders (holding final.py), script files or "script:PATH".
    seeds: (first, last), inclusive, or one seed.
    out: the tournament's directory (games.csv, standings.json, index.html;
        a temporary one, removed after, by default; replays need one). Given
        an existing one of the same tournament, it goes on where it stopped.
    sensing, duration (s): each game's; replays: each game's replay and
        replay page in out/replays; shard "K/N": only the games g with
        g % N == K - 1; time_limit: the wall time (s) a game may take.
    python, compat, script_timeout, script_log_mb, script_memory_mb: for the
        script entrants, as for match().

    Returns the command's standings ({"entrants", "games", "rating",
    "standings": [{"entrant", "played", "wins", "draws", "losses",
    "points_for", "points_against", "mean_margin", "rating", "rating_std"},
    ...]}, best first) with
      "rows": a dict per game, games.csv's columns (numbers as numbers; the
              names, status, winner, tiebreak and script exits as text),
      "frame": the games as a pandas DataFrame (when pandas is installed).
    Ctrl-C stops it: its workers are killed, KeyboardInterrupt is raised,
    and `out` keeps the games played."""
    first, last = (seeds, seeds) if isinstance(seeds, int) else seeds
    if replays and out is None:
        raise ValueError("tournament: replays=True needs out=DIR (a temporary one is removed)")
    text_columns = {"red", "blue", "status", "winner", "tiebreak", "red_script_exit",
                    "blue_script_exit"}

    def value(column, text):
        return text if column in text_columns else _csv_value(text)

    def run(directory):
        result = _lynxstack.tournament([str(e) for e in entrants], int(first), int(last),
                                       directory, sensing, float(duration),
                                       0 if jobs is None else int(jobs),
                                       "" if shard is None else shard, bool(replays),
                                       float(time_limit), python or "", compat or "",
                                       float(script_timeout), float(script_log_mb),
                                       float(script_memory_mb))
        with open(_os.path.join(directory, "games.csv"), newline="") as f:
            result["rows"] = sorted(({k: value(k, v) for k, v in row.items()}
                                     for row in _csv.DictReader(f)), key=lambda r: r["game"])
        return result

    return _with_frame(_run_in(out, run))


def _run_in(out, run):
    """run(directory) in `out`, or in a temporary directory removed after."""
    if out is None:
        with _tempfile.TemporaryDirectory() as d:
            return run(d)
    return run(_os.fspath(out))


def _with_frame(result):
    """result with "frame": its rows as a pandas DataFrame, when pandas is there."""
    try:
        import pandas
    except ImportError:
        return result
    result["frame"] = pandas.DataFrame(result["rows"])
    return result
