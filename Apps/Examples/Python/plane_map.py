"""Texture-map a real mesh with Texkit's plane map in ParaView and save a picture.

    xvfb-run -a pvpython Apps/Examples/Python/plane_map.py build/lib/Texkit/Texkit.so out.png

Optional: --baseline PNG compares the picture with a baseline and exits 1 when they differ.
"""
import os
import sys

from paraview.simple import (CreateTexture, GetActiveViewOrCreate, LoadPlugin, PLYReader, SaveScreenshot,
                             Show)

from baseline_check import baseline_argument, exit_unless_matches  # beside this script

plugin, picture = sys.argv[1], sys.argv[2]
LoadPlugin(plugin, ns=globals())

mesh = PLYReader(FileNames=["/usr/share/assimp/models/PLY/Wuson.ply"])  # from assimp-testmodels
mesh.UpdatePipeline()
(xmin, xmax), (ymin, ymax), (zmin, zmax) = (mesh.GetDataInformation().GetBounds()[k:k + 2]
                                             for k in (0, 2, 4))
# The side of the bounding box (z across, y up) carries the texture once.
mapped = TxkTextureMapToPlane(Input=mesh, Origin=[xmin, ymin, zmin],  # noqa: F821 (from LoadPlugin)
                              AxisI=[0, 0, zmax - zmin], AxisJ=[0, ymax - ymin, 0])
mapped.UpdatePipeline()
u_range = mapped.PointData["TCoords"].GetRange(0)
print("u in [%.3f, %.3f]" % u_range)

view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [480, 360]
display = Show(mapped, view)
texture = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "Data", "Textures", "uv-grid.png")
display.Texture = CreateTexture(texture)
view.CameraPosition = [6, 2, 0]
view.CameraFocalPoint = [0, 0.75, 0]
view.CameraViewUp = [0, 1, 0]
SaveScreenshot(picture, view, ImageResolution=[480, 360])
print("wrote", picture)

baseline = baseline_argument()
if baseline:
    exit_unless_matches(picture, baseline)
