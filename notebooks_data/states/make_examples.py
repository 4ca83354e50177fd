#!/usr/bin/python3
"""Writes the example final states in this folder (standard library only).

    /usr/bin/python3 notebooks_data/states/make_examples.py

max_tower_blue.json: the most one robot can score alone (docs/COURSE.md): blue's four
static blocks at the bottom of a tower on blue's goal, the five dynamic blocks
above, all white face up: 249 points. two_towers_tie.json: red and blue each
with the same two-block static tower, a strict tie on every tie-break.
The world_seed*.json files are written by `lynxstack world` (see README.md in
this folder).
"""
import json
import os

HERE = os.path.dirname(os.path.abspath(__file__))
IDENTITY = [[1, 0, 0], [0, 1, 0], [0, 0, 1]]


def pose(R, p_mm):
    return [R[0] + [p_mm[0]], R[1] + [p_mm[1]], R[2] + [p_mm[2]], [0, 0, 0, 1]]


def layer_z_mm(k):
    """Centre height of the k-th layer (1-based) on a goal plate (top at 40 mm)."""
    return 40 + 10 + 20 * (k - 1)


def write(name, blocks):
    with open(os.path.join(HERE, name), "w") as f:
        json.dump({"units": "mm", "blocks": blocks}, f, indent=2)
        f.write("\n")


tower = []
for k, n in enumerate([1, 3, 5, 7], start=1):
    tower.append({"name": "cube_static%d" % n, "pose": pose(IDENTITY, [100, 500, layer_z_mm(k)])})
for k, n in enumerate(range(1, 6), start=5):
    tower.append({"name": "cube_dynamic%d" % n, "pose": pose(IDENTITY, [100, 500, layer_z_mm(k)])})
write("max_tower_blue.json", tower)

tie = []
for team_sign, names in ((1, ["cube_static1", "cube_static3"]), (-1, ["cube_static2", "cube_static4"])):
    for k, n in enumerate(names, start=1):
        tie.append({"name": n, "pose": pose(IDENTITY, [team_sign * 100, team_sign * 500, layer_z_mm(k)])})
write("two_towers_tie.json", tie)
