"""The plugin's carving proxies from pvpython: the phantom, Txk Carve Volume and Txk Carve Surface,
each against the VTK classes of the 'txk' package run with the same parameters."""
import sys

import numpy as np
from paraview import servermanager
from paraview.simple import Calculator, LoadPlugin
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkCommonDataModel import vtkPiecewiseFunction, vtkPlane

import txk

LoadPlugin(sys.argv[1], ns=globals())


def check(condition, what):
    if not condition:
        print("FAILED:", what)
        sys.exit(1)
    print("ok:", what)


# ---- the phantom: proxy output equals the VTK class; densities at known voxels ----
phantom = TxkSheppLoganPhantom(WholeExtent=[0, 32, 0, 32, 0, 32], Scale=100.0, Variant="Yu-Ye-Wang")  # noqa: F821
phantom.UpdatePipeline()
image = servermanager.Fetch(phantom)
density = vtk_to_numpy(image.GetPointData().GetScalars()).reshape(33, 33, 33)  # [z, y, x]
reference = txk.vtkTxkSheppLoganSource()
reference.SetWholeExtent(0, 32, 0, 32, 0, 32)
reference.SetScale(100.0)
reference.SetVariantToYuYeWang()
reference.Update()
check(np.array_equal(density.ravel(), vtk_to_numpy(reference.GetOutput().GetPointData().GetScalars())),
      "phantom proxy = vtkTxkSheppLoganSource")
check(image.GetBounds() == (-100.0, 100.0, -100.0, 100.0, -100.0, 100.0), "phantom spans [-Scale, Scale]^3")
check(abs(density[16, 16, 16] - 0.2) < 1e-6, "brain density 0.2 at the centre (Yu-Ye-Wang)")
check(density[16, 16, 0] == 0.0, "empty space outside the skull")

# ---- carve volume: wood, a plane cut at x = 0 keeping x >= 0 ----
carve = TxkCarveVolume(Input=phantom)  # noqa: F821
carve.SolidTexture = "Procedural Texture"
carve.SolidTexture.Pattern = "Wood"
carve.SolidTexture.RingSpacing = 20.0
carve.OpacityFunction = "PiecewiseFunction"
carve.OpacityFunction.Points = [0.1, 0.0, 0.5, 0.0, 0.3, 1.0, 0.5, 0.0]
carve.CarvingFunction = "Plane"
carve.CarvingFunction.Origin = [0.0, 0.0, 0.0]
carve.CarvingFunction.Normal = [1.0, 0.0, 0.0]
carve.UpdatePipeline()
carve.UpdatePropertyInformation()
rgba = servermanager.Fetch(carve)
scalars = rgba.GetPointData().GetScalars()
check(scalars.GetNumberOfComponents() == 4 and scalars.GetDataTypeAsString() == "unsigned char",
      "carve volume gives 4-component unsigned char RGBA")
values = vtk_to_numpy(scalars).reshape(33, 33, 33, 4)
x = np.linspace(-100.0, 100.0, 33)
check(values[:, :, x < -10.0, 3].max() == 0, "nothing is left behind the carving plane")
check(values[:, :, x > 10.0, 3].max() == 255, "the kept half is opaque where the skull is")
total = carve.GetPropertyValue("NumberOfVoxels")
evaluated = carve.GetPropertyValue("NumberOfEvaluatedVoxels")
visible = carve.GetPropertyValue("NumberOfVisibleVoxels")
check(total == 33 ** 3 and 0 < visible <= evaluated < total,
      "information: %d visible, %d evaluated of %d voxels" % (visible, evaluated, total))
counts = vtk_to_numpy(rgba.GetFieldData().GetArray("CarveVoxelCounts"))
check(list(counts[0]) == [total, visible, evaluated], "field data CarveVoxelCounts = the information properties")

texture = txk.vtkTxkProceduralTexture()
texture.SetPatternToWood()
texture.SetRingSpacing(20.0)
opacity = vtkPiecewiseFunction()
opacity.AddPoint(0.1, 0.0)
opacity.AddPoint(0.3, 1.0)
plane = vtkPlane()
plane.SetOrigin(0.0, 0.0, 0.0)
plane.SetNormal(1.0, 0.0, 0.0)
direct = txk.vtkTxkCarveVolume()
direct.SetInputConnection(reference.GetOutputPort())
direct.SetSolidTexture(texture)
direct.SetOpacityFunction(opacity)
direct.SetCarvingFunction(plane)
direct.Update()
check(np.array_equal(values.ravel(), vtk_to_numpy(direct.GetOutput().GetPointData().GetScalars()).ravel()),
      "carve volume proxy = vtkTxkCarveVolume")

carve.CarvingFunction = "None"
carve.UpdatePipeline()
carve.UpdatePropertyInformation()
check(carve.GetPropertyValue("NumberOfEvaluatedVoxels") > evaluated, "without the cut more voxels are evaluated")

# ---- the optional mask (input port 1): a segmentation that keeps only the brain (density 0.2) ----
brain = Calculator(Input=phantom, ResultArrayName="brain",  # noqa: F821
                   Function="(abs(%s - 0.2) < 0.01) * 1" % image.GetPointData().GetScalars().GetName())
masked = TxkCarveVolume(Input=phantom, Mask=brain)  # noqa: F821
masked.SolidTexture = "Procedural Texture"
masked.OpacityFunction = "PiecewiseFunction"
masked.OpacityFunction.Points = [0.1, 0.0, 0.5, 0.0, 0.3, 1.0, 0.5, 0.0]
masked.CarvingFunction = "None"
masked.UpdatePipeline()
alpha = vtk_to_numpy(servermanager.Fetch(masked).GetPointData().GetScalars())[:, 3].reshape(33, 33, 33)
check(alpha[np.abs(density - 0.2) >= 0.01].max() == 0,
      "the mask cuts away every voxel outside the brain")
check(alpha[np.abs(density - 0.2) < 0.01].min() > 0, "the brain itself stays (opacity of density 0.2)")

# ---- carve surface, coloured by the apply-solid-texture proxy ----
surface = TxkCarveSurface(Input=phantom, IsoValue=0.6)  # noqa: F821
surface.CarvingFunction = "Plane"
surface.CarvingFunction.Origin = [0.0, 0.0, 0.0]
surface.CarvingFunction.Normal = [1.0, 0.0, 0.0]
coloured = TxkApplySolidTexture(Input=surface)  # noqa: F821
coloured.Texture = "Procedural Texture"
coloured.UpdatePipeline()
mesh = servermanager.Fetch(coloured)
points = vtk_to_numpy(mesh.GetPoints().GetData())
check(mesh.GetNumberOfPoints() > 100, "carved surface has %d points" % mesh.GetNumberOfPoints())
check(points[:, 0].min() >= -1e-3, "the carved surface lies on the kept side of the plane")
check(np.sum(np.abs(points[:, 0]) < 1e-3) > 20, "the cut face (cap) is part of the surface")
check(mesh.GetPointData().GetScalars() is not None and mesh.GetPointData().GetScalars().GetNumberOfComponents() == 4,
      "the surface carries the solid texture's RGBA")
print("all carving plugin checks passed")
