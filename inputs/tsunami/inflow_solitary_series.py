#!/usr/bin/python3
"""Writes inflow_solitary_series.txt, the Series File of
inflow_solitary_2d.xml: the surface elevation of a solitary wave of height
H = 0.02 m on d = 0.1 m passing the inflow plane,
eta(t) = H sech^2(k c (t - t_c)), k = sqrt(3 H / (4 d^3)), c = sqrt(g (d + H)),
with t_c = 3.8 / (k c) (eta(0) = 0.002 H), sampled every 5 ms over
[0, 2 t_c], then still water to 100 s. No u column: the run takes
u = eta sqrt(g / (d + eta)). Usage: inflow_solitary_series.py [OUT]"""
import math
import sys

H, D, G = 0.02, 0.1, 9.81
K = math.sqrt(3.0 * H / (4.0 * D ** 3))
C = math.sqrt(G * (D + H))
TC = 3.8 / (K * C)

out = sys.argv[1] if len(sys.argv) > 1 else __file__.replace(".py", ".txt")
with open(out, "w") as f:
    f.write("# A solitary wave passing the inflow plane (inflow_solitary_series.py): t (s), eta (m);\n"
            f"# H = {H} m on d = {D} m, crest at t_c = {TC:.6f} s.\n")
    n = int(math.ceil(2.0 * TC / 0.005))
    for i in range(n + 1):
        t = 0.005 * i
        f.write(f"{t:.3f} {H / math.cosh(K * C * (t - TC)) ** 2:.15e}\n")
    f.write("100 0\n")
