"""Writes the inputs of inputs/tsunami/coastal_town_3d.xml (README.md here):

  bed.asc            the terrain, an ESRI ASCII grid in projected coordinates
                     (UTM-like eastings and northings of a made-up coast);
  buildings.geojson  the town, a GeoJSON FeatureCollection of footprints with
                     heights, in the same coordinates;
  bore.txt           the surface elevation the inflow boundary imposes (a long
                     wave of finite volume).

Run with the system Python from the repository root:
    /usr/bin/python3 inputs/tsunami/coastal_town/make_coastal_town.py
It writes the same files every time (nothing random).
"""
import json
import os

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
X0, Y0 = 512000.0, 3712000.0  # south-west corner of the model (m, projected)
LENGTH, WIDTH, CELL = 3.2, 1.2, 0.01  # the model basin (m) and the raster's node spacing


def bed(x):
    """Elevation (m, still water at 0) along the shore-normal axis x (m from the west edge):
    flat offshore at -0.2 to x = 0.6, a 1:8 beach to the shoreline at x = 2.2, a 1:20 coastal plain beyond."""
    return np.where(x < 0.6, -0.2, np.where(x < 2.2, -0.2 + 0.125 * (x - 0.6), 0.05 * (x - 2.2)))


def write_bed():
    xs = np.arange(0.0, LENGTH + CELL / 2, CELL)
    ys = np.arange(0.0, WIDTH + CELL / 2, CELL)
    with open(os.path.join(HERE, "bed.asc"), "w") as f:
        f.write(f"ncols {len(xs)}\nnrows {len(ys)}\nxllcenter {X0:.2f}\nyllcenter {Y0:.2f}\n"
                f"cellsize {CELL}\nNODATA_value -9999\n")
        row = " ".join(f"{z:.4f}" for z in bed(xs))  # alongshore uniform
        for _ in ys:
            f.write(row + "\n")


def write_buildings():
    """A 3 x 4 block grid of square houses 0.12 m on a side behind the shore, streets 0.08 m wide;
    heights 0.06-0.14 m, one two-part building (a house with an annex) and one with a courtyard."""
    features = []
    size, street = 0.12, 0.08
    for i in range(3):          # rows of blocks from the shore inland
        for j in range(4):      # across the shore
            x, y = 2.36 + i * (size + street), 0.24 + j * (size + street)
            ring = [[X0 + x, Y0 + y], [X0 + x + size, Y0 + y], [X0 + x + size, Y0 + y + size],
                    [X0 + x, Y0 + y + size], [X0 + x, Y0 + y]]
            height = 0.06 + 0.02 * ((i + 2 * j) % 5)
            geometry = {"type": "Polygon", "coordinates": [ring]}
            if (i, j) == (1, 1):  # a courtyard of 0.06 m in the middle
                c = 0.03
                hole = [[X0 + x + c, Y0 + y + c], [X0 + x + c, Y0 + y + size - c],
                        [X0 + x + size - c, Y0 + y + size - c], [X0 + x + size - c, Y0 + y + c],
                        [X0 + x + c, Y0 + y + c]]
                geometry = {"type": "Polygon", "coordinates": [ring, hole]}
            if (i, j) == (2, 3):  # an annex across a narrow lane
                annex = [[X0 + x + size + 0.02, Y0 + y], [X0 + x + size + 0.06, Y0 + y],
                         [X0 + x + size + 0.06, Y0 + y + 0.06], [X0 + x + size + 0.02, Y0 + y + 0.06],
                         [X0 + x + size + 0.02, Y0 + y]]
                geometry = {"type": "MultiPolygon", "coordinates": [[ring], [annex]]}
            features.append({"type": "Feature", "id": f"house-{i}{j}",
                             "properties": {"height": round(height, 3), "block": i},
                             "geometry": geometry})
    collection = {"type": "FeatureCollection",
                  "crs": {"type": "name", "properties": {"name": "local projected coordinates (m)"}},
                  "features": features}
    with open(os.path.join(HERE, "buildings.geojson"), "w") as f:
        json.dump(collection, f, indent=1)
        f.write("\n")


def write_bore():
    """eta(t) at the inflow: a long wave of finite volume, rising smoothly by 0.05 m over 0.4 s,
    held to t = 1.2 s, falling smoothly back to 0 by t = 2 s; the inflow is still after it."""
    def smooth(s):
        s = min(1.0, max(0.0, s))
        return 3 * s * s - 2 * s ** 3

    with open(os.path.join(HERE, "bore.txt"), "w") as f:
        f.write("# The inflow's surface elevation (m above still water) of inputs/tsunami/coastal_town_3d.xml;\n"
                "# u = eta sqrt(g / (d + eta)) from it. Rows: t (s), eta (m).\n")
        for t in np.arange(0.0, 2.001, 0.05):
            eta = 0.05 * (smooth(t / 0.4) if t <= 1.2 else 1.0 - smooth((t - 1.2) / 0.8))
            f.write(f"{t:.2f} {eta:.6f}\n")
        f.write("1000 0\n")


if __name__ == "__main__":
    write_bed()
    write_buildings()
    write_bore()
