from __future__ import division

seven_halves = 7 / 2
