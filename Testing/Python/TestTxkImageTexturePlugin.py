"""The image solid texture proxy from pvpython: an image source (a procedural wood sampled into a
16^3 RGBA image) as the Image of an ImageSolidTexture chosen on TxkApplySolidTexture, against the
plain VTK classes, and a source edit reaching the colours."""
import sys

from paraview import servermanager
from paraview.simple import LoadPlugin, Sphere

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

import txk

plugin = sys.argv[1]


def check(condition, what):
    if not condition:
        print("FAILED:", what)
        sys.exit(1)
    print("ok:", what)


LoadPlugin(plugin, ns=globals())

wood = TxkSolidTextureSource()  # noqa: F821 (defined by LoadPlugin)
wood.Texture.Pattern = "Wood"
wood.Texture.TextureScaleAndOrigin = [0.1, 0.0, 0.0, 0.0]  # rings 1 apart: 7.5 samples per ring
wood.WholeExtent = [0, 15, 0, 15, 0, 15]
wood.Origin = [-1.0, -1.0, -1.0]
wood.Spacing = [2.0 / 15] * 3

sphere = Sphere(ThetaResolution=32, PhiResolution=16, Radius=0.9)
apply = TxkApplySolidTexture(Input=sphere)  # noqa: F821
apply.Texture = "Image Solid Texture"  # the list shows labels
check(apply.Texture.GetXMLName() == "ImageSolidTexture", "ImageSolidTexture is on the Texture list")
apply.Texture.Image = wood
apply.Texture.Wrap = "Clamp"
apply.FootprintMode = "None"
apply.UpdatePipeline()
mesh = servermanager.Fetch(apply)
colors = mesh.GetPointData().GetArray("SolidTextureColor")
check(colors is not None and colors.GetNumberOfTuples() == mesh.GetNumberOfPoints() > 0,
      "apply with the image texture adds SolidTextureColor")
pv_colors = vtk_to_numpy(colors).astype(int)
check(pv_colors[:, :3].std(axis=0).min() > 3, "the colours vary (rings of the acquired wood)")

# The same with the VTK classes.
reference_wood = txk.vtkTxkProceduralTexture()
reference_wood.SetPatternToWood()
reference_wood.SetTextureTransformToScale(0.1, 0.0, 0.0, 0.0)
acquire = txk.vtkTxkSolidTextureSource()
acquire.SetTexture(reference_wood)
acquire.SetWholeExtent(0, 15, 0, 15, 0, 15)
acquire.SetOrigin(-1.0, -1.0, -1.0)
acquire.SetSpacing(2.0 / 15, 2.0 / 15, 2.0 / 15)
acquire.Update()
texture = txk.vtkTxkImageSolidTexture()
texture.SetImage(acquire.GetOutput())
texture.SetWrap(txk.vtkTxkImageSolidTexture.CLAMP)
direct = txk.vtkTxkApplySolidTexture()
direct.SetTexture(texture)
direct.SetFootprintModeToNone()
direct.SetInputData(servermanager.Fetch(sphere))
direct.Update()
ref_colors = vtk_to_numpy(direct.GetOutput().GetPointData().GetArray("SolidTextureColor")).astype(int)
check(np.array_equal(pv_colors, ref_colors), "proxy colours equal the VTK classes' colours")

# Editing the image source re-executes the filter with the new image.
wood.Texture.Seed = 5  # only the upstream source changes: the texture follows its MTime
apply.UpdatePipeline()
changed = vtk_to_numpy(servermanager.Fetch(apply).GetPointData().GetArray("SolidTextureColor"))
check(not np.array_equal(changed.astype(int), pv_colors), "a new wood seed changes the colours")
print("all image texture plugin checks passed")
