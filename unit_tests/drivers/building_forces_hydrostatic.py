"""The force of still water on a building, against hydrostatics.

A channel 0.2 m wide (side walls) holds still water d = 0.1 m deep
(d/dx = 10) against a building 0.1 m long that spans it, standing on the bed
with its roof above the water, in front of a dry bank (the bed rises above
the water behind it), so that water presses on one face only. The building
comes from a GeoJSON footprint and the bed from an ESRI ASCII raster, both
written here. Hydrostatics gives the force on the wetted face,
rho g d^2 W / 2 = 9.81 N along +x, acting d/3 above the bed.

Checked, for EISPH at 1, 2 and 3 ranks and ISPH at 2, over 0.2 s:
- the time-mean Fx within 10 % of rho g d^2 W / 2: the SPH free surface
  (zero pressure at the top row of particles, dx/2 below the still-water
  surface, and a kernel cut there) makes the force short by about dx/d;
- Fy = 0 (the channel is symmetric);
- the lever arm My / Fx of the mean force about the base centre (the
  building's lowest particles, dx/2 above the bed) within dx/2 of d/3 - dx/2;
- building_forces.csv the same to the bit at 1, 2 and 3 ranks (EISPH).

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
    with open(f"{work}/deck.xml", "w") as f:
        f.write(DECK)


def run(nami, work, mpiexec, flags, ranks, scheme):
    out = f"{work}/{scheme}_np{ranks}"
    cmd = [mpiexec, "-np", str(ranks), *flags, nami, "deck.xml", "--set", f"Output/Directory={out}",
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


def main():
    nami, work, mpiexec = sys.argv[1:4]
    flags = sys.argv[4:]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    write_inputs(work)
    eisph = {n: run(nami, work, mpiexec, flags, n, "EISPH") for n in (1, 2, 3)}
    check(eisph[1], "EISPH")
    with open(eisph[1], "rb") as f:
        reference = f.read()
    for n in (2, 3):
        with open(eisph[n], "rb") as f:
            if f.read() != reference:
                sys.exit(f"FAIL: building_forces.csv at {n} ranks differs from 1 rank")
    check(run(nami, work, mpiexec, flags, 2, "ISPH"), "ISPH")
    print("EISPH forces identical at 1, 2 and 3 ranks")
    print("PASS")


if __name__ == "__main__":
    main()
