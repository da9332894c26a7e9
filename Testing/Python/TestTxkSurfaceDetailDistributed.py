"""Bump and displacement maps: serial and distributed (mpirun -np 2 pvbatch --symmetric) must agree.

Driver (pvpython):
    TestTxkSurfaceDetailDistributed.py PLUGIN --pvbatch PVBATCH --mpirun MPIRUN --out DIR [--np 2]
Worker (pvbatch, started by the driver):
    TestTxkSurfaceDetailDistributed.py PLUGIN --worker PREFIX

The surface is a contour of the Wavelet source (with normals), mapped to a sphere and bumped and
displaced by the uv-grid picture. Each point's footprint and tangent frame come from its 1-ring, so
a point on a piece boundary needs the next piece's cells: with the ghost level the filters ask for,
every point of the distributed run must equal its serial counterpart exactly; behind
RemoveGhostInformation (no ghost cells) the boundary points differ, which shows the test can tell.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from txk_mpi_driver import parse_arguments, run_and_load  # noqa: E402


def run_worker(plugin, prefix, data_dir):
    from paraview import servermanager
    from paraview import simple as pv
    from vtkmodules.util.numpy_support import vtk_to_numpy

    pv.LoadPlugin(plugin, ns=globals())
    rank = servermanager.vtkProcessModule.GetProcessModule().GetPartitionId()
    contour = pv.Contour(Input=pv.Wavelet(), ContourBy=["POINTS", "RTData"], Isosurfaces=[157.0])
    contour.ComputeNormals = 1
    texture = TxkImageReader(FileName=os.path.join(data_dir, "Textures", "uv-grid.png"))  # noqa: F821
    result = {}
    for tag, source in (("ghosts", contour), ("noghosts", pv.RemoveGhostInformation(Input=contour))):
        mapped = TxkTextureMapToSphere(  # noqa: F821
            Input=source, AutomaticCenter="Bounding Box", OutputPrecision="Double")
        filters = {"bump": TxkBumpMap(Input=mapped, Texture=texture, Scale=0.5),  # noqa: F821
                   "displaced": TxkDisplacementMap(Input=mapped, Texture=texture, Scale=0.5)}  # noqa: F821
        for name, proxy in filters.items():
            data = servermanager.Fetch(proxy)  # polydata: gathered from every rank
            if rank == 0:
                result["%s_%s_uv" % (tag, name)] = vtk_to_numpy(data.GetPointData().GetTCoords()).astype(float)
                result["%s_%s_points" % (tag, name)] = vtk_to_numpy(data.GetPoints().GetData()).astype(float)
                result["%s_%s_normals" % (tag, name)] = vtk_to_numpy(data.GetPointData().GetNormals()).astype(float)
    if rank == 0:
        np.savez(prefix + ".npz", **result)


def largest_difference(serial, parallel, tag, name):
    """Matches every parallel point to the serial point of the same texture coordinates; returns
    (unmatched points, the largest difference of the result, the number of points that differ)."""
    array = "normals" if name == "bump" else "points"
    table = {tuple(np.round(uv, 9)): i for i, uv in enumerate(serial["ghosts_%s_uv" % name])}
    values_s = serial["ghosts_%s_%s" % (name, array)]
    uvs_p = parallel["%s_%s_uv" % (tag, name)]
    values_p = parallel["%s_%s_%s" % (tag, name, array)]
    unmatched, largest, differing = 0, 0.0, 0
    for uv, value in zip(uvs_p, values_p):
        i = table.get(tuple(np.round(uv, 9)))
        if i is None:
            unmatched += 1
            continue
        d = float(np.abs(value - values_s[i]).max())
        largest = max(largest, d)
        differing += d > 0.0
    return unmatched, largest, differing


def run_driver(args):
    run = run_and_load(args, os.path.abspath(__file__), "surface-detail", tail=3000)
    if run is None:
        return 1
    _, _, (s, p) = run
    failures = []

    def check(condition, what):
        print(("ok: " if condition else "FAILED: ") + what)
        if not condition:
            failures.append(what)

    for name in ("bump", "displaced"):
        unmatched, largest, differing = largest_difference(s, p, "ghosts", name)
        check(unmatched == 0 and largest == 0.0,
              "%s with ghost cells: %d points, all equal to serial (unmatched %d, largest difference %g)"
              % (name, len(p["ghosts_%s_uv" % name]), unmatched, largest))
        unmatched, largest, differing = largest_difference(s, p, "noghosts", name)
        check(unmatched == 0 and differing > 0,
              "%s without ghost cells: %d boundary points differ from serial (largest %g)"
              % (name, differing, largest))
    return 1 if failures else 0


def main():
    args = parse_arguments()
    if args.worker:
        run_worker(args.plugin, args.worker, os.environ["TEXKIT_DATA_DIR"])
        return 0
    return run_driver(args)


if __name__ == "__main__":
    status = main()
    if status:  # no sys.exit(0): under 'pvbatch --symmetric' it skips MPI's finalize
        sys.exit(status)
