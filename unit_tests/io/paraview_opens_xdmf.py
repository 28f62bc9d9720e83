"""ParaView opens Nami's XDMF snapshot series.

Usage: pvpython paraview_opens_xdmf.py <index.xmf> <points> <steps> [<index.xmf> <points> <steps> ...]

For each index and each of ParaView's XDMF readers (XDMFReader for XDMF 2,
Xdmf3ReaderS for XDMF 3), updates the pipeline at the last time step and
prints the number of points and the point arrays; fails unless there are
<points> points, as many (vertex) cells, <steps> time steps and the arrays
id, pressure and velocity (3 components). Reads only: no rendering, so no display is needed.
"""
import sys

import paraview.simple as pv

READERS = (("XDMFReader", "FileNames"), ("Xdmf3ReaderS", "FileName"))
EXPECTED_ARRAYS = {"id": 1, "pressure": 1, "velocity": 3}


def check(path, points, steps):
    problems = []
    for name, file_property in READERS:
        reader = getattr(pv, name)(**{file_property: [path]})
        times = list(reader.TimestepValues or [])
        last = times[-1] if times else 0.0
        reader.UpdatePipeline(last)
        info = reader.GetDataInformation()
        arrays = {a.GetName(): a.GetNumberOfComponents() for a in reader.PointData}
        print("%s %s: %d time steps %s, at t = %g: %d points, %d cells, point arrays %s"
              % (name, path, len(times), times, last, info.GetNumberOfPoints(), info.GetNumberOfCells(),
                 sorted(arrays.items())))
        if len(times) != steps:
            problems.append("%s: %d time steps, expected %d" % (name, len(times), steps))
        if info.GetNumberOfPoints() != points:
            problems.append("%s: %d points, expected %d" % (name, info.GetNumberOfPoints(), points))
        if info.GetNumberOfCells() != points:  # a vertex per point, or nothing is drawn
            problems.append("%s: %d cells, expected %d" % (name, info.GetNumberOfCells(), points))
        for array, components in EXPECTED_ARRAYS.items():
            if arrays.get(array) != components:
                problems.append("%s: array %s has %s components, expected %d"
                                % (name, array, arrays.get(array), components))
        pv.Delete(reader)
    return problems


def main(args):
    if not args or len(args) % 3 != 0:
        print(__doc__)
        return 2
    problems = []
    for i in range(0, len(args), 3):
        problems += check(args[i], int(args[i + 1]), int(args[i + 2]))
    for problem in problems:
        print("FAILED: " + problem)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
