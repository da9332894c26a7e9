"""Serial and distributed (mpirun -np 2 pvbatch --symmetric) runs of the same script must agree.

Driver (pvpython/python3):
    TestTxkDistributed.py PLUGIN --pvbatch PVBATCH --mpirun MPIRUN --out DIR [--np 2]
runs this file as a worker serially and under MPI, then compares what each run gathered.
Worker (pvbatch, started by the driver):
    TestTxkDistributed.py PLUGIN --worker OUT_PREFIX

The input is ParaView's own failure case: a contour of the Wavelet source, which ParaView cuts
into one piece per rank. Every Texkit automatic map (plane fit, cylinder frame, sphere centre
from the area-weighted centroid and from the bounding box, a two-stage map with an automatic
cylinder reached by centroid rays) and vtkTxkApplyTexture on the sphere map must give the same
texture coordinates and colours in both runs, and the rendered images must match. The plane,
cylinder and two-stage maps also run on the contour scaled by 2^300, and must agree serially, in
parallel and with the unscaled contour. The sphere and cylinder maps also run on a small float
sphere far from the origin that lies wholly on rank 0. ParaView's own
TextureMapTo{Plane,Cylinder,Sphere} are measured the same way: the test asserts that they do
differ in parallel, i.e. that the comparison would catch the bug it is there to prevent.

Neighbourhoods: vtkTxkApplyTexture's 1-ring footprint (Mesh 1-ring, trilinear) and the two-stage
map's object-normal and reflected-ray projections with normals it computes itself depend on the
cells around each point. On 2 ranks they must agree with the serial run to 1e-12 (they ask for a
ghost level); the same filters behind RemoveGhostInformation, which withholds the ghost cells,
must differ, so that the comparison is shown to see what the ghost cells fix.

Point-weighted moments: on the contour's edges (no 2D cells; boundary points on both pieces) the
sphere map's centroid must agree to 1e-12 when the points have global ids (with or without ghost
marks) and must differ without either. Atlas: vtkTxkTextureAtlas must give every triangle the
same texture coordinates and chart id as serially, and every rank the serial totals.
"""
import json
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from txk_mpi_driver import parse_arguments, run_and_load, sphere_on_rank_zero  # noqa: E402

TEXKIT_MAPS = ["txk_plane", "txk_cylinder", "txk_sphere_centroid", "txk_sphere_box", "txk_two_stage",
               "txk_plane_huge", "txk_cylinder_huge", "txk_two_stage_huge",
               "txk_sphere_lopsided", "txk_cylinder_lopsided"]
# A float sphere 10 m across at UTM-like coordinates, all of it on rank 0 and nothing on the
# others: the sphere and cylinder maps decide collectively to test the axis against each point's
# offset (float spacing there makes the float tolerance put every point on the axis), and the
# empty rank must take part in that decision, or the run would hang.
# The same automatic maps on the contour scaled by 2^300 (about 2e90), whose moments the frame
# measures on a copy scaled back by a power of two (the same branch on every rank): serial and
# parallel must agree, and both with the unscaled contour's texture coordinates.
HUGE_SCALE_EXPONENT = 300
HUGE_TOLERANCE = 1e-12
# Results that depend on each point's cells: (name, array) compared to NEIGHBOURHOOD_TOLERANCE, and
# the same without ghost cells, which must differ by more than NEIGHBOURHOOD_VISIBLE.
NEIGHBOURHOOD_RESULTS = [("txk_apply_ring", "TextureColor"), ("txk_two_stage_normal", "TCoords"),
                         ("txk_two_stage_reflected", "TCoords")]
NEIGHBOURHOOD_TOLERANCE = 1e-12
NEIGHBOURHOOD_VISIBLE = 1e-6
PARAVIEW_MAPS = ["pv_plane", "pv_cylinder", "pv_sphere"]
# Float texture coordinates of identical doubles: any difference beyond float rounding of values
# around 1 is a real one. (OutputPrecision is Double, so this is loose by far.)
TCOORD_TOLERANCE = 1e-6
# Colours are stored as sRGB bytes: a rounding flip of 1 is the most the same uv can give.
COLOR_TOLERANCE = 1
# Rendered images: composited by IceT from two ranks; a few edge pixels may round differently.
IMAGE_PIXEL_THRESHOLD = 16        # a pixel "differs" when one channel differs by more than this
IMAGE_MAX_DIFFERING_FRACTION = 0.001


