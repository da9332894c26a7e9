"""Solid texture edge-length footprints and carved-surface normals: serial and distributed
(mpirun -np 2 pvbatch --symmetric) runs must agree.

Driver (pvpython):
    TestTxkSolidCarvingDistributed.py PLUGIN --pvbatch PVBATCH --mpirun MPIRUN --out DIR [--np 2]
Worker (pvbatch, started by the driver):
    TestTxkSolidCarvingDistributed.py PLUGIN --worker PREFIX

vtkTxkApplySolidTexture with Footprint Mode Edge Length filters a fine fBm by the mean length of
each point's edges, so a point on a piece boundary needs the next piece's cells: on a contour of
the Wavelet source every point of the distributed run must equal its serial counterpart exactly
with the ghost level the filter asks for; behind RemoveGhostInformation (no ghost cells) the
boundary points differ, which shows the test can tell, and only the distributed run warns.

vtkTxkCarveSurface's normals are central differences of the carved density, so the voxels on a
piece boundary need the next piece's voxel layer: on the Shepp-Logan phantom cut by a plane, every
point's normal must equal the serial one, and the pieces together must hold the serial triangles,
each once (the extra layer's triangles are the next piece's and are dropped), with no ghost marks.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from txk_mpi_driver import parse_arguments, run_and_load, sphere_on_rank_zero  # noqa: E402

SOLID_WARNING = "brought no ghost cells: edge-length footprints"
EMPTY_PIECE_ERROR = "The input has no points"


def run_worker(plugin, prefix):
    from paraview import servermanager
    from paraview import simple as pv
    from vtkmodules.util.numpy_support import vtk_to_numpy

    pv.LoadPlugin(plugin, ns=globals())
    rank = servermanager.vtkProcessModule.GetProcessModule().GetPartitionId()
    contour = pv.Contour(Input=pv.Wavelet(), ContourBy=["POINTS", "RTData"], Isosurfaces=[157.0])
    contour.ComputeNormals = 0
    result = {}
    for tag, source in (("ghosts", contour), ("noghosts", pv.RemoveGhostInformation(Input=contour))):
        solid = TxkApplySolidTexture(  # noqa: F821
            Input=source, FootprintMode="Edge Length", OutputEncoding="Linear Float")
        solid.Texture.Pattern = "FBm"
        solid.Texture.Frequency = 0.5
        solid.Texture.Octaves = 8
        data = servermanager.Fetch(solid)  # polydata: gathered from every rank
        if rank == 0:
            result["solid_%s_points" % tag] = vtk_to_numpy(data.GetPoints().GetData()).astype(float)
            result["solid_%s_values" % tag] = vtk_to_numpy(
                data.GetPointData().GetArray("SolidTextureColor")).astype(float)
            result["solid_%s_ghosts" % tag] = np.array([data.GetCellData().GetArray("vtkGhostType") is not None])

    # A sphere on rank 0 only: the empty rank's piece is no error (it said "no points").
    lopsided = sphere_on_rank_zero(pv)
    on_one_rank = TxkApplySolidTexture(Input=lopsided, FootprintMode="Global")  # noqa: F821
    data = servermanager.Fetch(on_one_rank)
    if rank == 0:
        result["lopsided_points"] = np.array([data.GetNumberOfPoints()])

    phantom = TxkSheppLoganPhantom(WholeExtent=[0, 31, 0, 31, 0, 31])  # noqa: F821
    carved = TxkCarveSurface(Input=phantom)  # noqa: F821
    carved.CarvingFunction = "Plane"
    data = servermanager.Fetch(carved)
    if rank == 0:
        result["carve_points"] = vtk_to_numpy(data.GetPoints().GetData()).astype(float)
        result["carve_values"] = vtk_to_numpy(data.GetPointData().GetNormals()).astype(float)
        result["carve_triangles"] = np.array([data.GetNumberOfCells()])
        result["carve_ghosts"] = np.array([data.GetCellData().GetArray("vtkGhostType") is not None])
    if rank == 0:
        np.savez(prefix + ".npz", **result)


def point_differences(serial, parallel, name):
    """Every parallel point (all copies of a shared one) against the serial points at its
    position: (unmatched points, largest difference, number of points that differ)."""
    points = serial[name + "_points"]
    scale = max(1.0, float(np.abs(points).max()))
    table = {}
    for i, key in enumerate(map(tuple, np.round(points / scale * 1e9).astype(np.int64))):
        table.setdefault(key, []).append(i)
    values_s = serial[name + "_values"]
    keys_p = map(tuple, np.round(parallel[name + "_points"] / scale * 1e9).astype(np.int64))
    unmatched, largest, differing = 0, 0.0, 0
    for key, value in zip(keys_p, parallel[name + "_values"]):
        candidates = table.get(key)
        if candidates is None:
            unmatched += 1
            continue
        d = min(float(np.abs(value - values_s[i]).max()) for i in candidates)
        largest = max(largest, d)
        differing += d > 0.0
    return unmatched, largest, differing


def run_driver(args):
    run = run_and_load(args, os.path.abspath(__file__), "solid-carving", tail=3000)
    if run is None:
        return 1
    _, outputs, (s, p) = run
    failures = []

    def check(condition, what):
        print(("ok: " if condition else "FAILED: ") + what, flush=True)
        if not condition:
            failures.append(what)

    # The serial run has no noghost variant of its own: compare both parallel runs to it.
    serial_solid = {"solid_points": s["solid_ghosts_points"], "solid_values": s["solid_ghosts_values"]}
    for tag in ("ghosts", "noghosts"):
        parallel_solid = {"solid_points": p["solid_%s_points" % tag], "solid_values": p["solid_%s_values" % tag]}
        unmatched, largest, differing = point_differences(serial_solid, parallel_solid, "solid")
        if tag == "ghosts":
            check(unmatched == 0 and largest == 0.0 and not p["solid_ghosts_ghosts"][0],
                  "solid texture, edge-length footprints with ghost cells: %d points, all equal to "
                  "serial (unmatched %d, largest difference %g), no ghost cells left"
                  % (len(parallel_solid["solid_points"]), unmatched, largest))
        else:
            check(unmatched == 0 and differing > 0,
                  "solid texture without ghost cells: %d boundary points differ from serial (largest %g)"
                  % (differing, largest))
    check(EMPTY_PIECE_ERROR not in outputs[1] and int(p["lopsided_points"][0]) == int(s["lopsided_points"][0]),
          "solid texture of a sphere on one rank: no error on the empty one, the serial %d points"
          % int(s["lopsided_points"][0]))
    check(SOLID_WARNING in outputs[1] and SOLID_WARNING not in outputs[0],
          "the %d-rank run (only) warns that the input %s" % (args.np, SOLID_WARNING))

    unmatched, largest, differing = point_differences(s, p, "carve")
    check(unmatched == 0 and largest == 0.0,
          "carved surface: %d points, normals all equal to serial (unmatched %d, %d differ, largest %g)"
          % (len(p["carve_points"]), unmatched, differing, largest))
    check(int(p["carve_triangles"][0]) == int(s["carve_triangles"][0]) and not p["carve_ghosts"][0],
          "carved surface: the pieces hold the serial %d triangles (they hold %d), no ghost cells"
          % (int(s["carve_triangles"][0]), int(p["carve_triangles"][0])))
    return 1 if failures else 0


def main():
    args = parse_arguments()
    if args.worker:
        run_worker(args.plugin, args.worker)
        return 0
    return run_driver(args)


if __name__ == "__main__":
    status = main()
    if status:  # no sys.exit(0): under 'pvbatch --symmetric' it skips MPI's finalize
        sys.exit(status)
