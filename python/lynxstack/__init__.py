"""lynxstack from Python: the library in-process, numpy arrays in and out.

    import lynxstack
    m = lynxstack.match(red="optimal", blue="seed", seed=7, replay="m.jsonl")
    r = lynxstack.read_replay("m.jsonl")               # numpy arrays per frame
    t = lynxstack.trials(test="match", trials=20)      # rows, and a DataFrame
    s = lynxstack.tournament(["optimal", "seed", "team_folder/"], seeds=(1, 4))  # standings
    fit = lynxstack.calibrate("log.csv")               # the turntable's rate, centre, std
    T = lynxstack.fk([0.0, 0.5, -0.5, 0.0, 0.0])      # 4 x 4, base frame, m
    q, exact = lynxstack.ik(T)                         # every solution, nearest first
    lynxstack.score("final_state.json")                # the course referee's result
    sim = lynxstack.Simulator(seed=3, red="commanded", blue="seed")
    sim.step(red=[0, 0, 0, 0, 0, 30])                  # one 20 ms tick of your controller

Each function calls the C++ library as the `lynxstack` command does and
returns what the command prints with --json, as dicts and lists (the same
keys and values; docs/PYTHON.md). Bad input raises ValueError (or
FileNotFoundError) with the command's one-line message, naming the
command's flag; Ctrl-C stops a batch with KeyboardInterrupt. Calls from
several threads are safe and run one at a time (the solvers, MUMPS inside
Ipopt, keep global state): use processes (trials' jobs) for parallelism.

Units: SI (m, rad, s) unless a name says otherwise (gripper_mm, *_ms).
"""
from ._geometry import course, fk, ik, score
from ._matches import bench_match, match, tournament, trials
from ._calibrate import calibrate
from ._replay import read_replay
from ._simulator import Simulator

__all__ = ["Simulator", "bench_match", "calibrate", "course", "fk", "ik", "match", "read_replay",
           "score", "tournament", "trials"]
