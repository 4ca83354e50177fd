#!/usr/bin/env python
# A course-style team submission as 2020's were written: Python 2.7 on
# Ubuntu 18.04 with numpy 1.13 (print statements, tabs, integer division,
# np.int). It stacks the team's four static blocks, the middle one first.
#
#   lynxstack match --red script:examples/team_2020/final.py --compat 2020
#
# Without --compat 2020, Python 3 stops on its syntax before a line runs.

import sys
from math import asin, atan2, cos, pi, sqrt
from os import getcwd

import numpy as np

sys.path.append(getcwd() + "/../Core")  # where the course kept arm_controller.py
import rospy
from arm_controller import ArmController

# The AL5D (mm): base height, upper arm, forearm, wrist to gripper centre.
D1, A2, A3, D5 = 76.2, 146.05, 187.325, 68.0
OPEN, CLOSED = 30.0, -5.0
GOAL = np.array([70.0, -270.0])  # our base frame, inside the goal plate
GOAL_TOP = 40.0
GRASP_ABOVE_CENTRE = 5.0
HOVER = 50.0
SETTLE_MS = 300


def base_from_world(color):
	T = np.eye(4)
	T[:3, 3] = [200.0, 200.0, 0.0]
	if color <> "red":  # blue's base is turned by pi
		T[:2, :2] = [[-1.0, 0.0], [0.0, -1.0]]
	return T


def ik_down(x, y, z, yaw):
	q1 = atan2(y, x)
	r, s = sqrt(x * x + y * y), z + D5 - D1
	sin_q3 = (A2 * A2 + A3 * A3 - r * r - s * s) / (2 * A2 * A3)
	if abs(sin_q3) > 1:
		return None
        q3 = asin(sin_q3)
	a, b = A2 - A3 * sin_q3, A3 * cos(q3)
	q2 = atan2(r, s) - atan2(b, a)
	q4 = pi / 2 - q2 - q3
	q5 = q1 - yaw
	q5 = (q5 + pi / 4) % (pi / 2) - pi / 4
	return [q1, q2, q3, q4, q5]


def move(lynx, q, gripper, settle_ms=SETTLE_MS):
    lynx.set_pos(list(q) + [gripper])
    rospy.sleep(0.05)
    while True:
	pos, vel = lynx.get_state()
	if max(abs(v) for v in vel[:5]) < 0.02:
	    break
	rospy.sleep(0.05)
    rospy.sleep(settle_ms / 1000.0)


def my_blocks(lynx, color):
    names, poses, _ = lynx.get_object_state()
    mine = {}
    for name, pose in zip(names, poses):
	if "static" not in name:
	    continue
	number = np.int(name.replace("cube_static", ""))
	if (number % 2 == 0) == (color == "red"):
	    mine[name] = pose
    return mine


def main():
    color = sys.argv[1]
    rospy.init_node("team_2020")
    lynx = ArmController(color)
    lynx.wait_for_start()
    rospy.sleep(0.2)
    T_BW = base_from_world(color)
    base_yaw = 0.0 if color == "red" else pi
    blocks = my_blocks(lynx, color)
    names = blocks.keys()
    names.sort()
    middle = len(names) / 2  # Python 2: an int, an index
    order = [names[middle]] + [names[i] for i in xrange(len(names)) if i != middle]
    print "%s: %d blocks, %s first" % (color, len(names), order[0])
    height = 0
    for name in order:
	pose = blocks[name]
	p = np.dot(T_BW, pose[:, 3])
	yaw = atan2(pose[1, 0], pose[0, 0]) - base_yaw
	try:
		grasp = ik_down(p[0], p[1], p[2] + GRASP_ABOVE_CENTRE, yaw)
		hover = ik_down(p[0], p[1], p[2] + HOVER, yaw)
		if grasp is None or hover is None:
			raise ValueError, "out of reach"
	except ValueError, e:
		print >>sys.stderr, name, e
		continue
	move(lynx, hover, OPEN)
	move(lynx, grasp, OPEN)
	move(lynx, grasp, CLOSED, settle_ms=500)
	move(lynx, hover, CLOSED)
	z = GOAL_TOP + 10.0 + 20.0 * height + GRASP_ABOVE_CENTRE + 2.0
	above = ik_down(GOAL[0], GOAL[1], z + HOVER, 0.0)
	release = ik_down(GOAL[0], GOAL[1], z, 0.0)
	if above is None or release is None:
		print "the stack is out of reach at", height, "high"
		break
	move(lynx, above, CLOSED)
	move(lynx, release, CLOSED)
	move(lynx, release, OPEN)
	move(lynx, above, OPEN)
	height += 1
	print "%s stacked: %d high at %.1f s" % (name, height, rospy.get_time())
    lynx.stop()


if __name__ == "__main__":
    main()
