"""The plugin's mapping and texturing proxies from pvpython: cylinder, sphere, two-stage, apply texture."""
import os
import sys

import numpy as np
from paraview import servermanager
from paraview.simple import Cylinder, LoadPlugin, Sphere
from vtkmodules.util.numpy_support import vtk_to_numpy

LoadPlugin(sys.argv[1], ns=globals())
DATA = os.environ["TEXKIT_DATA_DIR"]


def check(condition, what):
    if not condition:
        print("FAILED:", what)
        sys.exit(1)
    print("ok:", what)


def widest_cell_u_range(data):
    """The largest u-range over the polygons of a fetched polydata."""
    u = vtk_to_numpy(data.GetPointData().GetTCoords())[:, 0]
    polys = data.GetPolys()
    offsets = vtk_to_numpy(polys.GetOffsetsArray())
    ids = vtk_to_numpy(polys.GetConnectivityArray())
    return max(np.ptp(u[ids[offsets[c]:offsets[c + 1]]]) for c in range(len(offsets) - 1))


sphere = Sphere(ThetaResolution=48, PhiResolution=24)
split = TxkTextureMapToSphere(Input=sphere, AutomaticCenter="Bounding Box")  # noqa: F821
split.UpdatePipeline()
data = servermanager.Fetch(split)
check(widest_cell_u_range(data) <= 0.5, "sphere map, split seam: no cell spans the seam")
check(data.GetNumberOfPoints() > sphere.GetDataInformation().GetNumberOfPoints(), "seam and pole copies added")

unsplit = TxkTextureMapToSphere(Input=sphere, AutomaticCenter="Bounding Box", SeamMode="No Split")  # noqa: F821
unsplit.UpdatePipeline()
data = servermanager.Fetch(unsplit)
check(widest_cell_u_range(data) > 0.9, "sphere map, no split: cells interpolate across the seam as VTK's do")
check(data.GetNumberOfPoints() == sphere.GetDataInformation().GetNumberOfPoints(), "no split: no copies")

cylinder = Cylinder(Resolution=32, Capping=0)
cmap = TxkTextureMapToCylinder(Input=cylinder, ComputeJacobian=1)  # noqa: F821
cmap.UpdatePipeline()
data = servermanager.Fetch(cmap)
check(widest_cell_u_range(data) <= 0.5, "cylinder map: no cell spans the seam")
check(data.GetPointData().GetArray("TCoordsJacobian").GetNumberOfComponents() == 6, "cylinder Jacobian output")

two = TxkTwoStageTextureMap(Input=sphere, IntermediateSurface="Cylinder", Projection="Centroid Ray")  # noqa: F821
two.UpdatePipeline()
check(servermanager.Fetch(two).GetPointData().GetTCoords() is not None, "two-stage map gives TCoords")

texture = TxkImageReader(FileName=os.path.join(DATA, "Textures", "uv-grid.png"))  # noqa: F821
applied = TxkApplyTexture(Input=split, Texture=texture, FilterMethod="Trilinear (option 4)")  # noqa: F821
applied.UpdatePipeline()
colors = servermanager.Fetch(applied).GetPointData().GetArray("TextureColor")
check(colors is not None and colors.GetNumberOfComponents() == 3, "apply texture samples 3 channels per point")
values = vtk_to_numpy(colors)
check(values.min() >= 0.0 and values.max() <= 1.0 and values.std() > 0.05, "sampled colours vary within [0, 1]")
print("all checks passed")