# ---------------------------------------------------------------- worker (runs inside pvbatch)

def run_worker(plugin, prefix, data_dir):
    from paraview import servermanager
    from paraview import simple as pv
    from vtkmodules.util.numpy_support import vtk_to_numpy

    pv.LoadPlugin(plugin, ns=globals())
    pm = servermanager.vtkProcessModule.GetProcessModule()
    rank, ranks = pm.GetPartitionId(), pm.GetNumberOfLocalPartitions()

    wavelet = pv.Wavelet()
    contour = pv.Contour(Input=wavelet, ContourBy=["POINTS", "RTData"], Isosurfaces=[157.0])
    contour.ComputeNormals = 0
    maps = {
        "txk_plane": TxkTextureMapToPlane(Input=contour, PlaneMode="Least Squares"),  # noqa: F821
        "txk_cylinder": TxkTextureMapToCylinder(Input=contour, AutomaticFrame=1),  # noqa: F821
        "txk_sphere_centroid": TxkTextureMapToSphere(  # noqa: F821
            Input=contour, AutomaticCenter="Area-Weighted Centroid"),
        "txk_sphere_box": TxkTextureMapToSphere(Input=contour, AutomaticCenter="Bounding Box"),  # noqa: F821
        "txk_two_stage": TxkTwoStageTextureMap(  # noqa: F821
            Input=contour, IntermediateSurface="Cylinder", Projection="Centroid Ray",
            AutomaticPlacement=1),
        "pv_plane": pv.TextureMaptoPlane(Input=contour),
        "pv_cylinder": pv.TextureMaptoCylinder(Input=contour),
        "pv_sphere": pv.TextureMaptoSphere(Input=contour),
    }
    huge = pv.ProgrammableFilter(Input=contour)
    huge.Script = (
        "from vtkmodules.vtkCommonCore import vtkPoints\n"
        "from vtkmodules.util.numpy_support import vtk_to_numpy, numpy_to_vtk\n"
        "source = self.GetInput()\n"
        "output = self.GetOutput()\n"
        "output.ShallowCopy(source)\n"
        "scaled = vtkPoints()\n"
        "scaled.SetData(numpy_to_vtk(vtk_to_numpy(source.GetPoints().GetData()).astype('float64')"
        " * 2.0 ** %d, deep=1))\n"
        "output.SetPoints(scaled)\n" % HUGE_SCALE_EXPONENT)
    lopsided = sphere_on_rank_zero(pv, Center=(500000.0, 4000000.0, 100.0), Radius=10.0,
                                   ThetaResolution=24, PhiResolution=13)
    maps["txk_sphere_lopsided"] = TxkTextureMapToSphere(  # noqa: F821
        Input=lopsided, AutomaticCenter="Area-Weighted Centroid")
    maps["txk_cylinder_lopsided"] = TxkTextureMapToCylinder(Input=lopsided, AutomaticFrame=1)  # noqa: F821
    maps["txk_plane_huge"] = TxkTextureMapToPlane(Input=huge, PlaneMode="Least Squares")  # noqa: F821
    maps["txk_cylinder_huge"] = TxkTextureMapToCylinder(Input=huge, AutomaticFrame=1)  # noqa: F821
    maps["txk_two_stage_huge"] = TxkTwoStageTextureMap(  # noqa: F821
        Input=huge, IntermediateSurface="Cylinder", Projection="Centroid Ray", AutomaticPlacement=1)
    for name, proxy in maps.items():
        if name.startswith("txk_"):
            proxy.OutputPrecision = "Double"
    texture = TxkImageReader(FileName=os.path.join(data_dir, "Textures", "uv-grid.png"))  # noqa: F821
    applied = TxkApplyTexture(Input=maps["txk_sphere_centroid"], Texture=texture,  # noqa: F821
                              FilterMethod="Bilinear", OutputEncoding="sRGB 8-bit")

    # The neighbourhood-dependent results, with the ghost cells they ask for and without any.
    # The cylinder is placed by hand: an automatic placement is reduced across ranks in another
    # order of sums than serially (differences of 1e-15 that grazing normal rays magnify to 1e-10),
    # and here only the neighbourhoods are to be compared.
    def neighbourhood_filters(source):
        two_stage = {}
        for projection, key in (("Object Normal", "normal"), ("Reflected Ray", "reflected")):
            two_stage[key] = TxkTwoStageTextureMap(  # noqa: F821
                Input=source, IntermediateSurface="Cylinder", Projection=projection,
                AutomaticPlacement=0, Center=[0.0, 0.0, 0.0], Axis=[0.0, 0.0, 1.0],
                ReferenceDirection=[1.0, 0.0, 0.0], Radius=15.0, Height=20.0,
                ViewPoint=[40.0, -30.0, 25.0], OutputPrecision="Double")
        sphere = TxkTextureMapToSphere(  # noqa: F821
            Input=source, AutomaticCenter="Area-Weighted Centroid", OutputPrecision="Double")
        ring = TxkApplyTexture(Input=sphere, Texture=texture,  # noqa: F821
                               FilterMethod="Trilinear (option 4)", FootprintSource="Mesh 1-ring",
                               SampleSpacing=2.0, OutputEncoding="Linear float")
        return {"txk_apply_ring": ring, "txk_two_stage_normal": two_stage["normal"],
                "txk_two_stage_reflected": two_stage["reflected"]}

    neighbourhood = neighbourhood_filters(contour)
    without_ghosts = neighbourhood_filters(pv.RemoveGhostInformation(Input=contour))

    # Point-weighted moments: the contour's edges have no 2D cells, and each piece has its copy of
    # the points on the piece boundary; with global ids each point counts once.
    # GenerateGlobalIds also marks the copies as ghosts; RemoveGhostInformation takes the marks
    # away (and the duplicated boundary edges), so that only the global ids tell the copies apart.
    edges = pv.ExtractEdges(Input=contour)
    with_ids_and_ghosts = pv.GenerateGlobalIds(Input=edges)
    with_ids = pv.RemoveGhostInformation(Input=with_ids_and_ghosts)
    point_weighted = {
        name: TxkTextureMapToSphere(  # noqa: F821
            Input=source, AutomaticCenter="Area-Weighted Centroid", OutputPrecision="Double")
        for name, source in (("txk_points_ids", with_ids), ("txk_points_ghosts", with_ids_and_ghosts),
                             ("txk_points_noids", edges))
    }

    result = {}
    summary = {"ranks": ranks}

    def gather(name, proxy, arrays, cell_arrays=()):
        # Polydata is gathered from every rank by Fetch (5.11 gathers only rank 0 for other types).
        tagged = pv.ProcessIdScalars(Input=proxy)
        data = servermanager.Fetch(tagged)
        if rank != 0:
            return
        polys = data.GetPolys()
        offsets = vtk_to_numpy(polys.GetOffsetsArray())
        if not np.all(np.diff(offsets) == 3):
            raise RuntimeError(name + ": expected triangles only")
        result[name + ":points"] = vtk_to_numpy(data.GetPoints().GetData()).astype(np.float64)
        result[name + ":triangles"] = vtk_to_numpy(polys.GetConnectivityArray()).reshape(-1, 3)
        for array in arrays:
            values = data.GetPointData().GetArray(array)
            if values is None:
                raise RuntimeError(name + ": no point array " + array)
            result[name + ":" + array] = vtk_to_numpy(values).astype(np.float64)
        for array in cell_arrays:
            values = data.GetCellData().GetArray(array)
            if values is None:
                raise RuntimeError(name + ": no cell array " + array)
            result[name + ":cell:" + array] = vtk_to_numpy(values).astype(np.float64)
        pid = vtk_to_numpy(data.GetPointData().GetArray("ProcessId"))
        summary[name] = {"points": int(data.GetNumberOfPoints()),
                         "cells": int(data.GetNumberOfCells()),
                         "pieces": sorted(int(p) for p in np.unique(pid))}

    def gather_points(name, proxy, array):
        # Every rank's points with their values (shared points once per piece that has them).
        data = servermanager.Fetch(pv.ProcessIdScalars(Input=proxy))
        if rank != 0:
            return
        result[name + ":points"] = vtk_to_numpy(data.GetPoints().GetData()).astype(np.float64)
        values = data.GetPointData().GetArray(array)
        if values is None:
            raise RuntimeError(name + ": no point array " + array)
        result[name + ":" + array] = vtk_to_numpy(values).astype(np.float64)
        pd = data.GetPointData()
        summary[name] = {"points": int(data.GetNumberOfPoints()), "cells": int(data.GetNumberOfCells()),
                         "polygons": int(data.GetNumberOfPolys()),
                         "global_ids": pd.GetGlobalIds() is not None,
                         "point_ghosts": pd.GetArray("vtkGhostType") is not None}

    for name, proxy in maps.items():
        tcoords = "TCoords" if name.startswith("txk_") else "Texture Coordinates"
        gather(name, proxy, [tcoords])
    for name, proxy in point_weighted.items():
        gather_points(name, proxy, "TCoords")
    # The atlas: made of every rank's piece, the same everywhere, each rank keeping its own cells.
    atlas = TxkTextureAtlas(Input=contour, Resolution=512)  # noqa: F821
    gather("txk_atlas", atlas, ["TCoords"], ["ChartId"])
    # Each rank's piece carries the whole atlas's totals.
    totals = []
    for k in range(ranks):
        piece = servermanager.Fetch(atlas, k)
        if rank == 0:
            field = piece.GetFieldData()
            totals.append([field.GetArray(n).GetValue(0) if field.GetArray(n) else None
                           for n in ("AtlasChartCount", "AtlasL2Stretch", "AtlasUtilization")])
    summary["atlas_totals_per_rank"] = totals
    # An input with coincident but distinct points inside a piece (the sphere map's split seam): the
    # gathered pieces are joined only where a point was copied to several pieces, so the atlas is
    # still cut along the seam, as in the serial run.
    seamed = TxkTextureMapToSphere(Input=contour, AutomaticCenter="Area-Weighted Centroid")  # noqa: F821
    seamed_atlas = TxkTextureAtlas(Input=seamed, Resolution=512)  # noqa: F821
    gather("txk_atlas_seamed", seamed_atlas, ["TCoords"], ["ChartId"])
    seamed.UpdatePipeline()
    contour.UpdatePipeline()
    summary["seamed_extra_points"] = int(seamed.GetDataInformation().GetNumberOfPoints()
                                         - contour.GetDataInformation().GetNumberOfPoints())
    gather("txk_apply", applied, ["TextureColor"])
    for name, array in NEIGHBOURHOOD_RESULTS:
        gather(name, neighbourhood[name], [array])
        gather(name + "_noghost", without_ghosts[name], [array])
    print("rank %d of %d: gathered" % (rank, ranks), flush=True)

    # The same view in both runs: the textured contour coloured by Texkit's sampled colours, and
    # ParaView's cylinder map through ParaView's own texture.
    view = pv.CreateView("RenderView")
    view.ViewSize = [320, 320]
    view.OrientationAxesVisibility = 0
    view.Background = [0.2, 0.2, 0.25]
    try:
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    display = pv.Show(applied, view)
    display.ColorArrayName = ["POINTS", "TextureColor"]
    display.MapScalars = 0
    view.CameraPosition = [30.0, -45.0, 25.0]
    view.CameraFocalPoint = [0.0, 0.0, 0.0]
    view.CameraViewUp = [0.0, 0.0, 1.0]
    view.ResetCamera()
    pv.Render(view)
    pv.SaveScreenshot(prefix + "-txk.png", view, ImageResolution=[320, 320])
    print("rank %d: rendered Texkit's colours" % rank, flush=True)
    pv.Hide(applied, view)
    pv_display = pv.Show(maps["pv_cylinder"], view)
    pv_display.ColorArrayName = ["POINTS", ""]
    pv_display.Texture = pv.CreateTexture(os.path.join(data_dir, "Textures", "uv-grid.png"))
    pv.Render(view)
    pv.SaveScreenshot(prefix + "-pv-cylinder.png", view, ImageResolution=[320, 320])
    print("rank %d: rendered ParaView's cylinder map" % rank, flush=True)
    # Release the texture while its window exists (at exit it would be freed after the window's
    # GL context, which ends the process with a GLXBadContext X error).
    pv_display.Texture = None
    pv.Delete(view)
    del view

    if rank == 0:
        np.savez(prefix + ".npz", **result)
        with open(prefix + ".json", "w") as f:
            json.dump(summary, f, indent=1)


