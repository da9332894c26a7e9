"""Write a grid through the plugin's TxkOpenVDBWriter proxy and read it back with TxkOpenVDBReader,
dense and sparse, and show the sparse bricks in a render view."""
import os
import sys

from paraview import servermanager
from paraview.simple import (LoadPlugin, OpenDataFile, Render, SaveData, SaveScreenshot, Show,
                             Wavelet, GetActiveViewOrCreate, ResetCamera)

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy

plugin = sys.argv[1]
TEMP = os.environ["TEXKIT_TEST_TEMP_DIR"]


def check(condition, what):
    if not condition:
        print("FAILED:", what)
        sys.exit(1)
    print("ok:", what)


LoadPlugin(plugin, ns=globals())
check("TxkOpenVDBReader" in globals(), "plugin exposes TxkOpenVDBReader")

# A 21^3 float image with spacing 0.5 and origin (-5, -5, -5) (ParaView's Wavelet), written as a grid.
wavelet = Wavelet()
wavelet.UpdatePipeline()
source = servermanager.Fetch(wavelet)
expected = vtk_to_numpy(source.GetPointData().GetArray("RTData")).astype(np.float64)
path = os.path.join(TEMP, "plugin-wavelet.vdb")
if os.path.exists(path):
    os.remove(path)
writer = servermanager.writers.TxkOpenVDBWriter(Input=wavelet, FileName=path, GridName="rt")
writer.UpdatePipeline()
check(os.path.getsize(path) > 1000, "the writer proxy wrote " + path)
SaveData(os.path.join(TEMP, "plugin-wavelet-savedata.vdb"), proxy=wavelet)
check(os.path.exists(os.path.join(TEMP, "plugin-wavelet-savedata.vdb")), "SaveData picks a writer for .vdb")

# The reader factory offers the reader for .vdb; the grid list reaches the GridName domain.
factory = servermanager.vtkSMProxyManager.GetProxyManager().GetReaderFactory()
offered = factory.GetPossibleReaders(path, servermanager.ActiveConnection.Session)
names = [offered.GetString(k) for k in range(offered.GetNumberOfStrings())]
check("TxkOpenVDBReader" in names, "the reader factory offers TxkOpenVDBReader for .vdb")
reader = OpenDataFile(path)
check(reader.GetXMLName() == "TxkOpenVDBReader", "OpenDataFile opens .vdb with TxkOpenVDBReader")
reader.UpdatePipelineInformation()
check(list(reader.GetProperty("GridNamesInfo")) == ["rt"], "the file's grids are listed")
check(reader.GridName == "rt", "GridName defaults to the first grid")
reader.UpdatePipeline()
image = servermanager.Fetch(reader)
check(image.GetDimensions() == source.GetDimensions(), "dense read: same dimensions")
check(np.allclose(image.GetOrigin(), source.GetOrigin()) and np.allclose(image.GetSpacing(), source.GetSpacing()),
      "dense read: same origin and spacing")
values = vtk_to_numpy(image.GetPointData().GetArray("rt")).astype(np.float64)
check(np.abs(values - expected).max() == 0.0, "dense read: the same voxel values")

reader.OutputMode = "Sparse"
reader.UpdatePipeline()
blocks = servermanager.Fetch(reader)
check(blocks.IsA("vtkMultiBlockDataSet") and blocks.GetNumberOfBlocks() == 64,
      "sparse read: 4^3 bricks of 8^3 cover index -10..10 (got %d)" % blocks.GetNumberOfBlocks())
check(blocks.GetFieldData().GetArray("TxkBackground").GetValue(0) == 0.0, "sparse read: TxkBackground")
info = reader.GetDataInformation()
check(info.GetNumberOfPoints() == 64 * 512, "sparse read: every brick holds 512 voxels")

# ParaView shows the bricks (outline of each block, coloured surfaces).
view = GetActiveViewOrCreate("RenderView")
view.ViewSize = [300, 300]
display = Show(reader, view)
display.SetRepresentationType("Surface")
ResetCamera(view)
Render(view)
shot = os.path.join(TEMP, "plugin-openvdb-sparse.png")
SaveScreenshot(shot, view, ImageResolution=[300, 300])
check(os.path.getsize(shot) > 1000, "the sparse bricks render (" + shot + ")")
print("all checks passed")
