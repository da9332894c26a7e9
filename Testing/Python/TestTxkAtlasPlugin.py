"""The plugin's texture-atlas proxy from pvpython: arrays, totals, seams, and the plain Python class
(with progress events and a stop from a Python observer).

pvpython TestTxkAtlasPlugin.py PLUGIN
"""
import os
import sys

import numpy as np
from paraview import servermanager
from paraview.simple import LoadPlugin, OpenDataFile, Sphere
from vtkmodules.util.numpy_support import vtk_to_numpy

LoadPlugin(sys.argv[1], ns=globals())
failures = []


def check(condition, what):
    print(("ok: " if condition else "FAILED: ") + what)
    if not condition:
        failures.append(what)


sphere = Sphere(ThetaResolution=64, PhiResolution=32)
atlas = TxkTextureAtlas(Input=sphere, MaxNormalDeviation=35.0, MipLevels=3, Resolution=512)  # noqa: F821
atlas.UpdatePipeline()
data = servermanager.Fetch(atlas)
field = data.GetFieldData()


def total(name):
    array = field.GetArray(name)
    check(array is not None, "field data " + name)
    return array.GetValue(0) if array is not None else float("nan")


check(data.GetNumberOfPolys() == sphere.GetDataInformation().GetNumberOfCells(), "every triangle kept")
check(data.GetNumberOfPoints() > sphere.GetDataInformation().GetNumberOfPoints(), "seams split")
uv = vtk_to_numpy(data.GetPointData().GetTCoords())
check(uv.min() >= 0.0 and uv.max() <= 1.0, "texture coordinates in [0,1]")
normals = data.GetPointData().GetArray("Normals")
check(normals is not None and normals.GetNumberOfTuples() == data.GetNumberOfPoints(),
      "the sphere's Normals follow every point copy")
for name in ("ChartId", "L2Stretch", "LinfStretch", "ConformalDistortion", "AreaDistortion"):
    check(data.GetCellData().GetArray(name) is not None, "cell array " + name)
charts = int(total("AtlasChartCount"))
chart_ids = vtk_to_numpy(data.GetCellData().GetArray("ChartId"))
check(charts >= 2 and chart_ids.max() == charts - 1, "%d charts, ids 0..%d" % (charts, charts - 1))
check(total("AtlasFlippedTriangles") == 0, "no flipped triangle")
check(total("AtlasOverlappingTrianglePairs") == 0, "no overlap")
l2 = total("AtlasL2Stretch")
check(1.0 <= l2 < 1.1, "normalized L2 stretch %.4f in [1, 1.1)" % l2)
check(total("AtlasGutterTexels") == 8.0, "gutter 2^3 texels for 3 mip levels")
check(0.3 < total("AtlasUtilization") <= 1.0, "utilization %.3f" % total("AtlasUtilization"))
per_chart = field.GetArray("ChartL2Stretch")
check(per_chart is not None and per_chart.GetNumberOfTuples() == charts, "per-chart L2 stretch")

# Fewer charts when asked.
atlas.MaxNormalDeviation = 10.0
atlas.UpdatePipeline()
many = int(servermanager.Fetch(atlas).GetFieldData().GetArray("AtlasChartCount").GetValue(0))
atlas.MaxCharts = 8
atlas.UpdatePipeline()
few = int(servermanager.Fetch(atlas).GetFieldData().GetArray("AtlasChartCount").GetValue(0))
check(few < many, "MaxCharts lowers the chart count (%d -> %d)" % (many, few))

# Smaller charts when asked: no chart above MaxChartTriangles triangles.
atlas.MaxCharts = 0
atlas.MaxChartTriangles = 100
atlas.UpdatePipeline()
counts = vtk_to_numpy(servermanager.Fetch(atlas).GetFieldData().GetArray("ChartTriangleCount"))
check(counts.max() <= 100 and counts.sum() == data.GetNumberOfPolys(),
      "MaxChartTriangles bounds every chart (largest %d)" % counts.max())

