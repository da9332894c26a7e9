#!/usr/bin/python3
"""Writes latlong-grid.png: an equirectangular latitude/longitude grid for seam and pole tests.

Hue runs once around the colour wheel with longitude (u), so it is continuous across the seam
u = 0 = 1: a correct seam is invisible, a cell interpolating across it shows the whole rainbow
squeezed into one strip. Dark meridians every 30 degrees (one straddles the seam, half on each
edge), latitude lines every 15 degrees, and a darker band every other latitude row make pole
shearing (zig-zag fans) and mirroring stand out; oiiotool then labels the meridians, and marks
N and S at latitude +-50 (not nearer the poles, where a sphere squeezes letters into ticks).
Run: /usr/bin/python3 make-latlong-grid.py  (needs numpy and oiiotool)
"""
import colorsys
import os
import subprocess
import sys

import numpy as np

WIDTH, HEIGHT = 768, 384  # 30 degrees = 64 pixels both ways
here = os.path.dirname(os.path.abspath(__file__))
raw = os.path.join(here, "latlong-grid.tmp.ppm")

x = (np.arange(WIDTH) + 0.5) / WIDTH  # u at pixel centres
y = (np.arange(HEIGHT) + 0.5) / HEIGHT  # 0 at the top row (north)
hue = np.array([colorsys.hsv_to_rgb(u, 0.55, 1.0) for u in x])  # WIDTH x 3
image = np.repeat(hue[np.newaxis, :, :], HEIGHT, axis=0)

band = (np.floor(y * 12).astype(int) % 2 == 1)[:, np.newaxis]  # 15-degree latitude bands
image = np.where(band[:, :, np.newaxis], image * 0.78, image)

def near_lines(coordinate, count, pixels, half_width):
    """Pixels within half_width of a multiple of 1/count (periodic)."""
    d = coordinate * count
    return np.abs(d - np.round(d)) * pixels / count < half_width

meridians = near_lines(x, 12, WIDTH, 1.01)  # every 30 degrees, 2 pixels wide
parallels = near_lines(y, 12, HEIGHT, 1.01) & (y > 0.01) & (y < 0.99)  # every 15 degrees
image[:, meridians, :] = 0.12
image[parallels, :, :] = 0.12
# The equator and the prime meridian (the seam) a little wider and white-edged, for orientation.
equator = np.abs(y - 0.5) * HEIGHT < 2.01
image[equator, :, :] = 0.05

data = (np.clip(image, 0.0, 1.0) * 255.0 + 0.5).astype(np.uint8)
with open(raw, "wb") as f:
    f.write(b"P6 %d %d 255\n" % (WIDTH, HEIGHT))
    f.write(data.tobytes())

command = ["oiiotool", raw]
for k in range(12):
    longitude = 30 * k
    xpos = int(k * WIDTH / 12) + 6
    for ypos, text in ((HEIGHT // 2 - 8, "%d" % longitude), (88, "N"), (HEIGHT - 72, "S")):
        command += ["--text:x=%d:y=%d:size=18:color=0.05,0.05,0.05:font=DejaVuSans-Bold" % (xpos, ypos), text]
command += ["-d", "uint8", "-o", os.path.join(here, "latlong-grid.png")]
subprocess.run(command, check=True)
os.remove(raw)
sys.exit(0)
