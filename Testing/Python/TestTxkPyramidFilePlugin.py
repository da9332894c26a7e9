"""The TxkApplyTexture proxy's PyramidFileName: a pyramid stored in a .tx file (made here by maketx)
gives the values of the pyramid built in memory from the same image, and the file's own levels are
really the ones used.

A 64 x 32 float image of uniform noise (oiiotool) is the texture. maketx's box filter makes each
parent the mean of its 4 children, which is Texkit's rule for even sides, so the stored levels
equal the built ones up to float rounding of the means (relative 2^-24 per level, 6 levels) and the
sampler's weights are the same: values stay within a few 1e-7 of each other, so TOLERANCE = 1e-5 is
a generous bound that any other level rule breaks by orders of magnitude. A second .tx made with a
Gaussian filter must change the mip-mapped values (its levels are not Texkit's) while level-0
bilinear stays equal (level 0 is the image either way).
"""
import os
import subprocess
import sys

import numpy as np
from paraview import servermanager
from paraview.simple import LoadPlugin, ProgrammableSource
from vtkmodules.util.numpy_support import vtk_to_numpy

plugin = sys.argv[1]
TEMP = os.environ["TEXKIT_TEST_TEMP_DIR"]
TOLERANCE = 1e-5


def check(condition, what):
    if not condition:
        print("FAILED:", what)
        sys.exit(1)
    print("ok:", what)


LoadPlugin(plugin, ns=globals())
source = os.path.join(TEMP, "pyramid-plugin-source.exr")
box = os.path.join(TEMP, "pyramid-plugin-box.tx")
gaussian = os.path.join(TEMP, "pyramid-plugin-gaussian.tx")
# oiiotool and maketx: Debian package openimageio-tools.
subprocess.run(["oiiotool", "--pattern", "noise:type=uniform:min=0:max=1:seed=7", "64x32", "3",
                "-d", "float", "-o", source], check=True)
subprocess.run(["maketx", source, "-d", "float", "--filter", "box", "--tile", "16", "16", "-o", box],
               check=True)
subprocess.run(["maketx", source, "-d", "float", "--filter", "gaussian", "--tile", "16", "16",
                "-o", gaussian], check=True)

# Sample points: uv anywhere in [-1, 2]^2 (Repeat), footprints from 1/4 texel to the whole texture
# in random directions, so that every level and the anisotropic paths are used.
points = ProgrammableSource(OutputDataSetType="vtkPolyData")
points.Script = """
import numpy as np
from vtkmodules.vtkCommonCore import vtkPoints
from vtkmodules.vtkCommonDataModel import vtkCellArray
from vtkmodules.util.numpy_support import numpy_to_vtk
rng = np.random.default_rng(11)
n = 2000
uv = rng.uniform(-1.0, 2.0, (n, 2))
size = 2.0 ** rng.uniform(-2.0, 6.0, n) / 64.0           # footprint in uv (64 texels wide)
angle = rng.uniform(0.0, np.pi, n)
aspect = 2.0 ** rng.uniform(0.0, 3.0, n)
dx = np.stack([size * np.cos(angle), size * np.sin(angle)], axis=1)
dy = np.stack([-size * np.sin(angle), size * np.cos(angle)], axis=1) / aspect[:, None]
out = self.GetOutput()
pts = vtkPoints()
pts.SetData(numpy_to_vtk(np.column_stack([uv, np.zeros(n)]), deep=1))
out.SetPoints(pts)
verts = vtkCellArray()
for i in range(n):
    verts.InsertNextCell(1)
    verts.InsertCellPoint(i)
out.SetVerts(verts)
for name, values in (("TCoords", uv), ("dUVdx", dx), ("dUVdy", dy)):
    array = numpy_to_vtk(np.ascontiguousarray(values), deep=1)
    array.SetName(name)
    out.GetPointData().AddArray(array)
out.GetPointData().SetActiveTCoords("TCoords")
"""
reader = TxkImageReader(FileName=source)  # noqa: F821 (defined by LoadPlugin)


def sample(method, pyramid_file):
    apply = TxkApplyTexture(Input=points, FilterMethod=method,  # noqa: F821
                            FootprintSource="Derivative arrays", TextureColorSpace="Linear")
    if pyramid_file:
        apply.PyramidFileName = pyramid_file
    else:
        apply.Texture = reader
    apply.UpdatePipeline()
    data = servermanager.Fetch(apply)
    fd = data.GetFieldData()
    values = vtk_to_numpy(data.GetPointData().GetArray("TextureColor")).astype(np.float64)
    return values, fd.GetAbstractArray("TexturePyramidSource").GetValue(0), \
        fd.GetArray("TextureLevels").GetValue(0)


methods = ("Mip nearest level, point (option 1)", "Trilinear (option 4)", "Anisotropic", "EWA")
for method in methods:
    built, built_source, levels = sample(method, "")
    stored, stored_source, stored_levels = sample(method, box)
    check(built_source == "built" and stored_source == "file", method + ": field data says where the pyramid came from")
    check(levels == 7 and stored_levels == 7, method + ": 64 x 32 has 7 levels either way")
    check(np.isfinite(stored).all() and stored.shape == (2000, 3), method + ": 2000 finite RGB samples")
    difference = np.abs(stored - built).max()
    check(difference < TOLERANCE, "%s: .tx (box) and built pyramid agree, max |diff| %.2e" % (method, difference))
    other, _, _ = sample(method, gaussian)
    changed = np.abs(other - built).max()
    check(changed > 100 * TOLERANCE, "%s: a Gaussian-filtered .tx changes the values (max |diff| %.3f)" % (method, changed))

level0_built, _, _ = sample("Bilinear", "")
level0_gaussian, _, _ = sample("Bilinear", gaussian)
check(np.abs(level0_gaussian - level0_built).max() < TOLERANCE, "level-0 bilinear is the image with either file")
print("all checks passed")
