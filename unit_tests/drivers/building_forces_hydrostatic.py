"""The force of still water on a building and on a sloping structure, against hydrostatics.

A channel 0.2 m wide (side walls) holds still water d = 0.1 m deep
(d/dx = 10) against a building 0.1 m long that spans it, standing on the bed
with its roof above the water, in front of a dry bank (the bed rises above
the water behind it), so that water presses on one face only. The building
comes from a GeoJSON footprint and the bed from an ESRI ASCII raster, both
written here. Hydrostatics gives the force on the wetted face,
rho g d^2 W / 2 = 9.81 N along +x, acting d/3 above the bed.

The same wall as a closed triangle mesh (an ASCII STL box reaching below
the bed, Scene/Terrain/Structures) is the same solid on the lattice, so its
forces must be those of the footprint to the bit. A wedge from an STL file,
its face rising at 45 degrees from the bed, takes the horizontal force
rho g d^2 W / 2 as the wall does (a face's horizontal force does not depend
on its slope). A deck under water, clear of the bed and spanning the
channel, takes its buoyancy rho g V up (Archimedes), which neither the
free-surface offset (it shifts the pressure on all its faces alike) nor the
bed enters.

A Tank's obstacle is measured as a building too (named "obstacle"): a box
across a tank 0.3 m wide, still water d = 0.1 m deep on one side of it,
takes rho g d^2 W / 2 = 14.72 N along -x.

Checked over 0.2 s, for EISPH (the footprint at 1 rank, the mesh at 2 and 3)
and ISPH (the footprint, 2 ranks), and for the wedge and the deck (EISPH, 2
ranks):
- the time-mean Fx of the wall and the wedge within 10 % of rho g d^2 W / 2:
  the SPH free surface (zero pressure at the top row of particles, dx/2
  below the still-water surface, and a kernel cut there) makes the force
  short by about dx/d;
- the deck's time-mean Fz within 5 % of rho g V, its mean Fx within 5 % of that;
- Fy = 0 (the channel is symmetric);
- the lever arm My / Fx of the wall's mean force about the base centre (the
  building's lowest particles, dx/2 above the bed) within dx/2 of d/3 - dx/2;
- building_forces.csv the same to the bit at 1 rank (footprint) and at 2
  and 3 ranks (mesh), EISPH;
- the obstacle's time-mean Fx within 10 % of rho g d^2 W / 2, and no
  sideways force (EISPH, 2 ranks).
The wedge's vertical force is printed, not checked: it comes out short of
the weight of the water over the face by some 15 % at this resolution (the
fluid over the thin toe of the wedge presses, through the kernel, on bed
particles beneath it, which belong to no structure).

    building_forces_hydrostatic.py NAMI WORKDIR MPIEXEC [MPI FLAGS...]
"""
import os
import shutil
import subprocess
import sys

import numpy as np

RHO, G, D, W, DX = 1000.0, 9.81, 0.1, 0.2, 0.01

DECK = """<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="3"/>
  <ParameterList name="Scene">
    <Parameter name="Type" type="string" value="Terrain"/>
    <Parameter name="Particle Spacing" type="double" value="0.01"/>
    <ParameterList name="Terrain">
      <Parameter name="File" type="string" value="step.asc"/>
      <Parameter name="Still Water Level" type="double" value="0"/>
      <Parameter name="Side Walls" type="bool" value="true"/>
      <Parameter name="Wall Top" type="double" value="0.06"/>
      <ParameterList name="Buildings">
        <Parameter name="File" type="string" value="wall.geojson"/>
      </ParameterList>
      <ParameterList name="Structures">
        <Parameter name="Files" type="Array(string)" value="{}"/>
        <Parameter name="Names" type="Array(string)" value="{}"/>
      </ParameterList>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Scheme"><Parameter name="Name" type="string" value="EISPH"/></ParameterList>
  <ParameterList name="Time"><Parameter name="End Time" type="double" value="0.2"/></ParameterList>
  <ParameterList name="Domain">
    <Parameter name="Lower Corner" type="Array(double)" value="{-0.05, -0.05, -0.15}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{0.65, 0.25, 0.12}"/>
  </ParameterList>
  <ParameterList name="Probes">
    <Parameter name="Reference Height" type="double" value="0.1"/>
    <Parameter name="Sample Interval" type="double" value="0.01"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Snapshot Interval" type="double" value="0"/>
  </ParameterList>
</ParameterList>
"""

