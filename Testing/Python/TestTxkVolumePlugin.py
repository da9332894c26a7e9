"""The plugin's TxkProbeVolumeTexture proxy: trilinear against ParaView's Resample With Dataset
(vtkProbeFilter), enumerations by text, the mip pyramid's lazy build report, and wrap modes."""
import sys

from paraview import servermanager
from paraview.simple import LoadPlugin, ResampleWithDataset, Sphere, Wavelet

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

plugin = sys.argv[1]


def check(condition, what):
    if not condition:
        print("FAILED:", what)
        sys.exit(1)
    print("ok:", what)


LoadPlugin(plugin, ns=globals())
check("TxkProbeVolumeTexture" in globals(), "plugin exposes TxkProbeVolumeTexture")

# A 21^3 float volume with spacing 1 around the origin, probed on a sphere of radius 4.
wavelet = Wavelet()
sphere = Sphere(Radius=4.0, ThetaResolution=48, PhiResolution=24)
probe = TxkProbeVolumeTexture(Input=sphere, Volume=wavelet)
check(probe.Method == "Trilinear", "Method defaults to Trilinear")
check(list(probe.GetProperty("Method").Available) == ["Nearest", "Trilinear", "Mip trilinear"],
      "Method offers Nearest, Trilinear, Mip trilinear")
check(probe.WrapX == "Clamp" and probe.FootprintSource == "Sample spacing", "wrap and footprint defaults")
probe.UpdatePipeline()
ours = vtk_to_numpy(servermanager.Fetch(probe).GetPointData().GetArray("VolumeTexture")).astype(np.float64)

reference = ResampleWithDataset(SourceDataArrays=wavelet, DestinationMesh=sphere)
reference.UpdatePipeline()
theirs = vtk_to_numpy(servermanager.Fetch(reference).GetPointData().GetArray("RTData")).astype(np.float64)
worst = np.abs(ours - theirs).max() / max(1.0, np.abs(theirs).max())
check(ours.shape == theirs.shape and worst < 1e-6,
      "trilinear equals Resample With Dataset (max relative difference %.2e)" % worst)

# Mip trilinear with a coarse footprint: blurrier (closer to the volume's mean), and lazily built.
probe.Method = "Mip trilinear"
probe.SampleSpacing = 4.0  # 4 voxels: exactly level 2
probe.UpdatePipeline()
out = servermanager.Fetch(probe)
blurred = vtk_to_numpy(out.GetPointData().GetArray("VolumeTexture")).astype(np.float64)
check(blurred.std() < 0.8 * ours.std(), "a coarse footprint smooths (std %.2f -> %.2f)" % (ours.std(), blurred.std()))
levels = out.GetFieldData().GetArray("TxkPyramidLevels").GetValue(0)
built = vtk_to_numpy(out.GetFieldData().GetArray("TxkPyramidBricksBuilt"))
check(levels == 5 and len(built) == 5, "the 21^3 volume has 5 levels, one report tuple each")
check(built[1] >= 1 and built[2] >= 1 and built[3] == 0 and built[4] == 0,
      "levels 1 and 2 were built for the lookups, the coarser ones not (%s)" % list(built))

# Border everywhere outside: a sphere far outside the volume reads the border value.
far = Sphere(Radius=1.0, Center=[100, 0, 0])
border = TxkProbeVolumeTexture(Input=far, Volume=wavelet, WrapX="Border", WrapY="Border",
                               WrapZ="Border", BorderValue=[-3, 0, 0, 0], OutputArrayName="b")
border.UpdatePipeline()
values = vtk_to_numpy(servermanager.Fetch(border).GetPointData().GetArray("b"))
check(np.all(values == -3.0), "points outside with Border read the border value")
print("all checks passed")
