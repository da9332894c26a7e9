"""import txk and run a reader -> plane-map pipeline from Python, with its error handling."""
import os
import sys

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkFiltersSources import vtkSphereSource

import txk

DATA = os.environ["TEXKIT_DATA_DIR"]


class ErrorCatcher:
    """Collects the messages of ErrorEvents fired by one VTK object."""

    CallDataType = "string0"  # VTK hands the message text to callables that ask for it

    def __init__(self, obj):
        self.messages = []
        obj.AddObserver("ErrorEvent", self)

    def __call__(self, caller, event, calldata=None):
        self.messages.append(str(calldata) if calldata is not None else event)


def check(condition, what):
    if not condition:
        print("FAILED:", what)
        sys.exit(1)
    print("ok:", what)


# --- the reader ---
reader = txk.vtkTxkImageReader()
reader.SetFileName(os.path.join(DATA, "Textures", "uv-grid.png"))
reader.Update()
image = reader.GetOutput()
check(image.GetDimensions() == (256, 256, 1), "uv-grid.png is 256 x 256")
scalars = vtk_to_numpy(image.GetPointData().GetScalars())
check(scalars.shape == (256 * 256, 3) and scalars.dtype == np.uint8, "3 channels of 8 bits")
check(reader.GetIsSRGB() == 1, "a PNG is recorded as sRGB (%s)" % reader.GetColorSpace())
# Row 0 is the bottom of the picture: the grid's bottom-left corner is blue, its top-left red.
bottom_left = scalars[0]
top_left = scalars[255 * 256]
check(bottom_left[2] > bottom_left[0] and top_left[0] > top_left[2], "rows run bottom-up")

# --- the plane map ---
sphere = vtkSphereSource()
sphere.SetThetaResolution(32)
sphere.SetPhiResolution(16)
mapper = txk.vtkTxkTextureMapToPlane()
mapper.SetInputConnection(sphere.GetOutputPort())
o, i, j = np.array([0.1, -0.2, 0.3]), np.array([1.5, 0.25, 0.0]), np.array([0.5, 2.0, 0.5])
mapper.SetOrigin(*o)
mapper.SetAxisI(*i)
mapper.SetAxisJ(*j)
mapper.Update()
out = mapper.GetOutput()
points = vtk_to_numpy(out.GetPoints().GetData()).astype(float)
tcoords = vtk_to_numpy(out.GetPointData().GetTCoords())
gram = np.array([[i @ i, i @ j], [i @ j, j @ j]])
expected = np.linalg.solve(gram, np.stack([(points - o) @ i, (points - o) @ j])).T
check(np.abs(tcoords - expected).max() < 1e-6, "u, v equal the plane formula")

# --- the sphere map from Python: u = theta/2pi around +z from +x, v = phi/pi from +z ---
smap = txk.vtkTxkTextureMapToSphere()
smap.SetInputConnection(sphere.GetOutputPort())
smap.SetAutomaticCenter(txk.vtkTxkTextureMapToSphere.OFF)
smap.SetSeamMode(txk.vtkTxkTextureMapToSphere.NO_SPLIT)
smap.Update()
points = vtk_to_numpy(smap.GetOutput().GetPoints().GetData()).astype(float)
uv = vtk_to_numpy(smap.GetOutput().GetPointData().GetTCoords())
theta = np.mod(np.arctan2(points[:, 1], points[:, 0]), 2 * np.pi)
phi = np.arctan2(np.hypot(points[:, 0], points[:, 1]), points[:, 2])
off_axis = np.hypot(points[:, 0], points[:, 1]) > 1e-6
du = np.abs(uv[off_axis, 0] - theta[off_axis] / (2 * np.pi))
check(np.minimum(du, 1 - du).max() < 1e-6 and np.abs(uv[:, 1] - phi / np.pi).max() < 1e-6,
      "sphere map equals (theta/2pi, phi/pi)")

# --- bad input from Python: one error message, an empty output, no crash ---
bad = txk.vtkTxkTextureMapToPlane()
bad.SetInputConnection(sphere.GetOutputPort())
bad.SetAxisJ(3.0, 0.0, 0.0)
errors = ErrorCatcher(bad)
bad.Update()
check(len(errors.messages) == 1 and "colinear" in errors.messages[0], "colinear axes: one clear error")
check(bad.GetOutput().GetNumberOfPoints() == 0, "colinear axes: empty output")

missing = txk.vtkTxkImageReader()
missing.SetFileName(os.path.join(DATA, "no-such-texture.png"))
errors = ErrorCatcher(missing)
missing.Update()
check(len(errors.messages) == 1 and "no such file" in errors.messages[0], "missing file: one clear error")
check(missing.GetOutput().GetNumberOfPoints() == 0, "missing file: empty output")
print("all checks passed")
