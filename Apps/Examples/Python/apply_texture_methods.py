"""Apply an image texture to a mesh with each Texkit mapping method, filtered by Texkit, and render.

    xvfb-run -a pvpython Apps/Examples/Python/apply_texture_methods.py build/lib/Texkit/Texkit.so out.png

Four copies of the Wuson (from Debian's assimp-testmodels), seen from its side; top row:
least-squares plane, automatic cylinder; bottom row: sphere about the area-weighted centroid,
two-stage box. Each gets texture
coordinates from its map and is then coloured by TxkApplyTexture, which samples the texture on
the CPU (trilinear, footprint from the mesh's 1-ring) into a colour array that ParaView shows as
is, so the picture is the same on every machine.
Optional: --baseline PNG compares the picture with a baseline and exits 1 when they differ.
"""
import os
import sys

from paraview import simple as pv

from baseline_check import baseline_argument, exit_unless_matches  # beside this script

plugin, picture = sys.argv[1], sys.argv[2]
pv.LoadPlugin(plugin, ns=globals())
here = os.path.dirname(os.path.abspath(__file__))
texture_file = os.path.join(here, "..", "..", "..", "Data", "Textures", "uv-grid.png")

mesh = pv.PLYReader(FileNames=["/usr/share/assimp/models/PLY/Wuson.ply"])
# Merge the PLY's duplicated seam points first (Loop subdivision pulls unmerged ones apart), then
# subdivide twice: 56 k points to sample the texture at, instead of 3.7 k.
fine = pv.LoopSubdivision(Input=pv.Triangulate(Input=pv.Clean(Input=mesh)), NumberofSubdivisions=2)
texture = TxkImageReader(FileName=texture_file)  # noqa: F821 (defined by LoadPlugin)

maps = [
    TxkTextureMapToPlane(Input=fine, PlaneMode="Least Squares"),  # noqa: F821
    TxkTextureMapToCylinder(Input=fine, AutomaticFrame=1),  # noqa: F821
    TxkTextureMapToSphere(Input=fine, AutomaticCenter="Area-Weighted Centroid"),  # noqa: F821
    TxkTwoStageTextureMap(Input=fine, IntermediateSurface="Box",  # noqa: F821
                          Projection="Intermediate Normal"),
]
view = pv.CreateView("RenderView")
view.OrientationAxesVisibility = 0
view.Background = [1.0, 1.0, 1.0]
try:
    view.UseColorPaletteForBackground = 0  # ParaView >= 5.10 otherwise uses the palette's colour
except AttributeError:
    pass
for k, mapped in enumerate(maps):
    colored = TxkApplyTexture(Input=mapped, Texture=texture,  # noqa: F821
                              FilterMethod="Trilinear (option 4)", FootprintSource="Mesh 1-ring",
                              OutputEncoding="sRGB 8-bit")
    moved = pv.Transform(Input=colored)
    moved.Transform.Translate = [0.0, -1.9 * (k // 2), 3.6 * (k % 2)]  # the Wuson is 3.2 long in z
    display = pv.Show(moved, view)
    display.ColorArrayName = ["POINTS", "TextureColor"]
    display.MapScalars = 0  # the colours are already sRGB bytes
    display.Ambient = 1.0    # unlit: the picture shows the sampled texture itself
    display.Diffuse = 0.0

view.ViewSize = [800, 420]
pv.Render(view)  # the first render resets the camera: place it afterwards
view.CameraPosition = [-12.0, -0.2, 1.8]  # from -x, so that the copies read left to right
view.CameraFocalPoint = [0.0, -0.2, 1.8]
view.CameraViewUp = [0.0, 1.0, 0.0]
view.CameraParallelProjection = 1
view.CameraParallelScale = 1.95
pv.SaveScreenshot(picture, view, ImageResolution=[800, 420])
print("wrote", picture)
pv.Delete(view)  # close the window now: left to interpreter exit, it ends in an X error
del view

baseline = baseline_argument()
if baseline:
    exit_unless_matches(picture, baseline)
