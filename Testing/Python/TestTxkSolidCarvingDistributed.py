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

Both carving filters take a parameter from the density range: the cut's slope (vtkTxkCarveSurface)
and the opacity table (vtkTxkCarveVolume). It must be the whole volume's range, not the piece's:
on a Wavelet with a ramp added (each piece has its own range) the carved surface must equal the
serial one point for point, and a volume dense in one octant only must carve on every rank, the
rank whose piece is all air included (its piece transparent, not an error), each piece's voxels
equal to the serial volume's. And vtkTxkSolidTextureSource must give each rank its own piece to
evaluate (with no sub-extents, rank 0 made the whole volume and the others nothing).
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from txk_mpi_driver import parse_arguments, run_and_load, sphere_on_rank_zero  # noqa: E402

SOLID_WARNING = "brought no ghost cells: edge-length footprints"
EMPTY_PIECE_ERROR = "The input has no points"
INVISIBLE_ERROR = "The opacity function is zero"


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

    # Each piece its own density range: a ramp across the Wavelet.
    wavelet = pv.Wavelet(WholeExtent=[-10, 10, -10, 10, -10, 10])
    ramp = pv.Calculator(Input=wavelet, ResultArrayName="density", ResultArrayType="Float",
                         Function="RTData + 10*coordsX + 10*coordsY + 10*coordsZ")
    ramp_carved = TxkCarveSurface(Input=ramp, IsoValue=150.0)  # noqa: F821
    ramp_carved.CarvingFunction = "Plane"
    ramp_carved.CarvingFunction.Origin = [0.5, 0.5, 0.5]
    data = servermanager.Fetch(ramp_carved)
    if rank == 0:
        result["ramp_points"] = vtk_to_numpy(data.GetPoints().GetData()).astype(float)
        result["ramp_values"] = vtk_to_numpy(data.GetPointData().GetNormals()).astype(float)

    # Dense in the octant x, y, z > 0 only: a piece without it is all air. Fetch gathers only
    # rank 0's image, so every rank saves its own piece.
    octant = pv.Calculator(Input=wavelet, ResultArrayName="density", ResultArrayType="Float",
                           Function="(coordsX>0)*(coordsY>0)*(coordsZ>0)*100")
    volume = TxkCarveVolume(Input=octant)  # noqa: F821
    volume.SolidTexture = "Procedural Texture"
    volume.OpacityFunction = "PiecewiseFunction"
    volume.OpacityFunction.Points = [0.0, 0.0, 0.5, 0.0, 100.0, 1.0, 0.5, 0.0]
    # And with a mask (zero for x < -3), which the pieces must get with the same extents.
    mask = pv.Calculator(Input=wavelet, ResultArrayName="mask", ResultArrayType="Float",
                         Function="coordsX>-3")
    masked = TxkCarveVolume(Input=octant, Mask=mask)  # noqa: F821
    masked.SolidTexture = "Procedural Texture"
    masked.OpacityFunction = "PiecewiseFunction"
    masked.OpacityFunction.Points = [0.0, 0.0, 0.5, 0.0, 100.0, 1.0, 0.5, 0.0]
    # A solid texture source: each rank evaluates its own piece only.
    source = TxkSolidTextureSource(WholeExtent=[0, 20, 0, 20, 0, 20])  # noqa: F821
    for name, producer in (("volume", volume), ("masked", masked), ("source", source)):
        producer.UpdatePipeline()
        piece = producer.GetClientSideObject().GetOutputDataObject(0)
        rgba = piece.GetPointData().GetScalars()
        producer.UpdatePropertyInformation()
        evaluated = producer.GetPropertyValue(
            "NumberOfEvaluatedSamples" if name == "source" else "NumberOfEvaluatedVoxels")
        np.savez("%s-%s-rank%d.npz" % (prefix, name, rank), extent=np.array(piece.GetExtent()),
                 rgba=vtk_to_numpy(rgba).astype(np.int32) if rgba is not None else np.zeros((0, 4), np.int32),
                 evaluated=np.array([evaluated]))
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


def piece_differences(prefixes, name, ranks):
    """Each rank's image piece (NAME-rankR.npz of the parallel run) against the same voxels of the
    serial image: (the serial voxels some piece covers, as a mask; voxels that differ; pieces
    wholly transparent). The pieces share their boundary voxels."""
    serial = np.load("%s-%s-rank0.npz" % (prefixes[0], name))
    whole = serial["extent"]
    dims = [whole[2 * a + 1] - whole[2 * a] + 1 for a in range(3)]
    serial_rgba = serial["rgba"].reshape(dims[2], dims[1], dims[0], 4)
    covered = np.zeros(serial_rgba.shape[:3], dtype=bool)
    differing, air_pieces = 0, 0
    for r in range(ranks):
        piece = np.load("%s-%s-rank%d.npz" % (prefixes[1], name, r))
        e = piece["extent"] - np.repeat(whole[0::2], 2)
        window = (slice(e[4], e[5] + 1), slice(e[2], e[3] + 1), slice(e[0], e[1] + 1))
        expected = serial_rgba[window]
        got = piece["rgba"]
        if got.size != expected.size:
            differing += expected.size // 4 + 1
            continue
        differing += int(np.any(got.reshape(expected.shape) != expected, axis=3).sum())
        covered[window] = True
        air_pieces += int(got.size > 0 and not got[:, 3].any())
    return covered, differing, air_pieces


def run_driver(args):
    run = run_and_load(args, os.path.abspath(__file__), "solid-carving", tail=3000)
    if run is None:
        return 1
    prefixes, outputs, (s, p) = run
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

    unmatched, largest, differing = point_differences(s, p, "ramp")
    check(unmatched == 0 and largest == 0.0,
          "carved surface of a density whose range differs by piece: %d points, all at serial "
          "points with the serial normals (unmatched %d, %d differ, largest %g)"
          % (len(p["ramp_points"]), unmatched, differing, largest))

    for name, what in (("volume", "carved volume dense in one octant"),
                       ("masked", "the same carved volume with a mask")):
        covered, differing, air_pieces = piece_differences(prefixes, name, args.np)
        check(INVISIBLE_ERROR not in outputs[1] and air_pieces > 0 and differing == 0 and covered.all(),
              "%s: %d ranks' pieces (%d all air) cover %d of the serial %d voxels, %d voxels differ "
              "from serial, no error" % (what, args.np, air_pieces, int(covered.sum()), covered.size, differing))

    covered, differing, _ = piece_differences(prefixes, "source", args.np)
    evaluated = [int(np.load("%s-source-rank%d.npz" % (prefixes[1], r))["evaluated"][0]) for r in range(args.np)]
    check(differing == 0 and covered.all() and max(evaluated) < covered.size,
          "solid texture source: %d ranks' pieces cover %d of the serial %d samples, %d differ, and "
          "each rank evaluated only its piece (%s samples)"
          % (args.np, int(covered.sum()), covered.size, differing, ", ".join(map(str, evaluated))))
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