TANK = """<ParameterList name="Nami">
  <Parameter name="Dimension" type="int" value="3"/>
  <ParameterList name="Scene">
    <Parameter name="Type" type="string" value="Tank"/>
    <Parameter name="Particle Spacing" type="double" value="0.01"/>
    <ParameterList name="Tank">
      <Parameter name="Inner Lower Corner" type="Array(double)" value="{0, 0, 0}"/>
      <Parameter name="Inner Upper Corner" type="Array(double)" value="{0.4, 0.3, 0.15}"/>
    </ParameterList>
    <ParameterList name="Water Column">
      <Parameter name="Lower Corner" type="Array(double)" value="{0.25, 0, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{0.4, 0.3, 0.1}"/>
    </ParameterList>
    <ParameterList name="Obstacle">
      <Parameter name="Enabled" type="bool" value="true"/>
      <Parameter name="Lower Corner" type="Array(double)" value="{0.15, 0, 0}"/>
      <Parameter name="Upper Corner" type="Array(double)" value="{0.25, 0.3, 0.15}"/>
    </ParameterList>
  </ParameterList>
  <ParameterList name="Scheme"><Parameter name="Name" type="string" value="EISPH"/></ParameterList>
  <ParameterList name="Time"><Parameter name="End Time" type="double" value="0.2"/></ParameterList>
  <ParameterList name="Domain">
    <Parameter name="Lower Corner" type="Array(double)" value="{-0.05, -0.05, -0.05}"/>
    <Parameter name="Upper Corner" type="Array(double)" value="{0.45, 0.35, 0.2}"/>
  </ParameterList>
  <ParameterList name="Probes">
    <Parameter name="Reference Height" type="double" value="0.1"/>
    <Parameter name="Sample Interval" type="double" value="0.01"/>
  </ParameterList>
  <ParameterList name="Output">
    <Parameter name="Snapshot Interval" type="double" value="0"/>
  </ParameterList>
</ParameterList>
"""


def write_inputs(work):
    # The bed: -0.1 m for x < 0.4, a bank at +0.05 m beyond; nodes every 5 mm.
    xs, ys = np.arange(0, 0.6001, 0.005), np.arange(0, 0.2001, 0.005)
    with open(f"{work}/step.asc", "w") as f:
        f.write(f"ncols {len(xs)}\nnrows {len(ys)}\nxllcenter 0\nyllcenter 0\ncellsize 0.005\nNODATA_value -9999\n")
        for _ in ys:
            f.write(" ".join("-0.1" if x < 0.4 - 1e-9 else "0.05" for x in xs) + "\n")
    # The building: x in [0.3, 0.4], wider than the channel, 0.15 m above its base (the bed, -0.1).
    with open(f"{work}/wall.geojson", "w") as f:
        f.write('{"type": "FeatureCollection", "features": [{"type": "Feature", "id": "seawall", '
                '"properties": {"height": 0.15}, "geometry": {"type": "Polygon", "coordinates": '
                '[[[0.3, -0.05], [0.4, -0.05], [0.4, 0.25], [0.3, 0.25], [0.3, -0.05]]]}}]}\n')
    # The same wall as a mesh, from below the bed up to the footprint's roof; the
    # wedge: its face from (0.25, -0.1) at the bed to (0.4, 0.05), its back on the bank.
    write_prism_stl(f"{work}/wall.stl", [(0.3, -0.12), (0.4, -0.12), (0.4, 0.05), (0.3, 0.05)])
    write_prism_stl(f"{work}/wedge.stl", [(0.23, -0.12), (0.4, -0.12), (0.4, 0.05)])
    # A deck under water, clear of the bed, its faces midway between lattice nodes.
    write_prism_stl(f"{work}/deck.stl", [(0.1, -0.07), (0.2, -0.07), (0.2, -0.04), (0.1, -0.04)])
    with open(f"{work}/deck.xml", "w") as f:
        f.write(DECK)
    with open(f"{work}/tank_obstacle.xml", "w") as f:
        f.write(TANK)
    for name, mesh in (("wall", "seawall"), ("wedge", "wedge"), ("deck", "deck")):
        with open(f"{work}/deck_{name}_mesh.xml", "w") as f:
            f.write(DECK.replace('value="wall.geojson"', 'value=""')
                    .replace('name="Files" type="Array(string)" value="{}"',
                             f'name="Files" type="Array(string)" value="{{{name}.stl}}"')
                    .replace('name="Names" type="Array(string)" value="{}"',
                             f'name="Names" type="Array(string)" value="{{{mesh}}}"'))


