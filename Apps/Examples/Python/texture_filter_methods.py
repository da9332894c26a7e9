"""Texture filtering side by side: a checkerboard floor running to the horizon, sampled by
TxkApplyTexture with point, bilinear, trilinear, anisotropic and EWA filtering.

    xvfb-run -a pvpython Apps/Examples/Python/texture_filter_methods.py build/lib/Texkit/Texkit.so out.png

Each panel is a grid of points that stand for the pixels of a camera looking over an infinite
floor textured with Data/Textures/uv-grid.png (repeated): the Calculator gives every point the
texture coordinates of the floor point seen through it, so a point near the top sees a long strip
of floor, narrow across and long in depth. TxkApplyTexture samples the texture once per point with
its footprint from the mesh's 1-ring (the uv spread to the neighbouring points, i.e. one pixel's
footprint), and the colours are shown as they are. Point and bilinear sampling ignore the
footprint and alias into moire towards the horizon; trilinear blurs it away isotropically (grey
and soft across, too); anisotropic and EWA average along the long axis only and keep the
checks sharp across.
Optional: --baseline PNG compares the picture with a baseline and exits 1 when they differ.
"""
import os
import sys

from paraview import simple as pv

from baseline_check import baseline_argument, exit_unless_matches  # beside this script

plugin, picture = sys.argv[1], sys.argv[2]
pv.LoadPlugin(plugin, ns=globals())
here = os.path.dirname(os.path.abspath(__file__))
texture = TxkImageReader(FileName=os.path.join(here, "..", "..", "..", "Data", "Textures", "uv-grid.png"))  # noqa: F821

# The screen: x in [-1, 1] across, y in [0, 1] from the bottom to just below the horizon,
# 300 x 150 points (one per pixel of the picture below).
screen = pv.Plane(Origin=[-1, 0, 0], Point1=[1, 0, 0], Point2=[-1, 1, 0], XResolution=299, YResolution=149)
# A camera 1 above the floor: the screen row y sees the floor at depth 1 / (1.03 - y), from 1 to 33;
# the texture repeats every half unit of floor.
floor = pv.Calculator(Input=screen, ResultArrayName="FloorUV", ResultTCoords=1,
                      Function="(2*coordsX/(1.03-coordsY))*iHat + (2/(1.03-coordsY))*jHat")

methods = ["Point", "Bilinear", "Trilinear (option 4)", "Anisotropic", "EWA"]
labels = ["point", "bilinear", "trilinear", "anisotropic", "EWA"]
view = pv.CreateView("RenderView")
view.OrientationAxesVisibility = 0
view.Background = [1.0, 1.0, 1.0]
try:
    view.UseColorPaletteForBackground = 0  # ParaView >= 5.10 otherwise uses the palette's colour
except AttributeError:
    pass
for k, (method, label) in enumerate(zip(methods, labels)):
    colored = TxkApplyTexture(Input=floor, Texture=texture, FilterMethod=method,  # noqa: F821
                              FootprintSource="Mesh 1-ring", MaxAnisotropy=16,
                              OutputEncoding="sRGB 8-bit")
    moved = pv.Transform(Input=colored)
    moved.Transform.Translate = [2.08 * k, 0.0, 0.0]
    display = pv.Show(moved, view)
    display.ColorArrayName = ["POINTS", "TextureColor"]
    display.MapScalars = 0  # the colours are already sRGB bytes
    display.Ambient = 1.0   # unlit: the picture shows the sampled texture itself
    display.Diffuse = 0.0
    text = pv.Transform(Input=pv.a3DText(Text=label))
    text.Transform.Translate = [2.08 * k - 0.036 * len(label), -0.16, 0.0]  # centred below
    text.Transform.Scale = [0.11, 0.11, 0.11]
    text_display = pv.Show(text, view)
    text_display.AmbientColor = text_display.DiffuseColor = [0.0, 0.0, 0.0]

width, height = 1600, 200
view.ViewSize = [width, height]
pv.Render(view)  # the first render resets the camera: place it afterwards
centre = [2.08 * 2, 0.42, 0.0]
view.CameraPosition = [centre[0], centre[1], 10.0]
view.CameraFocalPoint = centre
view.CameraViewUp = [0.0, 1.0, 0.0]
view.CameraParallelProjection = 1
view.CameraParallelScale = 0.62  # half the picture's height in world units
pv.SaveScreenshot(picture, view, ImageResolution=[width, height])
print("wrote", picture)
pv.Delete(view)  # close the window now: left to interpreter exit, it ends in an X error
del view

baseline = baseline_argument()
if baseline:
    exit_unless_matches(picture, baseline)
