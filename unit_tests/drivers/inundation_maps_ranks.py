"""Inundation maps on two cases with a known answer, briefly, at 1, 2 and 3
ranks (EISPH):

- the 3D lake at rest over the Monai bathymetry (inputs/tsunami/
  lake_at_rest_3d.xml), cells of 2 dx: every cell's maximum depth is the
  still-water depth, the mean over its 2 x 2 lattice columns of 0 - z_b with
  z_b bilinear in the benchmark's XYZ file (read here), within dx/2 (each
  lattice column holds a whole number of particles); its maximum speed is
  below 5 % of sqrt(g d_max) (the lake-at-rest bound of the tsunami issue);
  every cell wet from the start (arrival time 0) and none inundated;
- the 2D steady channel (inputs/tsunami/inflow_channel_2d.xml), cells of
  4 dx over x in [0.2, 1.8]: depth d = 0.1 m within dx/2 and speed U =
  0.1 m/s within 5 %.

The maps (inundation.h5) are the same to the bit at every rank count, and the
ESRI ASCII grid holds the HDF5 map (north row first, in raster coordinates).

    inundation_maps_ranks.py NAMI SOURCE_DIR WORKDIR MPIEXEC [MPI FLAGS...]
"""
import os
import shutil
import subprocess
import sys

import h5py
import numpy as np

MAPS = ("max_depth", "max_speed", "max_momentum_flux", "arrival_time", "inundated", "initial_depth")


def run(nami, deck, work, ranks, mpiexec, flags, settings, source):
    out = f"{work}/np{ranks}"
    cmd = [mpiexec, "-np", str(ranks), *flags, nami, deck, "--set", f"Output/Directory={out}",
           "--set", "Output/Snapshot Interval=0"]
    for s in settings:
        cmd += ["--set", s]
    with open(f"{out}.log", "w") as log:
        if subprocess.run(cmd, stdout=log, stderr=subprocess.STDOUT, cwd=source).returncode != 0:
            sys.exit(f"FAIL: {' '.join(cmd)} failed; see {out}.log")
    with h5py.File(f"{out}/inundation.h5", "r") as h:
        return {m: h[m][:] for m in MAPS}, out


def same_at_every_rank_count(maps, case):
    for ranks, m in maps.items():
        for name in MAPS:
            if m[name].tobytes() != maps[1][name].tobytes():
                sys.exit(f"FAIL: {case}: {name} at {ranks} ranks differs from 1 rank")


def esri(path):
    with open(path) as f:
        header = {}
        for _ in range(6):
            key, value = f.readline().split()
            header[key.lower()] = float(value)
        return header, np.loadtxt(f, ndmin=2)


def monai_bed(source):
    data = np.loadtxt(f"{source}/verification/data/nthmp_bp07/Benchmark_2_Bathymetry.txt", skiprows=1)
    xs, ys = np.unique(data[:, 0]), np.unique(data[:, 1])
    depth = np.full((len(ys), len(xs)), np.nan)
    depth[np.searchsorted(ys, data[:, 1]), np.searchsorted(xs, data[:, 0])] = data[:, 2]

    def still_water_depth(x, y):  # bilinear, depth positive down: 0 - z_b
        i, j = np.searchsorted(xs, x) - 1, np.searchsorted(ys, y) - 1
        tx, ty = (x - xs[i]) / (xs[i + 1] - xs[i]), (y - ys[j]) / (ys[j + 1] - ys[j])
        return ((1 - tx) * (1 - ty) * depth[j, i] + tx * (1 - ty) * depth[j, i + 1] +
                (1 - tx) * ty * depth[j + 1, i] + tx * ty * depth[j + 1, i + 1])
    return still_water_depth


