"""Bad use from Python gives a clear message, not a crash.

pvpython TestTxkBadUse.py PLUGIN   (TEXKIT_DATA_DIR set)
VTK's messages are captured with a vtkStringOutputWindow (pvpython's builtin session runs the
filters in this process); every case asserts the message's words and that the output is empty.
Plain 'txk' classes are checked the same way.
"""
import os
import sys

from paraview import servermanager
from paraview import simple as pv
from vtkmodules.vtkCommonCore import vtkOutputWindow, vtkStringOutputWindow
from vtkmodules.vtkCommonDataModel import vtkTable
from vtkmodules.vtkFiltersSources import vtkSphereSource

import txk

plugin = sys.argv[1]
TEXTURE = os.path.join(os.environ["TEXKIT_DATA_DIR"], "Textures", "uv-grid.png")
failures = []


def check(condition, what):
    print(("ok: " if condition else "FAILED: ") + what)
    if not condition:
        failures.append(what)


def captured(action):
    """The VTK output (errors and warnings) that action() produced. The string window is installed
    only meanwhile: pvpython sends Python's own print() through the output window too."""
    previous = vtkOutputWindow.GetInstance()
    messages = vtkStringOutputWindow()
    vtkOutputWindow.SetInstance(messages)
    try:
        action()
    finally:
        vtkOutputWindow.SetInstance(previous)
    return messages.GetOutput()


pv.LoadPlugin(plugin, ns=globals())
sphere = pv.Sphere()

# 1. Missing texture coordinates: a sphere source has none.
apply_texture = TxkApplyTexture(  # noqa: F821
    Input=sphere, Texture=TxkImageReader(FileName=TEXTURE))  # noqa: F821
text = captured(apply_texture.UpdatePipeline)
check("no texture coordinates" in text and "map them first" in text,
      "missing texture coordinates are named, with the fix: %r" % text.strip()[-160:])
check(apply_texture.GetDataInformation().GetNumberOfPoints() == 0, "... and the output is empty")

# 2. Wrong input type: a polydata where the texture image belongs.
wrong = TxkApplyTexture(Input=TxkTextureMapToSphere(Input=sphere), Texture=sphere)  # noqa: F821
text = captured(wrong.UpdatePipeline)
check("vtkPolyData" in text and "vtkImageData" in text and "is required" in text,
      "a polydata as texture is refused with both types named: %r" % text.strip()[-200:])
check(wrong.GetDataInformation().GetNumberOfPoints() == 0, "... and the output is empty")

# 3. A 3D image as a 2D texture.
volume = TxkApplyTexture(Input=TxkTextureMapToSphere(Input=sphere), Texture=pv.Wavelet())  # noqa: F821
text = captured(volume.UpdatePipeline)
check("Bad texture" in text, "a 3D volume as 2D texture is refused: %r" % text.strip()[-200:])

# 4. An unknown mode name: ParaView raises ValueError naming the value and the property, and the
#    valid names are listed by the property's Available.
mapper = TxkTextureMapToSphere(Input=sphere)  # noqa: F821
for prop, bad in (("SeamMode", "Split Seams Please"), ("AutomaticCenter", "Centre"),
                  ("PoleMode", "split")):
    try:
        setattr(mapper, prop, bad)
        check(False, "%s = %r raises" % (prop, bad))
    except ValueError as error:
        check(bad in str(error) and prop in str(error),
              "%s = %r raises ValueError: %s" % (prop, bad, error))
check(list(mapper.GetProperty("SeamMode").Available) == ["Split Seam", "No Split"],
      "the valid SeamMode names are listed: %s" % list(mapper.GetProperty("SeamMode").Available))
for prop, bad in (("FilterMethod", "Trilinearish"), ("WrapU", "Wrap"), ("ApplicationMode", "Paint")):
    try:
        setattr(apply_texture, prop, bad)
        check(False, "%s = %r raises" % (prop, bad))
    except ValueError as error:
        check(bad in str(error), "%s = %r raises ValueError: %s" % (prop, bad, error))

# 5. A property that does not exist (a typo) is an AttributeError, not a silent no-op.
try:
    mapper.SeemMode = "No Split"
    check(False, "a misspelt property raises")
except AttributeError as error:
    check("SeemMode" in str(error), "a misspelt property raises AttributeError: %s" % error)

# 6. The plain VTK classes: a vtkTable is no dataset, nor is no input; an image reader with no
# file name.
plane = txk.vtkTxkTextureMapToPlane()
plane.SetInputData(vtkTable())
text = captured(plane.Update)
check("vtkTable" in text and "vtkDataSet" in text and text.count("ERROR") == 1,
      "txk map on a vtkTable: one message naming both types: %r" % text.strip()[-200:])
apply_table = txk.vtkTxkApplyTexture()
apply_table.SetInputData(vtkTable())
text = captured(apply_table.Update)
check("vtkTable" in text and "vtkDataSet" in text and text.count("ERROR") == 1,
      "txk apply on a vtkTable: one message naming both types: %r" % text.strip()[-200:])
# No input at all: the executive's message naming the port, not a bare "returned failure".
for unconnected in (txk.vtkTxkTextureMapToSphere(), txk.vtkTxkApplyTexture(),
                    txk.vtkTxkApplySolidTexture(), txk.vtkTxkProbeVolumeTexture()):
    text = captured(unconnected.Update)
    check("has 0 connections" in text and "returned failure" not in text
          and text.count("ERROR") == 1
          and unconnected.GetOutputDataObject(0).GetNumberOfPoints() == 0,
          "%s without an input: %r" % (unconnected.GetClassName(), text.strip()[-160:]))
reader = txk.vtkTxkImageReader()
text = captured(reader.Update)
check("No FileName" in text and reader.GetOutput().GetNumberOfPoints() == 0,
      "txk reader without a file name: %r" % text.strip()[-120:])
reader.SetFileName("/nonexistent/texture.png")
text = captured(reader.Update)
check("no such file" in text, "txk reader on a missing file: %r" % text.strip()[-120:])
source = vtkSphereSource()
apply_plain = txk.vtkTxkApplyTexture()
apply_plain.SetInputConnection(source.GetOutputPort())
text = captured(apply_plain.Update)
check("no texture coordinates" in text and apply_plain.GetOutput().GetNumberOfPoints() == 0,
      "txk apply without texture coordinates: %r" % text.strip()[-160:])
# Out-of-range enumeration numbers are clamped by VTK's set macros (documented VTK behaviour).
sphere_map = txk.vtkTxkTextureMapToSphere()
sphere_map.SetSeamMode(7)
check(sphere_map.GetSeamMode() == txk.vtkTxkTextureMapToSphere.NO_SPLIT,
      "SetSeamMode(7) is clamped to the last mode")

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all checks passed")
