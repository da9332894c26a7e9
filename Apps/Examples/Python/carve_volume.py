"""Carve the Shepp-Logan head phantom out of procedural wood, cut it open with a plane, and
volume render it in ParaView.

    xvfb-run -a pvpython Apps/Examples/Python/carve_volume.py build/lib/Texkit/Texkit.so out.png

TxkCarveVolume turns the phantom's density into an RGBA volume: colour from the wood solid texture
at each voxel, opacity from the density, and nothing where the plane's negative side (x < 0, the
viewer's half) is cut away. ParaView shows the RGBA as it is (Map Scalars off) through the
ray caster: the cut opens the skull's wooden shell (the brain is left clear) and shows the small
ellipsoids inside, the wood's rings running through all of them.
Optional: --baseline PNG compares the picture with a baseline and exits 1 when they differ.
"""
import sys

from paraview import simple as pv

from baseline_check import baseline_argument, exit_unless_matches  # beside this script

plugin, picture = sys.argv[1], sys.argv[2]
pv.LoadPlugin(plugin, ns=globals())

# 64^3 voxels over [-100, 100]^3 mm, each the mean of 4^3 sub-samples: the ellipsoids' edges
# are partial-volume ramps, not voxel steps, so the shading normals are smooth.
phantom = TxkSheppLoganPhantom(WholeExtent=[0, 63, 0, 63, 0, 63], Scale=100.0,  # noqa: F821
                               Variant="Yu-Ye-Wang", SamplesPerAxis=4)

carve = TxkCarveVolume(Input=phantom)  # noqa: F821
carve.SolidTexture = "Procedural Texture"
wood = carve.SolidTexture
wood.Pattern = "Wood"
wood.TextureScaleAndOrigin = [0.01, 0.0, 0.0, 0.0]  # one texture unit = 100 mm
wood.WoodCenter = [-0.35, -0.45, 0.0]                # a trunk behind the left ear, slightly tilted
wood.WoodAxis = [0.12, 0.08, 1.0]
wood.RingSpacing = 0.1                               # rings 10 mm apart
wood.Seed = 7
wood.Grain = 0.0  # the grain's 2.5 mm period is finer than the 3 mm voxels: it would alias
wood.ColorPoints = [0.0, 0.30, 0.15, 0.055, 1.0,   # t, linear r, g, b, a: late wood mid-brown ...
                    0.3, 0.48, 0.28, 0.11, 1.0,
                    0.75, 0.66, 0.45, 0.22, 1.0,
                    1.0, 0.74, 0.54, 0.29, 1.0]  # ... early wood pale
carve.OpacityFunction = "PiecewiseFunction"
# Density -> opacity: empty space and the brain (0.2) clear, the skull (1.0) and the small
# ellipsoids (0.3) inside opaque: a hollow wooden skull with its inner bodies.
carve.OpacityFunction.Points = [0.25, 0.0, 0.5, 0.0, 0.29, 0.6, 0.5, 0.0, 0.7, 1.0, 0.5, 0.0]
carve.CarvingFunction = "Plane"
carve.CarvingFunction.Origin = [0.0, 0.0, 0.0]
carve.CarvingFunction.Normal = [1.0, 0.0, 0.0]  # keeps x >= 0
carve.UpdatePipeline()
carve.UpdatePropertyInformation()
print("texture evaluated at %d of %d voxels (%d visible)" % (
    carve.GetPropertyValue("NumberOfEvaluatedVoxels"), carve.GetPropertyValue("NumberOfVoxels"),
    carve.GetPropertyValue("NumberOfVisibleVoxels")))

view = pv.CreateView("RenderView")
view.OrientationAxesVisibility = 0
view.Background = [1.0, 1.0, 1.0]
try:
    view.UseColorPaletteForBackground = 0  # ParaView >= 5.10 otherwise uses the palette's colour
except AttributeError:
    pass
display = pv.Show(carve, view)
display.SetRepresentationType("Volume")
display.ColorArrayName = ["POINTS", "RGBA"]
display.MapScalars = 0              # RGB straight from the volume (dependent components) ...
display.MultiComponentsMapping = 1  # ... and alpha through ...
alpha = pv.GetOpacityTransferFunction("RGBA")
alpha.Points = [0.0, 0.0, 0.5, 0.0, 255.0, 1.0, 0.5, 0.0]  # ... an identity ramp
# Shaded, so that the shell and the bodies read in 3D. ParaView renders RGBA volumes with VTK 9.2's
# GPU ray caster (its CPU one takes no RGBA here), which shades by the gradient of the red
# component: the rings look slightly embossed.
display.Shade = 1

view.ViewSize = [480, 480]
pv.Render(view)
view.CameraFocalPoint = [0.0, 0.0, 0.0]
view.CameraPosition = [-300.0, -330.0, 170.0]  # in front, from the cut side
view.CameraViewUp = [0.0, 0.0, 1.0]
view.CameraViewAngle = 30.0
pv.SaveScreenshot(picture, view, ImageResolution=[480, 480])
print("wrote", picture)
pv.Delete(view)  # close the window now: left to interpreter exit, it ends in an X error
del view

baseline = baseline_argument()
if baseline:
    exit_unless_matches(picture, baseline)
