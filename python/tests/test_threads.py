"""Calls from several Python threads at once: matches, series, trials,
calibrations and Simulators in a thread pool all finish, each with the
result it gives alone (the solvers are not thread-safe: the package runs
their calls one at a time, and a call waits with the GIL released)."""
import concurrent.futures
import os
import threading

import pytest

import lynxstack

SOURCE = os.path.join(os.path.dirname(__file__), "..", "..")
LOG = os.path.join(SOURCE, "notebooks_data", "calibration", "sim_seed1_camera_10s.csv")

# Measured times differ from run to run; everything else is deterministic.
TIMING_KEYS = {"wall_time_s", "planner_ms", "controller_s", "idle_wall_time_s",
               "wall_time_over_idle", "solve_time_s"}


def without_timings(d):
    if isinstance(d, dict):
        return {k: without_timings(v) for k, v in d.items()
                if k not in TIMING_KEYS and not k.endswith("_ms")}
    if isinstance(d, list):
        return [without_timings(v) for v in d]
    return d


def stepped_to_the_end(seed):
    """Two built-in policies in a Simulator, stepped to the end: match()'s
    match for the same settings."""
    sim = lynxstack.Simulator(seed=seed, red="optimal", blue="seed", duration=6,
                              sensing="camera", record_replay=False)
    while not sim.over:
        sim.step()
    return sim.result()


def trial_rows(seed, out):
    t = lynxstack.trials(test="static", trials=2, seed=seed, jobs=1, out=out)
    t.pop("frame", None)
    return t


CALLS = {
    "match 1": lambda tmp: lynxstack.match(seed=1, duration=6),
    "match 2": lambda tmp: lynxstack.match(seed=2, duration=6, sensing="exact"),
    "match 3 vs itself": lambda tmp: lynxstack.match(seed=3, duration=6, blue="optimal"),
    "bench 4-5": lambda tmp: lynxstack.bench_match(first=4, last=5, duration=4),
    "simulator 6": lambda tmp: stepped_to_the_end(6),
    "simulator 7": lambda tmp: stepped_to_the_end(7),
    "trials 8": lambda tmp: trial_rows(8, os.path.join(tmp, "trials8")),
    "calibrate": lambda tmp: lynxstack.calibrate(LOG),
}


def test_calls_from_a_thread_pool_finish_with_their_results_alone(tmp_path):
    alone = {name: without_timings(call(str(tmp_path / "alone")))
             for name, call in CALLS.items()}
    # The same calls, each twice, from eight threads at once.
    names = list(CALLS) * 2
    threads_seen = set()

    def run(k, name):
        threads_seen.add(threading.get_ident())
        return name, without_timings(CALLS[name](str(tmp_path / f"pool{k}")))

    with concurrent.futures.ThreadPoolExecutor(max_workers=8) as pool:
        results = list(pool.map(run, range(len(names)), names))
    assert len(threads_seen) > 1
    for name, result in results:
        assert result == alone[name], name


def test_simulators_stepped_in_turn_from_two_threads_match_their_matches():
    # Two Simulators alive at once, their ticks interleaved by two threads:
    # each plays match()'s match.
    expected = {s: without_timings(lynxstack.match(seed=s, duration=6)) for s in (11, 12)}
    sims = {s: lynxstack.Simulator(seed=s, red="optimal", blue="seed", duration=6,
                                   record_replay=False) for s in (11, 12)}
    barrier = threading.Barrier(2)

    def drive(seed):
        sim = sims[seed]
        barrier.wait()
        while not sim.over:
            sim.observation("red")
            sim.step()
        return without_timings(sim.result())

    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        got = dict(zip((11, 12), pool.map(drive, (11, 12))))
    for s in (11, 12):
        # A Simulator's result names no fault field differently from match():
        # compare the teams and the outcome.
        for key in ("red", "blue", "winner", "tiebreak"):
            assert got[s][key] == expected[s][key], (s, key)


def test_bad_input_from_a_thread_raises_there_and_nothing_else_stops():
    with concurrent.futures.ThreadPoolExecutor(max_workers=2) as pool:
        bad = pool.submit(lynxstack.match, red="bogus")
        good = pool.submit(lynxstack.match, seed=1, duration=2)
        with pytest.raises(ValueError, match="--red: 'bogus'"):
            bad.result()
        assert good.result()["seed"] == 1