# ---------------------------------------------------------------- comparison

def corner_table(data, name, array):
    """Per triangle (keyed by its sorted, rounded corner positions): the array at those corners."""
    points = data[name + ":points"]
    triangles = data[name + ":triangles"]
    values = data[name + ":" + array]
    if values.ndim == 1:
        values = values[:, None]
    scale = max(1.0, float(np.abs(points).max()))
    keys = np.round(points / scale * 1e9).astype(np.int64)
    table = {}
    for tri in triangles:
        corners = sorted(tri, key=lambda p: tuple(keys[p]))
        key = tuple(np.concatenate([keys[p] for p in corners]))
        table[key] = np.concatenate([values[p] for p in corners])
    return table


def compare(serial, parallel, name, array):
    a, b = corner_table(serial, name, array), corner_table(parallel, name, array)
    missing = len(set(a) ^ set(b))
    common = set(a) & set(b)
    diff = max((float(np.abs(a[k] - b[k]).max()) for k in common), default=float("nan"))
    return {"triangles": len(a), "unmatched": missing, "max_difference": diff}


def compare_cells(serial, parallel, name, array):
    """Per triangle (keyed by its corner positions): a cell array's value."""
    def table(data):
        points = data[name + ":points"]
        scale = max(1.0, float(np.abs(points).max()))
        keys = np.round(points / scale * 1e9).astype(np.int64)
        values = data[name + ":cell:" + array]
        return {tuple(sorted(tuple(keys[p]) for p in tri)): values[c]
                for c, tri in enumerate(data[name + ":triangles"])}

    a, b = table(serial), table(parallel)
    common = set(a) & set(b)
    return {"triangles": len(a), "unmatched": len(set(a) ^ set(b)),
            "max_difference": max((abs(a[k] - b[k]) for k in common), default=float("nan"))}


