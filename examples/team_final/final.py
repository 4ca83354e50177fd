#!/usr/bin/env python3
"""A course-style team submission: stacks the team's four static blocks.

Run as the TAs did, `cd examples/team_final; python3 final.py red`, but
inside lynxstack:  lynxstack match --red script:examples/team_final/final.py
Only the course's interface is used: ArmController, rospy, numpy.
"""

import sys
from math import asin, atan2, cos, pi, sqrt
from os import getcwd

import numpy as np

sys.path.append(getcwd() + "/../Core")  # where the course kept arm_controller.py
import rospy  # noqa: E402
from arm_controller import ArmController  # noqa: E402

# The AL5D (mm): base height, upper arm, forearm, wrist to gripper centre.
D1, A2, A3, D5 = 76.2, 146.05, 187.325, 68.0
OPEN, CLOSED = 30.0, -5.0
# Where we stack, in our base frame: inside the goal plate (centre (100, -300),
# 100 mm square), at the corner nearest the base, where the arm reaches high.
GOAL = np.array([70.0, -270.0])
GOAL_TOP = 40.0  # mm, world z
GRASP_ABOVE_CENTRE = 5.0  # mm: close a little above the block's centre
HOVER = 50.0  # mm above a grasp or a release


def base_from_world(color):
    """T_BW: world (mm) to this robot's base frame."""
    T = np.eye(4)
    if color == "red":
        T[:3, 3] = [200.0, 200.0, 0.0]
    else:  # blue's base is turned by pi
        T[:2, :2] = [[-1.0, 0.0], [0.0, -1.0]]
        T[:3, 3] = [200.0, 200.0, 0.0]
    return T


def ik_down(x, y, z, yaw):
    """Joint angles that put the gripper centre at (x, y, z) in the base frame,
    pointing down, its fingers closing along the direction `yaw`."""
    q1 = atan2(y, x)
    r, s = sqrt(x * x + y * y), z + D5 - D1  # the wrist, from the shoulder
    sin_q3 = (A2 * A2 + A3 * A3 - r * r - s * s) / (2 * A2 * A3)
    if abs(sin_q3) > 1:
        return None
    q3 = asin(sin_q3)
    a, b = A2 - A3 * sin_q3, A3 * cos(q3)
    q2 = atan2(r, s) - atan2(b, a)
    q4 = pi / 2 - q2 - q3
    q5 = q1 - yaw
    q5 = (q5 + pi / 4) % (pi / 2) - pi / 4  # a cube: any quarter turn will do
    return [q1, q2, q3, q4, q5]


def move(lynx, q, gripper, settle=0.3):
    lynx.set_pos(list(q) + [gripper])
    rospy.sleep(0.05)
    while True:  # until the arm stops moving
        pos, vel = lynx.get_state()
        if max(abs(v) for v in vel[:5]) < 0.02:
            break
        rospy.sleep(0.05)
    rospy.sleep(settle)


def my_blocks(lynx, color):
    names, poses, _ = lynx.get_object_state()
    mine = []
    for name, pose in zip(names, poses):
        number = int(name.replace("cube_static", "")) if "static" in name else 0
        if number and (number % 2 == 0) == (color == "red"):
            mine.append((name, pose))
    return mine


def main():
    color = sys.argv[1]
    rospy.init_node("team_final")
    lynx = ArmController(color)
    lynx.wait_for_start()
    rospy.sleep(0.2)  # let the first sensing arrive
    T_BW = base_from_world(color)
    base_yaw = 0.0 if color == "red" else pi
    height = 0
    for name, pose in my_blocks(lynx, color):
        p = T_BW @ pose[:, 3]
        yaw = atan2(pose[1, 0], pose[0, 0]) - base_yaw
        grasp = ik_down(p[0], p[1], p[2] + GRASP_ABOVE_CENTRE, yaw)
        hover = ik_down(p[0], p[1], p[2] + HOVER, yaw)
        if grasp is None or hover is None:
            rospy.logwarn("%s is out of reach", name)
            continue
        move(lynx, hover, OPEN)
        move(lynx, grasp, OPEN)
        move(lynx, grasp, CLOSED, settle=0.5)
        move(lynx, hover, CLOSED)
        z = GOAL_TOP + 10.0 + 20.0 * height + GRASP_ABOVE_CENTRE + 2.0
        above = ik_down(GOAL[0], GOAL[1], z + HOVER, 0.0)
        release = ik_down(GOAL[0], GOAL[1], z, 0.0)
        if above is None or release is None:
            rospy.logwarn("the stack is out of reach at %d high", height)
            break
        move(lynx, above, CLOSED)
        move(lynx, release, CLOSED)
        move(lynx, release, OPEN)
        move(lynx, above, OPEN)
        height += 1
        rospy.loginfo("%s stacked: %d high at %.1f s", name, height, rospy.get_time())
    lynx.stop()


if __name__ == "__main__":
    main()
