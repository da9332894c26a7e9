"""Streaming: the image reader reads only the extent a consumer asks for; the filters pass pieces on.

Bytes read are measured with Linux's /proc/self/io 'rchar' (bytes the process got from read()
calls), around each update. 'oiiotool' (package openimageio-tools) writes the test files.
"""
import os
import subprocess
import sys
import tempfile

import numpy as np
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.vtkFiltersSources import vtkSphereSource

import txk

DATA = os.environ["TEXKIT_DATA_DIR"]
TEMP = os.environ.get("TEXKIT_TEST_TEMP_DIR") or tempfile.mkdtemp()
failures = []


def check(condition, what):
    print(("ok: " if condition else "FAILED: ") + what, flush=True)
    if not condition:
        failures.append(what)


def bytes_read():
    with open("/proc/self/io") as f:
        for line in f:
            if line.startswith("rchar:"):
                return int(line.split()[1])
    raise RuntimeError("no rchar in /proc/self/io")


def pixels(image):
    x0, x1, y0, y1, z0, z1 = image.GetExtent()
    values = vtk_to_numpy(image.GetPointData().GetScalars())
    return values.reshape(z1 - z0 + 1, y1 - y0 + 1, x1 - x0 + 1, -1)


def read(path, extent=None, piece=None):
    """Reads path (whole, one extent, or one piece of n) and returns (image, bytes read)."""
    reader = txk.vtkTxkImageReader()
    reader.SetFileName(path)
    reader.UpdateInformation()
    before = bytes_read()
    if extent is not None:
        reader.UpdateExtent(extent)
    elif piece is not None:
        reader.UpdatePiece(piece[0], piece[1], 0)
    else:
        reader.Update()
    used = bytes_read() - before
    out = reader.GetOutput()
    out.reader = reader  # keep the reader (and what it reports) with its output
    return out, used


source = os.path.join(DATA, "Textures", "uv-grid.png")
files = {
    "tiled TIFF": ("streaming-tiled.tif", ["--tile", "64", "64", "--compression", "none"]),
    "tiled OpenEXR": ("streaming-tiled.exr", ["--tile", "64", "64", "-d", "half", "--compression", "none"]),
    "scanline TIFF": ("streaming-scanline.tif", ["--scanline", "--compression", "none"]),
    "PNG": ("streaming.png", []),
}
quarter = (0, 511, 0, 511, 0, 0)   # VTK's lower-left quarter: the bottom rows of the picture
top = (0, 1023, 768, 1023, 0, 0)   # the top quarter of the picture: the file's first rows
for kind, (name, options) in files.items():
    path = os.path.join(TEMP, name)
    subprocess.run(["oiiotool", source, "--resize", "1024x1024"] + options + ["-o", path], check=True)
    whole, whole_bytes = read(path)
    check(whole.GetExtent() == (0, 1023, 0, 1023, 0, 0), kind + ": whole read gives 1024 x 1024")
    reference = pixels(whole)
    for label, extent in (("lower-left quarter", quarter), ("top quarter", top)):
        part, part_bytes = read(path, extent=extent)
        check(part.GetExtent() == extent, "%s %s: the output is exactly the requested extent %s"
              % (kind, label, extent))
        check(tuple(part.reader.GetReadExtent()) == extent, "%s %s: GetReadExtent reports it" % (kind, label))
        x0, x1, y0, y1 = extent[:4]
        same = np.array_equal(pixels(part), reference[:, y0:y1 + 1, x0:x1 + 1])
        check(same, "%s %s: the pixels equal the whole image's" % (kind, label))
        ratio = part_bytes / max(1, whole_bytes)
        # What can be skipped: tiles outside the extent; rows outside it for scanline files; for a
        # sequential format only the rows below it (the file's last rows), as decoding cannot seek.
        area = (x1 - x0 + 1) * (y1 - y0 + 1) / 1024.0 ** 2
        rows = (y1 - y0 + 1) / 1024.0
        rows_from_top = (1024 - y0) / 1024.0
        expected = {"tiled": area, "scanline": rows, "PNG": rows_from_top}[kind.split()[0]]
        print("   %s %s: read %d of %d bytes (%.3f; what the format allows: %.3f)"
              % (kind, label, part_bytes, whole_bytes, ratio, expected))
        # (PNG rows compress unevenly and zlib reads ahead: a looser bound there.)
        slack = 0.1 if kind == "PNG" else 0.05
        check(ratio <= expected + slack, "%s %s: reads no more than the format needs" % (kind, label))

    # Pieces: the executive turns "piece 1 of 4" into a quarter of the extent, and only it is read.
    # (VTK's pieces of point extents share their boundary row or column.)
    piece, piece_bytes = read(path, piece=(1, 4))
    e = piece.GetExtent()
    count = (e[1] - e[0] + 1) * (e[3] - e[2] + 1)
    check(tuple(piece.reader.GetReadExtent()) == e and count <= 0.26 * 1024 * 1024,
          "%s: piece 1 of 4 reads about a quarter of the image (extent %s)" % (kind, e))

# The texture filters pass pieces upstream, and vtkTxkApplyTexture asks for its texture whole.
sphere = vtkSphereSource()
sphere.SetThetaResolution(64)
sphere.SetPhiResolution(32)
mapper = txk.vtkTxkTextureMapToSphere()
mapper.SetInputConnection(sphere.GetOutputPort())
mapper.Update()
whole_points = mapper.GetOutput().GetNumberOfPoints()
mapper.UpdatePiece(0, 2, 0)
half_points = mapper.GetOutput().GetNumberOfPoints()
check(0 < half_points < whole_points, "the sphere map's piece 0 of 2 maps only its piece (%d of %d points)"
      % (half_points, whole_points))
reader = txk.vtkTxkImageReader()
reader.SetFileName(os.path.join(TEMP, "streaming-tiled.tif"))
apply_texture = txk.vtkTxkApplyTexture()
apply_texture.SetInputConnection(mapper.GetOutputPort())
apply_texture.SetTextureConnection(reader.GetOutputPort())
apply_texture.UpdatePiece(1, 2, 0)
check(reader.GetOutput().GetExtent() == (0, 1023, 0, 1023, 0, 0),
      "vtkTxkApplyTexture reads its texture whole while sampling piece 1 of 2")
check(0 < apply_texture.GetOutput().GetNumberOfPoints() < whole_points,
      "... and samples only the points of its piece")

if failures:
    print("%d check(s) failed" % len(failures))
    sys.exit(1)
print("all checks passed")
