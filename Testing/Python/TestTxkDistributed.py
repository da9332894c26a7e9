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
texture coordinates and colours in both runs, and the rendered images must match. ParaView's own
TextureMapTo{Plane,Cylinder,Sphere} are measured the same way: the test asserts that they do
differ in parallel, i.e. that the comparison would catch the bug it is there to prevent.
"""
import argparse
import json
import os
import subprocess
import sys

import numpy as np

TEXKIT_MAPS = ["txk_plane", "txk_cylinder", "txk_sphere_centroid", "txk_sphere_box", "txk_two_stage"]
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
    for name, proxy in maps.items():
        if name.startswith("txk_"):
            proxy.OutputPrecision = "Double"
    texture = TxkImageReader(FileName=os.path.join(data_dir, "Textures", "uv-grid.png"))  # noqa: F821
    applied = TxkApplyTexture(Input=maps["txk_sphere_centroid"], Texture=texture,  # noqa: F821
                              FilterMethod="Bilinear", OutputEncoding="sRGB 8-bit")

    result = {}
    summary = {"ranks": ranks}

    def gather(name, proxy, arrays):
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
        pid = vtk_to_numpy(data.GetPointData().GetArray("ProcessId"))
        summary[name] = {"points": int(data.GetNumberOfPoints()),
                         "cells": int(data.GetNumberOfCells()),
                         "pieces": sorted(int(p) for p in np.unique(pid))}

    for name, proxy in maps.items():
        tcoords = "TCoords" if name.startswith("txk_") else "Texture Coordinates"
        gather(name, proxy, [tcoords])
    gather("txk_apply", applied, ["TextureColor"])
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
    os.makedirs(args.out, exist_ok=True)
    # pvpython initialises MPI as a singleton and leaves Open MPI's variables in its environment;
    # an mpirun started with them fails at once (exit 1, no output), so the workers get none.
    env = {k: v for k, v in os.environ.items()
           if not k.startswith(("OMPI_", "PMIX_", "OPAL_", "ORTE_", "HYDRA_", "PMI_"))}
    serial = os.path.join(args.out, "serial")
    parallel = os.path.join(args.out, "parallel")
    me = os.path.abspath(__file__)
    commands = [
        [args.pvbatch, me, args.plugin, "--worker", serial],
        [args.mpirun, "--allow-run-as-root", "--oversubscribe", "-np", str(args.np),
         args.pvbatch, "--symmetric", me, args.plugin, "--worker", parallel],
    ]
    for command in commands:
        # An Xvfb started without -noreset (xvfb-run's default) resets when its last client
        # disconnects; ParaView opens and closes a display while it starts, so its window may
        # then meet a resetting server ("bad X server connection" and an abort, or a GLXBadContext
        # X error; 3 of 11 runs of a one-sphere pvbatch script here, none of 6 with -noreset).
        # Such a run is repeated, up to four times; any other failure counts.
        for attempt in range(4):
            print("running:", " ".join(command), flush=True)
            done = subprocess.run(command, env=env, timeout=600, stdout=subprocess.PIPE,
                                  stderr=subprocess.STDOUT, text=True)
            print(done.stdout[-4000:], flush=True)
            x_failure = ("bad X server connection" in done.stdout
                         or "X Error of failed request" in done.stdout)
            if done.returncode == 0 or not x_failure:
                break
            print("(X server refused the window; running again)", flush=True)
        if done.returncode != 0:
            print("FAILED: worker exited with", done.returncode)
            return 1

    s, p = np.load(serial + ".npz"), np.load(parallel + ".npz")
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
    for name, r in report.items():
        print("%-20s triangles %6d unmatched %3d max |serial - parallel| %.3g"
              % (name, r["triangles"], r["unmatched"], r["max_difference"]), flush=True)
    for name in TEXKIT_MAPS:
        r = report[name]
        check(r["unmatched"] == 0 and r["max_difference"] <= TCOORD_TOLERANCE,
              "%s: the same texture coordinates serially and on %d ranks" % (name, args.np))
    r = report["txk_apply"]
    check(r["unmatched"] == 0 and r["max_difference"] <= COLOR_TOLERANCE,
          "txk_apply: the same sampled colours serially and on %d ranks" % args.np)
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
    parser = argparse.ArgumentParser()
    parser.add_argument("plugin")
    parser.add_argument("--worker")
    parser.add_argument("--pvbatch", default="pvbatch")
    parser.add_argument("--mpirun", default="mpirun")
    parser.add_argument("--np", type=int, default=2)
    parser.add_argument("--out", default=os.environ.get("TEXKIT_TEST_TEMP_DIR", ".") + "/distributed")
    args = parser.parse_args()
    data_dir = os.environ["TEXKIT_DATA_DIR"]
    if args.worker:
        run_worker(args.plugin, args.worker, data_dir)
        return 0
    return run_driver(args)


if __name__ == "__main__":
    status = main()
    if status:  # no sys.exit(0): under 'pvbatch --symmetric' it skips MPI's finalize
        sys.exit(status)