def compare_points(serial, parallel, name, array):
    """Every parallel point (all copies of a shared one) against the serial point at its position."""
    def table(data):
        points = data[name + ":points"]
        scale = max(1.0, float(np.abs(points).max()))
        keys = [tuple(k) for k in np.round(points / scale * 1e9).astype(np.int64)]
        values = data[name + ":" + array]
        return keys, values.reshape(len(keys), -1)

    skeys, svalues = table(serial)
    pkeys, pvalues = table(parallel)
    first = {}
    for k, key in enumerate(skeys):
        first.setdefault(key, k)
    matched = [(first[key], k) for k, key in enumerate(pkeys) if key in first]
    missing = len(set(skeys) ^ set(pkeys))
    diff = max((float(np.abs(svalues[a] - pvalues[b]).max()) for a, b in matched),
               default=float("nan"))
    return {"triangles": len(set(skeys)), "unmatched": missing, "max_difference": diff,
            "points": len(pkeys)}


def image_difference(first, second):
    from vtkmodules.vtkIOImage import vtkPNGReader
    from vtkmodules.util.numpy_support import vtk_to_numpy

    def load(path):
        reader = vtkPNGReader()
        reader.SetFileName(path)
        reader.Update()
        image = reader.GetOutput()
        return vtk_to_numpy(image.GetPointData().GetScalars()).astype(np.int32)

    x, y = load(first), load(second)
    if x.shape != y.shape:
        return {"shape": [list(x.shape), list(y.shape)], "differing_fraction": 1.0, "max": 255}
    per_pixel = np.abs(x - y).max(axis=1)
    return {"differing_fraction": float(np.mean(per_pixel > IMAGE_PIXEL_THRESHOLD)),
            "max": int(per_pixel.max()), "mean": float(per_pixel.mean())}


