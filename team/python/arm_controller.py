"""lynxstack's stand-in for the course's ArmController (al5d_gazebo).

The same class, methods and units as the course's: 6-vectors [q1..q5 (rad),
gripper (mm: 30 open, 0 grip, -15 squeeze)]; poses as 4x4 world-frame numpy
arrays with translation in mm; twists [vx, vy, vz, wx, wy, wz] in m/s and
rad/s. Each call is a request to lynxstack, answered from the match's
present tick; docs/COURSE.md says where anything differs from the course.
"""

import sys

import numpy as np

import _lynxstack_channel as _channel


class ArmController:
    def __init__(self, color="red"):
        self._color = str(color)
        self._stopped = False
        _channel.request("arm", color=self._color)

    def _send(self, op, q):
        if self._stopped:
            print("WARNING: %s after stop(): ignored" % op, file=sys.stderr)
            return
        reply = _channel.request(op, q=_channel.vector(op, q))
        for w in reply.get("warnings", []):
            print("WARNING: " + w, file=sys.stderr)

    def set_pos(self, q):
        """Clamped to the limits, then interpolated from where the arm is."""
        self._send("set_pos", q)

    def command(self, q):
        """The set-points themselves, from the next tick."""
        self._send("command", q)

    def set_vel(self, qd):
        """Joint velocities (rad/s, gripper mm/s), integrated at 50 Hz."""
        self._send("set_vel", qd)

    def set_tau(self, tau):
        print("WARNING: set_tau: the arms are position-controlled; ignored", file=sys.stderr)

    def get_state(self):
        """(positions, velocities), lists rounded to 3 decimals; empty before the start."""
        reply = _channel.request("get_state")
        return reply["pos"], reply["vel"]

    def get_opponent_state(self):
        reply = _channel.request("get_opponent_state")
        return reply["pos"], reply["vel"]

    def get_object_state(self):
        """(names, poses, twists) of every block seen so far."""
        reply = _channel.request("get_object_state")
        poses = [np.array(p) for p in reply["poses"]]
        return reply["names"], poses, reply["twists"]

    def get_poses(self):
        """The arm's DH frames 0..5 (5: the gripper's) as 4x4 world-frame arrays, mm."""
        return [np.array(p) for p in _channel.request("get_poses")["poses"]]

    def is_collided(self):
        """True if the arm touched anything within the last 0.3 s."""
        return bool(_channel.request("is_collided")["collided"])

    def wait_for_start(self):
        _channel.request("wait_for_start")

    def stop(self):
        if not self._stopped:
            _channel.request("stop")
            self._stopped = True
            _channel.shutdown = True
