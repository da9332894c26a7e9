"""The procedural-texture proxies from pvpython: textures as proxy-list properties, the source and the
apply filter against the plain VTK classes, texture edits re-executing, and bad input."""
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
check("TxkSolidTextureSource" in globals() and "TxkApplySolidTexture" in globals(),
      "plugin exposes the procedural proxies")

# --- sampling a texture into a 2D image
source = TxkSolidTextureSource()  # noqa: F821 (defined by LoadPlugin)
check(source.Texture.GetXMLName() == "ProceduralTexture", "default texture proxy is ProceduralTexture")
source.Texture.Pattern = "Wood"
source.Texture.Seed = 3
source.WholeExtent = [0, 31, 0, 31, 0, 0]
source.Spacing = [0.01, 0.01, 1.0]  # rings 0.1 apart: 10 pixels per ring, resolved
source.Origin = [0.1, 0.2, 0.1]
source.UpdatePipeline()
image = servermanager.Fetch(source)
check(image.GetNumberOfPoints() == 32 * 32, "source makes a 32 x 32 image")
pv_rgba = vtk_to_numpy(image.GetPointData().GetScalars())

reference_texture = txk.vtkTxkProceduralTexture()
reference_texture.SetPatternToWood()
reference_texture.SetSeed(3)
reference = txk.vtkTxkSolidTextureSource()
reference.SetTexture(reference_texture)
reference.SetWholeExtent(0, 31, 0, 31, 0, 0)
reference.SetSpacing(0.01, 0.01, 1.0)
reference.SetOrigin(0.1, 0.2, 0.1)
reference.Update()
ref_rgba = vtk_to_numpy(reference.GetOutput().GetPointData().GetScalars())
check(np.array_equal(pv_rgba, ref_rgba), "proxy image equals the VTK class's image")
spread = pv_rgba[:, :3].astype(float).std(axis=0).min()
check(spread > 5, "wood image shows rings (per-channel std >= %.1f)" % spread)

# A texture property edit re-executes the source (the texture's MTime is the source's).
source.Texture.Seed = 4
source.UpdatePipeline()
changed = vtk_to_numpy(servermanager.Fetch(source).GetPointData().GetScalars())
check(not np.array_equal(changed, pv_rgba), "changing the texture's Seed changes the image")

# Switching the proxy-list property to a hypertexture.
source.Texture = "Hypertexture"
source.Texture.Preset = "Fire"
source.OutputMode = "Scalar Float"
source.WholeExtent = [0, 15, 0, 15, 0, 15]
source.Origin = [-1.0, -1.0, -1.0]
source.Spacing = [2.0 / 15] * 3
source.UpdatePipeline()
density = vtk_to_numpy(servermanager.Fetch(source).GetPointData().GetScalars())
check(density.shape == (16 ** 3,) and density.min() >= 0.0 and density.max() <= 1.0,
      "fire density in [0, 1] (max %.3f)" % density.max())
check(density.max() > 0.5 and (density == 0).sum() > 0, "fire ball has a dense core and empty corners")

# --- colouring a mesh
sphere = Sphere(ThetaResolution=48, PhiResolution=24, Radius=1.0)
apply = TxkApplySolidTexture(Input=sphere)  # noqa: F821
apply.Texture.Pattern = "Marble"
apply.FootprintMode = "None"
apply.UpdatePipeline()
mesh = servermanager.Fetch(apply)
colors = mesh.GetPointData().GetArray("SolidTextureColor")
check(colors is not None and colors.GetNumberOfComponents() == 4
      and colors.GetNumberOfTuples() == mesh.GetNumberOfPoints(), "apply adds SolidTextureColor RGBA")

direct = txk.vtkTxkApplySolidTexture()
direct_texture = txk.vtkTxkProceduralTexture()
direct.SetTexture(direct_texture)
direct.SetFootprintModeToNone()
bare = servermanager.Fetch(sphere)
direct.SetInputData(bare)
direct.Update()
check(np.array_equal(vtk_to_numpy(colors),
                     vtk_to_numpy(direct.GetOutput().GetPointData().GetArray("SolidTextureColor"))),
      "proxy colours equal the VTK class's colours")

apply.OutputArrayName = "Marble"
apply.UpdatePipeline()
renamed = servermanager.Fetch(apply).GetPointData()
check(renamed.GetArray("Marble") is not None and renamed.GetArray("SolidTextureColor") is None,
      "OutputArrayName renames the colour array")
apply.OutputArrayName = "SolidTextureColor"
source.OutputArrayName = "Density"
source.UpdatePipeline()
check(servermanager.Fetch(source).GetPointData().GetScalars().GetName() == "Density",
      "the source's OutputArrayName names its scalars")

# Bad input through the proxy: one error (printed) and an empty output.
apply.Texture.Octaves = 0
apply.UpdatePipeline()
check(servermanager.Fetch(apply).GetNumberOfPoints() == 0, "Octaves 0 gives an empty output")
apply.Texture.Octaves = 5
apply.UpdatePipeline()
check(servermanager.Fetch(apply).GetNumberOfPoints() == mesh.GetNumberOfPoints(), "valid again after the fix")
print("all procedural plugin checks passed")
