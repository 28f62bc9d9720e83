"""The 2D lake at rest over the benchmark-4 beach, run briefly on 1 and 2
ranks: EISPH gives the same particles to the bit (IDs, positions,
velocities, pressures, densities of every snapshot), and no fluid particle
lies deeper than half a spacing below the beach profile of the deck (the
lattice walls are a staircase whose surface lies within dx/2 of the bed).

    lake_at_rest_ranks.py NAMI DECK WORKDIR MPIEXEC [MPI FLAGS...]
"""
import glob
import os
import shutil
import subprocess
import sys
import xml.etree.ElementTree as ElementTree

import h5py
import numpy as np

FIELDS = ("position", "velocity", "pressure", "density")


def deck_value(deck, name):
    for p in ElementTree.parse(deck).iter("Parameter"):
        if p.get("name") == name:
            return p.get("value")
    sys.exit(f"FAIL: {deck} has no parameter {name}")


def numbers(text):
    return [float(v) for v in text.strip("{} ").split(",")]


def snapshot(path):
    with h5py.File(path, "r") as h:
        order = np.argsort(h["id"][:])
        return {f: h[f][:][order] for f in FIELDS + ("kind", "id")}


def main():
    nami, deck, work, mpiexec = sys.argv[1:5]
    flags = sys.argv[5:]
    shutil.rmtree(work, ignore_errors=True)
    os.makedirs(work)
    for ranks in (1, 2):
        cmd = [mpiexec, "-np", str(ranks), *flags, nami, deck, "--set", "Time/Maximum Steps=60",
               "--set", "Output/Snapshot Interval=0.02", "--set", f"Output/Directory={work}/np{ranks}"]
        with open(f"{work}/np{ranks}.log", "w") as log:
            if subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT).returncode != 0:
                sys.exit(f"FAIL: {' '.join(cmd)} failed; see {work}/np{ranks}.log")
    paths = sorted(glob.glob(f"{work}/np1/snapshot_*.h5"))
    if len(paths) < 2:
        sys.exit(f"FAIL: {len(paths)} snapshots in {work}/np1")
    for path in paths:
        a, b = snapshot(path), snapshot(os.path.join(f"{work}/np2", os.path.basename(path)))
        for f in FIELDS + ("id",):
            if a[f].shape != b[f].shape or a[f].tobytes() != b[f].tobytes():
                sys.exit(f"FAIL: {f} of {os.path.basename(path)} differs between 1 and 2 ranks")
    last = snapshot(paths[-1])
    fluid = last["kind"].ravel() == 0
    x, z = last["position"][fluid, 0], last["position"][fluid, 1]
    bed = np.interp(x, numbers(deck_value(deck, "Profile X")), numbers(deck_value(deck, "Profile Z")))
    dx = float(deck_value(deck, "Particle Spacing"))
    depth = (bed - z).max() / dx
    if depth > 0.5:
        sys.exit(f"FAIL: a fluid particle {depth:.3f} dx below the bed")
    print(f"{len(paths)} snapshots identical at 1 and 2 ranks; {fluid.sum()} fluid particles, the deepest "
          f"{depth:.3f} dx below the bed (bound 0.5)")
    print("PASS")


if __name__ == "__main__":
    main()
