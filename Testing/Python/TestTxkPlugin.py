"""Load the Texkit ParaView plugin in pvpython and run its reader and plane map as proxies."""
import os
import subprocess
import sys

from paraview import servermanager
from paraview.simple import LoadPlugin, Sphere

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

plugin = sys.argv[1]
DATA = os.environ["TEXKIT_DATA_DIR"]
TEMP = os.environ["TEXKIT_TEST_TEMP_DIR"]


def check(condition, what):
    if not condition:
        print("FAILED:", what)
        sys.exit(1)
    print("ok:", what)


LoadPlugin(plugin, ns=globals())
check("TxkTextureMapToPlane" in globals() and "TxkImageReader" in globals(), "plugin exposes its proxies")

# The reader is registered for its extensions (ParaView offers it beside its own readers).
texture = os.path.join(DATA, "Textures", "uv-grid.png")
factory = servermanager.vtkSMProxyManager.GetProxyManager().GetReaderFactory()
for ext in ("png", "exr", "hdr", "tif", "jpg"):
    name = os.path.join(TEMP, "plugin-texture." + ext)
    subprocess.run(["oiiotool", texture, "-o", name], check=True)  # oiiotool: package openimageio-tools
    offered = factory.GetPossibleReaders(name, servermanager.ActiveConnection.Session)
    names = [offered.GetString(k) for k in range(offered.GetNumberOfStrings())]
    check("TxkImageReader" in names, "the reader factory offers TxkImageReader for " + name)
reader = TxkImageReader(FileName=texture)  # noqa: F821 (defined by LoadPlugin)
reader.UpdatePipeline()
info = reader.GetDataInformation()
check(info.GetNumberOfPoints() == 256 * 256, "reader proxy reads 256 x 256 pixels")
image = servermanager.Fetch(reader)
check(image.GetFieldData().GetArray("IsSRGB").GetValue(0) == 1, "the PNG's colour space travels as field data")

sphere = Sphere(ThetaResolution=24, PhiResolution=12)
plane = TxkTextureMapToPlane(Input=sphere)  # noqa: F821 (defined by LoadPlugin)
check(list(plane.AxisI) == [1.0, 0.0, 0.0] and list(plane.AxisJ) == [0.0, 1.0, 0.0], "default axes")
plane.Origin = [-1.0, -1.0, 0.0]
plane.AxisI = [2.0, 0.0, 0.0]
plane.AxisJ = [0.0, 2.0, 0.0]
plane.OutputPrecision = "Double"
plane.UpdatePipeline()
data = servermanager.Fetch(plane)
points = vtk_to_numpy(data.GetPoints().GetData()).astype(np.float64)
tcoords = vtk_to_numpy(data.GetPointData().GetTCoords())
check(tcoords.dtype == np.float64, "OutputPrecision=Double gives doubles")
check(np.abs(tcoords[:, 0] - (points[:, 0] + 1.0) / 2.0).max() < 1e-12
      and np.abs(tcoords[:, 1] - (points[:, 1] + 1.0) / 2.0).max() < 1e-12, "proxy output matches the formula")
print("all checks passed")
