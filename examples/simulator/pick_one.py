#!/usr/bin/env python3
"""A controller written in Python on lynxstack.Simulator: it picks one of its
team's static blocks from above and puts it on its goal plate, aiming with
the module's ik and the course's geometry, one 20 ms tick at a time.

    PYTHONPATH=build/python /usr/bin/python3 examples/simulator/pick_one.py [SEED]

writes pick_one.jsonl (`build/bin/lynxstack replay pick_one.jsonl` makes its
page). python/tests/test_simulator.py plays it.
"""
import numpy as np
import lynxstack

OPEN, CLOSED = 30.0, -5.0


def down(p_B, yaw):
    """The gripper centre at p_B (red's base frame, m), pointing down, its
    x axis at `yaw` about z."""
    c, s = np.cos(yaw), np.sin(yaw)
    T = np.eye(4)
    T[:3, :3] = [[c, s, 0], [s, -c, 0], [0, 0, -1]]
    T[:3, 3] = p_B
    return T


class PickOne:
    """Drives `team`'s arm of `sim` (a commanded team) through one pick and
    place: set-points along straight joint-space lines at 1 rad/s."""

    def __init__(self, sim, team="red"):
        self.sim, self.team = sim, team
        course = lynxstack.course()
        self.X_BW = np.linalg.inv(course["robot_bases"][team])
        self.goal_W = next(p["top_center"] for p in course["platforms"]
                           if p["kind"] == "goal" and p["team"] == team)
        self.edge = course["block_edge"]
        self.seen = {}  # each block's latest sensed pose (world)
        # The set-points the arm tracks: the simulator starts it on q = 0,
        # gripper open. A hold keeps them (the measured joints sag under
        # gravity: commanding those, tick after tick, lets the arm down).
        self.q_cmd, self.gripper_cmd = np.zeros(5), OPEN

    def observe(self):
        o = self.sim.observation(self.team)
        for b in o["blocks"]:
            self.seen[b["name"]] = b["pose"]
        return o

    def go(self, q, gripper, rate=1.0, settle_s=0.3):
        """Set-points along a straight joint-space line at `rate` rad/s,
        then held for settle_s."""
        q0 = self.q_cmd
        n = max(1, int(np.ceil(np.max(np.abs(q - q0)) / (rate * 0.02))))
        for k in range(1, n + 1 + int(settle_s / 0.02)):
            if self.sim.over:
                return
            self.observe()
            self.q_cmd, self.gripper_cmd = q0 + (q - q0) * min(k, n) / n, gripper
            self.sim.step(**{self.team: list(self.q_cmd) + [gripper]})

    def solve(self, p_B, yaw, q_near):
        """Joints for the gripper at p_B pointing down, turned by yaw or
        another quarter turn (a cube's faces are a quarter turn apart)."""
        for k in range(4):
            q, exact = lynxstack.ik(down(p_B, yaw + k * np.pi / 2), q_reference=q_near)
            if len(q) > 0 and exact:
                return q[0]
        raise AssertionError(f"out of reach: {p_B}")

    def nearest_static(self):
        """The name of the team's static block nearest its base that the
        gripper reaches pointing down, once each has been sensed."""
        odd = self.team == "blue"  # cube_static1, 3, ... are blue's
        mine = [f"cube_static{k}" for k in range(1, 9) if (k % 2 == 1) == odd]
        while not all(n in self.seen for n in mine):
            self.hold()
        by_distance = sorted(mine, key=lambda n: np.linalg.norm((self.X_BW @ self.seen[n])[:2, 3]))
        for name in by_distance:
            p = (self.X_BW @ self.seen[name])[:3, 3]
            try:
                self.solve(p + [0, 0, 0.05], 0.0, self.q_cmd)
                return name
            except AssertionError:
                continue
        return None

    def hold(self):
        """One tick on the present set-points."""
        self.observe()
        self.sim.step(**{self.team: list(self.q_cmd) + [self.gripper_cmd]})

    def run(self, name):
        """Picks `name` and places it on the goal plate."""
        while name not in self.seen:
            self.hold()
        X_BB = self.X_BW @ self.seen[name]
        p, R = X_BB[:3, 3], X_BB[:3, :3]
        yaw = np.arctan2(R[1, 0], R[0, 0])
        hover = self.solve(p + [0, 0, 0.05], yaw, self.q_cmd)
        grasp = self.solve(p + [0, 0, 0.005], yaw, hover)
        self.go(hover, OPEN)
        self.go(grasp, OPEN)
        self.go(grasp, CLOSED, settle_s=0.5)
        self.go(hover, CLOSED)
        g = (self.X_BW @ np.append(self.goal_W, 1.0))[:3]
        g[:2] -= 0.03 * np.sign(g[:2])  # the plate's corner nearest the base: in reach
        z = g[2] + self.edge / 2 + 0.005 + 0.002
        above = self.solve([g[0], g[1], z + 0.05], 0.0, hover)
        release = self.solve([g[0], g[1], z], 0.0, above)
        self.go(above, CLOSED)
        self.go(release, CLOSED)
        self.go(release, OPEN)
        self.go(above, OPEN)


if __name__ == "__main__":
    import sys
    seed = int(sys.argv[1]) if len(sys.argv) > 1 else 1
    sim = lynxstack.Simulator(seed=seed, red="commanded", blue="seed", duration=20)
    controller = PickOne(sim)
    name = controller.nearest_static()
    controller.run(name)
    while not sim.over:
        controller.hold()
    score = sim.score()
    print(f"red put {name} on its goal by {sim.t:.1f} s: red {score['red']['score']}, "
          f"blue (the seed policy) {score['blue']['score']}")
    sim.replay("pick_one.jsonl")