def run_driver(args):
    run = run_and_load(args, os.path.abspath(__file__), "maps")
    if run is None:
        return 1
    (serial, parallel), outputs, (s, p) = run
    with open(serial + ".json") as f:
        serial_summary = json.load(f)
    with open(parallel + ".json") as f:
        parallel_summary = json.load(f)
    failures = []

    def check(condition, what):
        print(("ok: " if condition else "FAILED: ") + what, flush=True)
        if not condition:
            failures.append(what)

    check(parallel_summary["ranks"] == args.np, "the MPI run has %d ranks" % args.np)
    check(parallel_summary["txk_sphere_centroid"]["pieces"] == list(range(args.np)),
          "the gathered output holds a piece of every rank")
    report = {}
    for name in TEXKIT_MAPS + PARAVIEW_MAPS:
        array = "TCoords" if name.startswith("txk_") else "Texture Coordinates"
        report[name] = compare(s, p, name, array)
    report["txk_apply"] = compare(s, p, "txk_apply", "TextureColor")
    for name, array in NEIGHBOURHOOD_RESULTS:
        report[name] = compare(s, p, name, array)
        report[name + "_noghost"] = compare(s, p, name + "_noghost", array)
    for name in ("txk_points_ids", "txk_points_ghosts", "txk_points_noids"):
        report[name] = compare_points(s, p, name, "TCoords")
    report["txk_atlas"] = compare(s, p, "txk_atlas", "TCoords")
    report["txk_atlas_charts"] = compare_cells(s, p, "txk_atlas", "ChartId")
    report["txk_atlas_seamed"] = compare(s, p, "txk_atlas_seamed", "TCoords")
    report["txk_atlas_seamed_charts"] = compare_cells(s, p, "txk_atlas_seamed", "ChartId")
    for name, r in report.items():
        print("%-20s triangles/points %6d unmatched %3d max |serial - parallel| %.3g"
              % (name, r["triangles"], r["unmatched"], r["max_difference"]), flush=True)
    for name in TEXKIT_MAPS:
        r = report[name]
        check(r["unmatched"] == 0 and r["max_difference"] <= TCOORD_TOLERANCE,
              "%s: the same texture coordinates serially and on %d ranks" % (name, args.np))
    for name in ("txk_plane", "txk_cylinder", "txk_two_stage"):
        for run, data in (("serially", s), ("on %d ranks" % args.np, p)):
            # Keys are positions over their largest magnitude: the same for both sizes.
            small, large = corner_table(data, name, "TCoords"), corner_table(data, name + "_huge", "TCoords")
            unmatched = len(set(small) ^ set(large))
            worst = max((float(np.abs(small[k] - large[k]).max()) for k in set(small) & set(large)),
                        default=float("nan"))
            print("%-20s x 2^%d %s: unmatched %d max difference %.3g"
                  % (name, HUGE_SCALE_EXPONENT, run, unmatched, worst), flush=True)
            check(unmatched == 0 and worst <= HUGE_TOLERANCE,
                  "%s: the contour scaled by 2^%d gets the same texture coordinates %s"
                  % (name, HUGE_SCALE_EXPONENT, run))
    r = report["txk_apply"]
    check(r["unmatched"] == 0 and r["max_difference"] <= COLOR_TOLERANCE,
          "txk_apply: the same sampled colours serially and on %d ranks" % args.np)
    # Without ghost cells the neighbourhood filters say so, on several ranks only.
    for what in ("1-ring footprints", "normals"):
        warning = "brought no ghost cells: %s" % what
        check(warning in outputs[1] and warning not in outputs[0],
              "the %d-rank run (only) warns that the input %s" % (args.np, warning))
    for name, _ in NEIGHBOURHOOD_RESULTS:
        r = report[name]
        check(r["unmatched"] == 0 and r["max_difference"] <= NEIGHBOURHOOD_TOLERANCE,
              "%s: the same values serially and on %d ranks (max difference %.3g)"
              % (name, args.np, r["max_difference"]))
        r = report[name + "_noghost"]
        check(r["unmatched"] == 0 and r["max_difference"] > NEIGHBOURHOOD_VISIBLE,
              "%s without ghost cells differs on %d ranks (max difference %.3g), so the check sees it"
              % (name, args.np, r["max_difference"]))
    ids, noids = report["txk_points_ids"], report["txk_points_noids"]
    inputs = {k: parallel_summary[k] for k in ("txk_points_ids", "txk_points_ghosts", "txk_points_noids")}
    print("point-weighted inputs (parallel):", inputs)
    check(all(v["polygons"] == 0 for v in inputs.values())
          and inputs["txk_points_ids"]["global_ids"] and not inputs["txk_points_ids"]["point_ghosts"]
          and inputs["txk_points_ghosts"]["point_ghosts"]
          and not inputs["txk_points_noids"]["global_ids"] and not inputs["txk_points_noids"]["point_ghosts"],
          "the point-weighted inputs have no polygons; global ids without ghost marks, with them, "
          "and neither")
    check(ids["points"] > ids["triangles"],
          "the pieces share points (%d gathered points, %d distinct)" % (ids["points"], ids["triangles"]))
    for name, what in (("txk_points_ids", "global ids"), ("txk_points_ghosts", "ghost points")):
        r = report[name]
        check(r["unmatched"] == 0 and r["max_difference"] <= NEIGHBOURHOOD_TOLERANCE,
              "point-weighted centre with %s: the same texture coordinates on %d ranks "
              "(max difference %.3g)" % (what, args.np, r["max_difference"]))
    check(noids["unmatched"] == 0 and noids["max_difference"] > NEIGHBOURHOOD_VISIBLE,
          "point-weighted centre without global ids counts shared points twice (max difference "
          "%.3g), so the check sees it" % noids["max_difference"])
    check(parallel_summary["txk_atlas"]["pieces"] == list(range(args.np)),
          "every rank keeps a piece of the atlas")
    totals = parallel_summary["atlas_totals_per_rank"] + serial_summary["atlas_totals_per_rank"]
    print("atlas charts, L2 stretch, utilization per rank (then serial):", totals)
    check(None not in totals[0] and all(t == totals[0] for t in totals),
          "every rank's piece reports the serial atlas's chart count, stretch and utilization")
    check(serial_summary["seamed_extra_points"] > 0,
          "the sphere-mapped input has %d coincident seam copies" % serial_summary["seamed_extra_points"])
    for name, what in (("txk_atlas", "texture coordinates"), ("txk_atlas_charts", "chart ids"),
                       ("txk_atlas_seamed", "texture coordinates of a seamed input"),
                       ("txk_atlas_seamed_charts", "chart ids of a seamed input")):
        r = report[name]
        check(r["unmatched"] == 0 and r["max_difference"] == 0.0,
              "atlas: the same %s per triangle serially and on %d ranks (max difference %.3g)"
              % (what, args.np, r["max_difference"]))
    # The bug the test is there to catch: ParaView's own cylinder map moves by far more.
    check(report["pv_cylinder"]["max_difference"] > 0.01,
          "ParaView's TextureMaptoCylinder differs in parallel (so the comparison can see it)")

    txk_images = image_difference(serial + "-txk.png", parallel + "-txk.png")
    pv_images = image_difference(serial + "-pv-cylinder.png", parallel + "-pv-cylinder.png")
    print("image txk serial vs parallel:", txk_images)
    print("image ParaView cylinder serial vs parallel:", pv_images)
    check(txk_images["differing_fraction"] <= IMAGE_MAX_DIFFERING_FRACTION,
          "the Texkit image rendered on %d ranks matches the serial one" % args.np)
    check(pv_images["differing_fraction"] > IMAGE_MAX_DIFFERING_FRACTION,
          "the ParaView cylinder-map image differs in parallel (the image check can see it)")
    with open(os.path.join(args.out, "report.json"), "w") as f:
        json.dump({"tcoords": report, "image_txk": txk_images, "image_pv_cylinder": pv_images},
                  f, indent=1)
    if failures:
        return 1
    print("all checks passed")
    return 0


def main():
    args = parse_arguments("distributed")
    data_dir = os.environ["TEXKIT_DATA_DIR"]
    if args.worker:
        run_worker(args.plugin, args.worker, data_dir)
        return 0
    return run_driver(args)


if __name__ == "__main__":
    status = main()
    if status:  # no sys.exit(0): under 'pvbatch --symmetric' it skips MPI's finalize
        sys.exit(status)