def write_prism_stl(path, section):
    """A convex (x, z) section extruded over y in [-0.05, 0.25], as ASCII STL."""
    y0, y1 = -0.05, 0.25
    centre = np.array([np.mean([p[0] for p in section]), 0.5 * (y0 + y1), np.mean([p[1] for p in section])])
    points = lambda y: [np.array([x, y, z]) for x, z in section]
    near, far = points(y0), points(y1)
    n = len(section)
    triangles = [(near[0], near[k], near[k + 1]) for k in range(1, n - 1)]
    triangles += [(far[0], far[k], far[k + 1]) for k in range(1, n - 1)]
    for k in range(n):
        a, b = k, (k + 1) % n
        triangles += [(near[a], near[b], far[b]), (near[a], far[b], far[a])]
    with open(path, "w") as f:
        f.write("solid prism\n")
        for t in triangles:
            normal = np.cross(t[1] - t[0], t[2] - t[0])
            if np.dot(normal, t[0] - centre) < 0:  # wind outwards
                t = (t[0], t[2], t[1])
            f.write("facet normal 0 0 0\nouter loop\n")
            for p in t:
                f.write(f"vertex {p[0]!r} {p[1]!r} {p[2]!r}\n")
            f.write("endloop\nendfacet\n")
        f.write("endsolid prism\n")


def run(nami, work, mpiexec, flags, ranks, scheme, deck="deck.xml"):
    out = f"{work}/{scheme}_np{ranks}_{deck[:-4]}"
    cmd = [mpiexec, "-np", str(ranks), *flags, nami, deck, "--set", f"Output/Directory={out}",
           "--set", f"Scheme/Name={scheme}"]
    with open(f"{out}.log", "w") as log:
        if subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT, cwd=work).returncode != 0:
            sys.exit(f"FAIL: {' '.join(cmd)} failed; see {out}.log")
    return f"{out}/building_forces.csv"


def check(path, label):
    data = np.loadtxt(path, delimiter=",", comments="#")
    fx, fy, my = data[:, 2], data[:, 3], data[:, 9]
    expected = 0.5 * RHO * G * D * D * W
    arm = my.mean() / fx.mean()
    print(f"{label}: {len(fx)} samples, mean Fx {fx.mean():.3f} N (hydrostatic {expected:.3f}, "
          f"{100 * (fx.mean() / expected - 1):+.1f} %, bound 10 %), range {fx.min():.3f}-{fx.max():.3f} N; "
          f"max |Fy| {np.abs(fy).max():.2e} N; lever arm {arm:.4f} m (expected {D / 3 - DX / 2:.4f} +- {DX / 2})")
    if abs(fx.mean() / expected - 1) > 0.10:
        sys.exit(f"FAIL: {label}: the mean force is off hydrostatics by more than 10 %")
    if np.abs(fy).max() > 1e-6 * expected:
        sys.exit(f"FAIL: {label}: a sideways force in a symmetric channel")
    if abs(arm - (D / 3 - DX / 2)) > DX / 2:
        sys.exit(f"FAIL: {label}: the force acts at the wrong height")