def main():
    nami, source, work, mpiexec = sys.argv[1:5]
    flags = sys.argv[5:]
    shutil.rmtree(work, ignore_errors=True)

    # The lake at rest, 3D: crop [1.6, 2.0] x [1.5, 1.9], dx = 0.01, cells of 0.02.
    dx, cell = 0.01, 0.02
    lake = {}
    for ranks in (1, 2, 3):
        os.makedirs(f"{work}/lake", exist_ok=True)
        lake[ranks], out = run(nami, f"{source}/inputs/tsunami/lake_at_rest_3d.xml", f"{work}/lake", ranks, mpiexec,
                               flags, [f"Output/Inundation Maps/Cell Size={cell}", "Time/Maximum Steps=10"], source)
    same_at_every_rank_count(lake, "lake at rest")
    m = lake[1]
    rows, columns = m["max_depth"].shape
    if (rows, columns) != (20, 20):
        sys.exit(f"FAIL: lake at rest: a {rows} x {columns} grid, not 20 x 20")
    still = monai_bed(source)
    expected = np.zeros((rows, columns))
    for j in range(rows):
        for i in range(columns):
            x0, y0 = 1.6 + cell * i, 1.5 + cell * j
            expected[j, i] = np.mean([still(x0 + dx * (a + 0.5), y0 + dx * (b + 0.5)) for a in (0, 1) for b in (0, 1)])
    error = m["max_depth"] - expected
    worst = np.abs(error).max() / dx
    speed_bound = 0.05 * np.sqrt(9.81 * expected.max())
    print(f"lake at rest: depth - still-water depth: mean {error.mean() / dx:+.4f} dx, worst {worst:.4f} dx "
          f"(bound 0.5); max speed {m['max_speed'].max():.2e} m/s (bound {speed_bound:.3f}); "
          f"{int(m['inundated'].sum())} cells inundated; arrival time 0 in {int((m['arrival_time'] == 0).sum())} "
          f"of {rows * columns} cells")
    if worst > 0.5:
        sys.exit("FAIL: lake at rest: a cell's depth is off the still-water depth by more than dx/2")
    if m["max_speed"].max() >= speed_bound:
        sys.exit("FAIL: lake at rest: a cell's speed reaches 5 % of sqrt(g d_max)")
    if m["inundated"].any() or not (m["arrival_time"] == 0).all():
        sys.exit("FAIL: lake at rest: a cell not wet from the start, or one inundated")
    header, text = esri(f"{out}/max_depth.asc")
    if (header["xllcorner"], header["yllcorner"], header["ncols"], header["nrows"]) != (1.6, 1.5, 20, 20):
        sys.exit(f"FAIL: lake at rest: ESRI ASCII header {header}")
    if np.abs(text[::-1] - m["max_depth"]).max() > 1e-6:
        sys.exit("FAIL: lake at rest: max_depth.asc does not hold the HDF5 map")

    # The steady channel, 2D: d = 0.1, U = 0.1, dx = 0.005, cells of 0.02 over [0.2, 1.8].
    channel = {}
    for ranks in (1, 2, 3):
        os.makedirs(f"{work}/channel", exist_ok=True)
        channel[ranks], _ = run(nami, f"{source}/inputs/tsunami/inflow_channel_2d.xml", f"{work}/channel", ranks,
                                mpiexec, flags,
                                ["Output/Inundation Maps/Cell Size=0.02", "Output/Inundation Maps/Lower Corner={0.2}",
                                 "Output/Inundation Maps/Upper Corner={1.8}", "Time/Maximum Steps=20"], source)
    same_at_every_rank_count(channel, "channel")
    c = channel[1]
    depth_error = np.abs(c["max_depth"] - 0.1).max() / 0.005
    speed_error = np.abs(c["max_speed"] / 0.1 - 1).max()
    print(f"channel: {c['max_depth'].size} cells, depth off d by at most {depth_error:.4f} dx (bound 0.5), speed off "
          f"U by at most {100 * speed_error:.2f} % (bound 5)")
    if c["max_depth"].shape != (1, 80) or depth_error > 0.5 or speed_error > 0.05:
        sys.exit("FAIL: channel: the maps do not give the channel's depth and speed")
    print("maps identical at 1, 2 and 3 ranks")
    print("PASS")


if __name__ == "__main__":
    main()
