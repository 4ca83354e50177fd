"""A match one control tick at a time, for a controller in Python."""
import os as _os

from . import _lynxstack


class Simulator:
    """A match one control tick (20 ms, the course's 50 Hz) at a time, for a
    controller written in Python.

        sim = lynxstack.Simulator(seed=3, red="commanded", blue="seed")
        while not sim.over:
            o = sim.observation("red")       # what red's controller sees now
            sim.step(red=my_controller(o))   # 6 numbers: q1..q5 (rad), gripper (mm)
        print(sim.score()["red"]["score"]); sim.replay("mine.jsonl")

    red, blue: "commanded" (the commands you pass to step()) or a built-in
    policy ("optimal", "seed", "none", "sweeper", "rammer",
    "parker", "swinger", "hoverer", "script:PATH"),
    which then drives that arm. seed, duration (s), sensing ("camera" or
    "exact") and fault (none, dropouts, latency, noise, rate-step, knock) as
    for match(). Deterministic: the same settings and commands give the same
    match, bit for bit; with two built-in policies, stepped to the end, it
    is match()'s. record_replay keeps the replay in memory for replay();
    python is the interpreter a script team runs on (None: Debian's
    /usr/bin/python3, else the first python3 on PATH), compat as for match().
    forecast keeps each
    team's forecast of the other arm, for forecast().

    Several Simulators may run in several threads; each tick takes the
    solvers' lock (as match() does), so ticks of different threads run one
    after another.

    Each tick both teams observe the same instant, then both commands apply
    over the next 20 ms, through the course's PID controllers and the same
    command guard as every policy's (joint limits; a gripper in [-15, 30]
    mm)."""

    def __init__(self, seed=1, red="commanded", blue="seed", duration=60.0, sensing="camera",
                 fault="none", record_replay=True, python=None, forecast=False, compat=None):
        self._sim = _lynxstack.Simulator(int(seed), float(duration), sensing, red, blue,
                                         "none" if fault is None else fault, bool(record_replay),
                                         python or "", compat or "", bool(forecast))

    @property
    def t(self):
        """The match clock (s): 0 at the start, the duration at the end."""
        return self._sim.t

    @property
    def over(self):
        """Whether the match clock has reached the duration."""
        return self._sim.over

    def observation(self, team):
        """What `team` ("red" or "blue") observes at this tick: a dict with
          "t": the match clock (s), "team",
          "q", "qd": its joints (5, rad) and their rates (rad/s),
          "gripper_mm", "gripper_rate_mm_per_s": its gripper (30 open),
          "opponent": the other arm's q, qd, gripper_mm, gripper_rate_mm_per_s,
          "blocks": the block poses sensed since its previous tick, each
                    {"name", "t": capture time (s), "pose": 4 x 4, world, m},
          "collided": whether its arm touched anything in the last 0.3 s.
        Asking twice in a tick gives the same observation."""
        return self._sim.observation(team)

    def step(self, red=None, blue=None):
        """One control period (20 ms). Each commanded team needs a command:
        six numbers (q1..q5 set-points in rad, the gripper in mm, 30 open,
        lower closes) or a dict {"q": 5 values, "gripper_mm": g, "qd": 5
        values (optional velocity feed-forward, rad/s)}. A team its policy
        drives takes none. ValueError for a missing, extra, wrongly shaped
        or non-finite command, or after the end."""
        self._sim.step(red, blue)

    def forecast(self, team):
        """`team`'s forecast ("red" or "blue") of the other arm at this tick,
        made from what `team` has observed (the other arm's joints; the
        latest sensed blocks and its own gripper as the goals the other arm
        may head for): the forecast the optimal policy plans with
        (docs/ARCHITECTURE.md). A dict:
          "t": the time of the latest state it holds (s),
          "weights": {"still", "brake", "periodic", "goal", "pursuit"}:
                     each hypothesis's weight (they sum to 1; "pursuit",
                     the other arm chasing this team's gripper, weighs
                     nothing until it has been seen to chase),
          "chased": whether the other arm is believed to chase this
                    team's gripper (then the capsules include its whole
                    reach, a vertical capsule about its base axis),
          "most_likely": the heaviest hypothesis's name,
          "period_s": the fitted period of a repeating arm (s), or None,
          "rest_remaining_s": how much longer the other arm's present
                     rest is expected to last (s; 0 when it moves, when
                     its rests do not yet repeat, or once the rest has
                     outlasted its expected end: the rest clock),
          "error_m": per hypothesis, its error (m) at the horizons
                     "error_horizons_s" (0.5, 1, 2 s) as the occupancy
                     grows by it: the mean error of its predictions at
                     that horizon, or, for a horizon within the expected
                     rest (once 10 are measured), that of its
                     predictions made at rest that fell due within one,
          "times": the occupancy's step times (s, absolute: t, t + 0.1, ..
                   t + 3),
          "q": per hypothesis, the other arm's predicted joints at those
               times (steps x 5, rad),
          "capsules": per step, the occupancy (N x 7: the segment's ends a,
                      b in the world frame (m), and its radius (m), grown
                      by the hypothesis's error, at most 4 cm a second
                      of horizon and 5 cm; for an arm with no period,
                      past a rest's expected end, by at least how far
                      its moves between rests went): the links of every
                      hypothesis weighing at least 0.1, and the reach
                      when "chased".
        ValueError unless the Simulator was made with forecast=True."""
        return self._sim.forecast(team)

    def score(self):
        """The course referee's result for the world now (as score())."""
        return self._sim.score()

    def replay(self, path):
        """Writes the replay of the match so far to `path` (JSON Lines,
        docs/REPLAY_FORMAT.md; `lynxstack replay` makes its page), finished
        as if the match ended now; the match can go on."""
        self._sim.replay(_os.fspath(path))

    def result(self):
        """The match's result as match() gives it (a commanded team's policy
        is "commanded", with no statistics). Ends the match: no step() after."""
        return self._sim.result()