def check_wedge(path):
    data = np.loadtxt(path, delimiter=",", comments="#")
    fx, fy, fz = data[:, 2], data[:, 3], data[:, 4]
    expected = 0.5 * RHO * G * D * D * W  # both components, the face at 45 degrees
    print(f"wedge (EISPH): mean Fx {fx.mean():.3f} N, {100 * (fx.mean() / expected - 1):+.1f} %; mean Fz "
          f"{fz.mean():.3f} N against {-expected:.3f}, {100 * (-fz.mean() / expected - 1):+.1f} % (not checked); "
          f"max |Fy| {np.abs(fy).max():.2e} N")
    if abs(fx.mean() / expected - 1) > 0.10:
        sys.exit("FAIL: wedge: the horizontal force is off hydrostatics by more than 10 %")
    if np.abs(fy).max() > 1e-6 * expected:
        sys.exit("FAIL: wedge: a sideways force in a symmetric channel")


def check_deck(path):
    data = np.loadtxt(path, delimiter=",", comments="#")
    fx, fy, fz = data[:, 2], data[:, 3], data[:, 4]
    buoyancy = RHO * G * 0.1 * W * 0.03  # 0.1 m long, across the channel, 0.03 m thick
    print(f"deck (EISPH): mean Fz {fz.mean():.3f} N against the buoyancy {buoyancy:.3f} N, "
          f"{100 * (fz.mean() / buoyancy - 1):+.1f} % (bound 5 %), range {fz.min():.3f}-{fz.max():.3f} N; "
          f"mean Fx {fx.mean():.4f} N; max |Fy| {np.abs(fy).max():.2e} N")
    if abs(fz.mean() / buoyancy - 1) > 0.05:
        sys.exit("FAIL: deck: the upward force is off its buoyancy by more than 5 %")
    if abs(fx.mean()) > 0.05 * buoyancy:
        sys.exit("FAIL: deck: a mean horizontal force in still water")
    if np.abs(fy).max() > 1e-6 * buoyancy:
        sys.exit("FAIL: deck: a sideways force in a symmetric channel")


def check_obstacle(path):
    names = open(path).readline().lstrip("# ").strip().split(", ")
    data = np.loadtxt(path, delimiter=",", comments="#")
    fx, fy = (data[:, names.index(f"obstacle F{c}[N]")] for c in "xy")
    expected = -0.5 * RHO * G * D * D * 0.3
    print(f"tank obstacle (EISPH): mean Fx {fx.mean():.3f} N against {expected:.3f} N, "
          f"{100 * (fx.mean() / expected - 1):+.1f} % (bound 10 %), range {fx.min():.3f}-{fx.max():.3f} N; "
          f"max |Fy| {np.abs(fy).max():.2e} N")
    if abs(fx.mean() / expected - 1) > 0.10:
        sys.exit("FAIL: tank obstacle: the mean force is off hydrostatics by more than 10 %")
    if np.abs(fy).max() > 1e-6 * abs(expected):
        sys.exit("FAIL: tank obstacle: a sideways force in a symmetric tank")


def main():
    nami, work, mpiexec = sys.argv[1:4]
    flags = sys.argv[4:]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    write_inputs(work)
    eisph = {1: run(nami, work, mpiexec, flags, 1, "EISPH")}
    eisph.update({n: run(nami, work, mpiexec, flags, n, "EISPH", "deck_wall_mesh.xml") for n in (2, 3)})
    check(eisph[1], "EISPH")
    with open(eisph[1], "rb") as f:
        reference = f.read()
    for n in (2, 3):
        with open(eisph[n], "rb") as f:
            if f.read() != reference:
                sys.exit(f"FAIL: building_forces.csv of the mesh wall at {n} ranks differs from the footprint's "
                         "at 1 rank")
    print("EISPH forces identical for the footprint at 1 rank and the mesh at 2 and 3 ranks")
    check(run(nami, work, mpiexec, flags, 2, "ISPH"), "ISPH")
    check_wedge(run(nami, work, mpiexec, flags, 2, "EISPH", "deck_wedge_mesh.xml"))
    check_deck(run(nami, work, mpiexec, flags, 2, "EISPH", "deck_deck_mesh.xml"))
    check_obstacle(run(nami, work, mpiexec, flags, 2, "EISPH", "tank_obstacle.xml"))
    print("PASS")


if __name__ == "__main__":
    main()