# The rigid refinement: lower area distortion and stretch than the conformal maps, no flips.
atlas.MaxChartTriangles = 20000
atlas.MaxNormalDeviation = 55.0
atlas.MaxCharts = 0
atlas.UpdatePipeline()
conformal_field = servermanager.Fetch(atlas).GetFieldData()
atlas.RigidIterations = 10
atlas.UpdatePipeline()
rigid_field = servermanager.Fetch(atlas).GetFieldData()
atlas.RigidIterations = 0


def value(fields, name):
    return fields.GetArray(name).GetValue(0)


check(value(rigid_field, "AtlasAreaDistortion") < value(conformal_field, "AtlasAreaDistortion")
      and value(rigid_field, "AtlasL2Stretch") <= value(conformal_field, "AtlasL2Stretch")
      and value(rigid_field, "AtlasFlippedTriangles") == 0,
      "RigidIterations 10: area distortion %.4f -> %.4f, L2 %.4f -> %.4f"
      % (value(conformal_field, "AtlasAreaDistortion"), value(rigid_field, "AtlasAreaDistortion"),
         value(conformal_field, "AtlasL2Stretch"), value(rigid_field, "AtlasL2Stretch")))

# A finer packing grid at a high resolution: charts placed to the texel pack denser.
atlas.Resolution = 2048
atlas.UpdatePipeline()
coarse_use = servermanager.Fetch(atlas).GetFieldData().GetArray("AtlasUtilization").GetValue(0)
atlas.MaxPackingGrid = 2048
atlas.UpdatePipeline()
fine_use = servermanager.Fetch(atlas).GetFieldData().GetArray("AtlasUtilization").GetValue(0)
atlas.MaxPackingGrid = 1024
atlas.Resolution = 512
check(fine_use > coarse_use, "MaxPackingGrid 2048 at 2048 texels: utilization %.4f -> %.4f"
      % (coarse_use, fine_use))

# A mesh as a user opens it: ParaView's OBJ reader splits the spider's points where its
# normals change, and the atlas still charts the surface, not triangle by triangle.
spider_path = "/usr/share/assimp/models/OBJ/spider.obj"
if os.path.exists(spider_path):
    spider = OpenDataFile(spider_path)
    spider_atlas = TxkTextureAtlas(Input=spider)  # noqa: F821
    spider_atlas.UpdatePipeline()
    spider_field = servermanager.Fetch(spider_atlas).GetFieldData()
    spider_triangles = spider_atlas.GetDataInformation().GetNumberOfCells()
    merged = spider_field.GetArray("AtlasMergedPoints").GetValue(0)
    spider_charts = spider_field.GetArray("AtlasChartCount").GetValue(0)
    spider_use = spider_field.GetArray("AtlasUtilization").GetValue(0)
    check(merged > 0, "the OBJ reader's split points are merged (%d)" % merged)
    check(spider_charts < spider_triangles / 5 and spider_use >= 0.65,
          "spider.obj as read: %d charts for %d triangles, utilization %.3f"
          % (spider_charts, spider_triangles, spider_use))
    def spider_count():
        spider_atlas.UpdatePipeline()
        field = servermanager.Fetch(spider_atlas).GetFieldData()
        return field.GetArray("AtlasChartCount").GetValue(0), field.GetArray("AtlasL2Stretch").GetValue(0)
    # Merging and attaching small charts, and the stretch they may add.
    spider_atlas.MergeCharts = 0
    unmerged_charts, unmerged_l2 = spider_count()
    spider_atlas.MergeCharts = 1
    spider_atlas.MergeMaxStretch = 1.0
    strict_charts, strict_l2 = spider_count()
    spider_atlas.MergeMaxStretch = 1.04
    check(unmerged_charts > spider_charts and strict_charts > spider_charts,
          "spider charts: %d merged, %d unmerged, %d with MergeMaxStretch 1 (L2 %.4f, %.4f)"
          % (spider_charts, unmerged_charts, strict_charts, unmerged_l2, strict_l2))
    # Fewer charts when asked, never more than by default, the stretch bounded (the widest normal
    # limit alone, 179 degrees, gave 103 charts with L2 33 before MaxChartStretch and the count
    # after merging).
    spider_atlas.MaxCharts = 30
    few_charts, few_l2 = spider_count()
    spider_atlas.MaxCharts = 0
    check(few_charts < spider_charts and few_l2 < 1.1,
          "spider with MaxCharts 30: %d charts (L2 %.4f)" % (few_charts, few_l2))
    spider_atlas.MergeCoincidentPoints = 0
    apart, _ = spider_count()
    check(apart > spider_charts, "MergeCoincidentPoints off: %d charts" % apart)
