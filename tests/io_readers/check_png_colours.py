#!/usr/bin/env python3
"""Checks a rendered rods picture: a PNG of the expected size that shows both rising (red) and
falling (blue) rods, as the screenshot tool's colour map (Cool to Warm, symmetric about zero)
draws them.

usage: check_png_colours.py IMAGE.png WIDTH HEIGHT
"""
import sys

import matplotlib.image

path, width, height = sys.argv[1], int(sys.argv[2]), int(sys.argv[3])
img = matplotlib.image.imread(path)[..., :3]
failures = []
if img.shape[:2] != (height, width):
    failures.append(f"size {img.shape[1]}x{img.shape[0]}, expected {width}x{height}")
r, g, b = img[..., 0], img[..., 1], img[..., 2]
red = int(((r > 0.5) & (b < 0.35) & (g < 0.35)).sum())
blue = int(((b > 0.5) & (r < 0.35)).sum())
if red < 50:
    failures.append(f"only {red} red pixels: no rising rod drawn")
if blue < 50:
    failures.append(f"only {blue} blue pixels: no falling rod drawn")
for f in failures:
    print("FAIL:", f)
print(f"check_png_colours: {len(failures)} failures ({red} red, {blue} blue pixels)")
sys.exit(1 if failures else 0)
