"""The plugin's bump, normal and displacement map proxies from pvpython, on a textured sphere."""
import os
import sys

import numpy as np
from paraview import servermanager
from paraview.simple import LoadPlugin, Sphere, TrivialProducer
from vtkmodules.util.numpy_support import numpy_to_vtk, vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkImageData

LoadPlugin(sys.argv[1], ns=globals())
DATA = os.environ["TEXKIT_DATA_DIR"]


def check(condition, what):
    if not condition:
        print("FAILED:", what)
        sys.exit(1)
    print("ok:", what)


sphere = Sphere(ThetaResolution=64, PhiResolution=32, Radius=0.5)
textured = TxkTextureMapToSphere(Input=sphere)  # noqa: F821 (defined by LoadPlugin)
image = TxkImageReader(FileName=os.path.join(DATA, "Textures", "uv-grid.png"))  # noqa: F821
before = servermanager.Fetch(textured)
radial = vtk_to_numpy(before.GetPoints().GetData()) / 0.5

# Displacement outwards by 0.1 times the first channel (MidLevel 0): every point stays on its ray,
# at radius 0.5 + Displacement, and the texture's dark grid lines move less than the bright squares.
displaced = TxkDisplacementMap(Input=textured, Texture=image, Scale=0.1, MidLevel=0.0)  # noqa: F821
displaced.UpdatePipeline()
out = servermanager.Fetch(displaced)
points = vtk_to_numpy(out.GetPoints().GetData())
offset = vtk_to_numpy(out.GetPointData().GetArray("Displacement"))
radius = np.linalg.norm(points, axis=1)
check(out.GetNumberOfPoints() == before.GetNumberOfPoints(), "displacement keeps every point")
check(np.allclose(radius, 0.5 + offset, atol=1e-5), "each point moved by its Displacement along the normal")
check(np.allclose(points / radius[:, None], radial, atol=1e-5), "points moved along their rays")
check(offset.min() >= 0.0 and offset.max() <= 0.1 + 1e-6 and np.ptp(offset) > 0.02,
      "offsets in [0, Scale] and varying (%.3f to %.3f)" % (offset.min(), offset.max()))

# Bump and normal maps replace the normals with unit normals that differ from the sphere's but stay
# on its outside, and leave the points where they were. The normal map is a constant tilt of 30
# degrees towards +u (RGB (0.75, 0.5, 0.933)), so every normal with a tangent frame (all but the
# poles) turns by exactly 30 degrees.
tilt = vtkImageData()
tilt.SetDimensions(8, 8, 1)
rgb = numpy_to_vtk(np.tile(np.array([0.75, 0.5, 0.5 + 0.5 * np.sqrt(0.75)], dtype=np.float32), (64, 1)), deep=1)
tilt.GetPointData().SetScalars(rgb)
normal_map = TrivialProducer()
normal_map.GetClientSideObject().SetOutput(tilt)
normals_in = vtk_to_numpy(before.GetPointData().GetNormals())
for mode, texture in (("Height (bump map)", image), ("Normal map", normal_map)):
    bumped = TxkBumpMap(Input=textured, Texture=texture, Mode=mode, Scale=0.01)  # noqa: F821
    bumped.UpdatePipeline()
    out = servermanager.Fetch(bumped)
    normals = vtk_to_numpy(out.GetPointData().GetNormals())
    check(out.GetPointData().GetNormals().GetName() == "Normals", "%s: the output normals are 'Normals'" % mode)
    check(np.allclose(vtk_to_numpy(out.GetPoints().GetData()), vtk_to_numpy(before.GetPoints().GetData())),
          "%s: points unchanged" % mode)
    check(np.allclose(np.linalg.norm(normals, axis=1), 1.0, atol=1e-5), "%s: unit normals" % mode)
    cosines = (normals * normals_in).sum(axis=1)
    check(cosines.min() > 0.0 and cosines.min() < 0.999,
          "%s: perturbed (largest tilt %.1f degrees), never turned inside"
          % (mode, np.degrees(np.arccos(cosines.min()))))
    if mode == "Normal map":
        away = np.abs(radial[:, 2]) < 0.95
        check(np.allclose(cosines[away], np.sqrt(0.75), atol=1e-5),
              "Normal map: every normal away from the poles turned by 30 degrees")

# A surface without texture coordinates: one error (printed) and an empty output.
untextured = TxkBumpMap(Input=sphere, Texture=image)  # noqa: F821
untextured.UpdatePipeline()
check(untextured.GetDataInformation().GetNumberOfPoints() == 0, "no texture coordinates: empty output")
print("surface detail proxies: all checks passed")