else:
    print("skipped: %s is missing (install assimp-testmodels)" % spider_path)

# Where the quick estimates of the merged and unmerged charts are close, both are packed in full
# and the denser kept: 3DSMaxExport's merged charts pack denser than its charts apart (their
# estimates differ by 1%, the full packings by 2% in scale).
max_path = "/usr/share/assimp/models/STL/3DSMaxExport.STL"
if os.path.exists(max_path):
    max_atlas = TxkTextureAtlas(Input=OpenDataFile(max_path))  # noqa: F821

    def max_result():
        max_atlas.UpdatePipeline()
        field = servermanager.Fetch(max_atlas).GetFieldData()
        return (field.GetArray("AtlasChartCount").GetValue(0),
                field.GetArray("AtlasUtilization").GetValue(0))
    merged_charts, merged_use = max_result()
    max_atlas.MergeCharts = 0
    apart_charts, apart_use = max_result()
    check(merged_charts < apart_charts and merged_use > apart_use,
          "3DSMaxExport: %d charts merged, utilization %.3f; %d apart, %.3f"
          % (merged_charts, merged_use, apart_charts, apart_use))
else:
    print("skipped: %s is missing (install assimp-testmodels)" % max_path)

# The same class from the plain Python package.
try:
    import txk
    check(hasattr(txk, "vtkTxkTextureAtlas"), "txk.vtkTxkTextureAtlas exists")
    plain = txk.vtkTxkTextureAtlas()
    plain.SetInputData(data)
    plain.Update()
    check(plain.GetNumberOfFlippedTriangles() == 0 and plain.GetNumberOfCharts() >= 1,
          "plain Python atlas of the atlas output")

    # Progress events to a Python observer, and a stop from it (AbortExecute) halfway.
    from vtkmodules.vtkFiltersSources import vtkSphereSource
    big = vtkSphereSource()
    big.SetThetaResolution(200)
    big.SetPhiResolution(62)
    watched = txk.vtkTxkTextureAtlas()
    watched.SetInputConnection(big.GetOutputPort())
    seen = []
    stop_at = [2.0]

    def on_progress(caller, event):
        seen.append(caller.GetProgress())
        if seen[-1] >= stop_at[0]:
            caller.SetAbortExecute(1)
    watched.AddObserver("ProgressEvent", on_progress)
    watched.Update()
    whole = watched.GetOutput().GetNumberOfCells()
    inner = [f for f in seen if 0.0 < f < 1.0]
    check(whole == big.GetOutput().GetNumberOfCells() and len(inner) >= 5 and inner == sorted(inner),
          "progress to Python: %d cells, %d reports between 0 and 1, rising" % (whole, len(inner)))
    seen.clear()
    stop_at[0] = 0.3
    watched.Modified()
    watched.Update()
    check(watched.GetOutput().GetNumberOfCells() == 0
          and len([f for f in seen if 0.3 <= f < 1.0]) == 1,
          "a stop from Python at 0.3: empty output after %s" % ["%.3f" % f for f in seen])
    stop_at[0] = 2.0
    watched.Modified()
    watched.Update()
    check(watched.GetOutput().GetNumberOfCells() == whole, "the next update is whole again")
except ImportError as error:
    check(False, "import txk: %s" % error)

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
