#!/usr/bin/python3
"""Writes accelerating_tank_motion.txt, the Table motion of the accelerating
tank acceptance test: the tank moves up with acceleration
a(t) = a0 (1 - cos(pi t / Tr)) / 2 for t < Tr, a0 after (a0 = g / 4,
Tr = 0.2 s), X(t) in closed form, sampled every 5 ms to 1 s. Usage:
accelerating_tank_motion.py [OUT]"""
import math
import sys

A0, TR = 0.25 * 9.81, 0.2


def displacement(t):
    if t <= TR:
        w = math.pi / TR
        return 0.5 * A0 * (0.5 * t * t + (math.cos(w * t) - 1.0) / (w * w))
    vr = 0.5 * A0 * TR
    return displacement(TR) + vr * (t - TR) + 0.5 * A0 * (t - TR) ** 2


out = sys.argv[1] if len(sys.argv) > 1 else __file__.replace(".py", ".txt")
with open(out, "w") as f:
    f.write("# The accelerating tank's motion (accelerating_tank_motion.py): t (s), X (m), up;\n"
            "# acceleration a0 (1 - cos(pi t / Tr)) / 2 to a0 = g / 4 over Tr = 0.2 s, then a0.\n")
    for i in range(201):
        t = 0.005 * i
        f.write(f"{t:.3f} {displacement(t):.15e}\n")
