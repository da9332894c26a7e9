"""Compare a rendered picture with a baseline image, for the examples that double as tests.

    from baseline_check import exit_unless_matches
    exit_unless_matches(picture, baseline)   # prints the error, exits 1 when they differ
"""
import sys

import numpy
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkImagingCore import vtkImageDifference
from vtkmodules.vtkIOImage import vtkPNGReader


def thresholded_error(picture, baseline):
    """vtkImageDifference's thresholded error of two PNG files (0 for the same picture)."""
    readers = []
    for name in (picture, baseline):
        reader = vtkPNGReader()
        reader.SetFileName(name)
        reader.Update()
        readers.append(reader)
    difference = vtkImageDifference()
    difference.SetInputConnection(readers[0].GetOutputPort())
    difference.SetImageConnection(readers[1].GetOutputPort())
    difference.Update()
    return difference.GetThresholdedError()


def mean_absolute_difference(picture, baseline):
    """Mean |difference| of the two PNGs' channels in 8-bit levels (inf when their sizes differ).

    vtkImageDifference forgives one-pixel shifts and per-pixel differences under its threshold,
    so alone it misses a change all over the picture, such as lost shading."""
    pixels = []
    for name in (picture, baseline):
        reader = vtkPNGReader()
        reader.SetFileName(name)
        reader.Update()
        image = reader.GetOutput()
        pixels.append((image.GetDimensions(), vtk_to_numpy(image.GetPointData().GetScalars())[:, :3]))
    if pixels[0][0] != pixels[1][0]:
        return float("inf")
    return float(numpy.abs(pixels[0][1].astype(float) - pixels[1][1]).mean())


def exit_unless_matches(picture, baseline, tolerance=10.0, mean_tolerance=2.0):
    error = thresholded_error(picture, baseline)
    mean = mean_absolute_difference(picture, baseline)
    matches = error <= tolerance and mean <= mean_tolerance
    print("thresholded image error vs baseline: %.3f, mean |difference| %.3f levels (%s)" % (
        error, mean, "matches the baseline" if matches else "DIFFERS from the baseline"))
    if not matches:
        sys.exit(1)


def baseline_argument(argv=sys.argv):
    """The PNG after --baseline on the command line, or None."""
    return argv[argv.index("--baseline") + 1] if "--baseline" in argv else None
