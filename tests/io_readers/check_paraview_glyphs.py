#!/usr/bin/env pvpython
"""Checks that tools/paraview_screenshot.py draws each rod where and as big as it is.

usage: pvpython check_paraview_glyphs.py ROOT SNAPSHOT.vtp

Builds the script's glyph pipelines (cylinders, and spherocylinders) on SNAPSHOT and checks
the glyph geometry against each rod's centre, axis, L_p and d_p read from the snapshot:
a cylinder's points lie on its two end discs (|s| = L_p/2 along the axis, radial distance at
most d_p/2, reaching it); a spherocylinder's points lie at distance d_p/2 from the shaft
segment |s| <= (L_p - d_p)/2. No rendering, so no display is needed. Exit status 0 on success.
"""
import os
import sys

import numpy as np
from paraview import servermanager
from paraview.simple import OpenDataFile
from vtkmodules.util.numpy_support import vtk_to_numpy

root, snapshot = sys.argv[1], sys.argv[2]
sys.path.insert(0, os.path.join(root, "tools"))
import paraview_screenshot  # noqa: E402

failures = []
reader = OpenDataFile(snapshot)
rods = servermanager.Fetch(reader)
centres = vtk_to_numpy(rods.GetPoints().GetData())
data = rods.GetPointData()
ids = vtk_to_numpy(data.GetArray("id"))
axes = vtk_to_numpy(data.GetArray("axis"))
lengths = vtk_to_numpy(data.GetArray("length"))
diameters = vtk_to_numpy(data.GetArray("diameter"))


def glyph_points(spherocylinders):
    """Glyph points of each rod id, merged over the pipeline's glyph filters."""
    out = {}
    for g in paraview_screenshot.rod_glyphs(reader, spherocylinders):
        poly = servermanager.Fetch(g)
        pts = vtk_to_numpy(poly.GetPoints().GetData())
        gid = vtk_to_numpy(poly.GetPointData().GetArray("id"))
        for i in ids:
            out.setdefault(i, []).append(pts[gid == i])
    return {i: np.concatenate(v) for i, v in out.items()}


def split(points, centre, axis):
    q = points - centre
    s = q @ axis
    radial = np.linalg.norm(q - np.outer(s, axis), axis=1)
    return s, radial


for spherocylinders in (False, True):
    kind = "spherocylinder" if spherocylinders else "cylinder"
    pts = glyph_points(spherocylinders)
    for n, i in enumerate(ids):
        L, d = lengths[n], diameters[n]
        # Glyph points may be single precision: a few float32 ulps of the coordinates.
        tol = 4 * np.finfo(np.float32).eps * (np.linalg.norm(centres[n]) + L)
        p = pts.get(i)
        if p is None or len(p) == 0:
            failures.append(f"{kind}: no glyph for rod {i}")
            continue
        s, radial = split(p, centres[n], axes[n])
        if not spherocylinders:
            if np.max(np.abs(np.abs(s) - L / 2)) > tol:
                failures.append(f"cylinder of rod {i}: points off its end discs (|s| vs L/2 = {L/2})")
            if radial.max() > d / 2 + tol or radial.max() < d / 2 - tol:
                failures.append(f"cylinder of rod {i}: radius {radial.max()} != d/2 = {d/2}")
        else:
            # Every point inside the spherocylinder (the caps' inner halves lie in the shaft),
            # and the glyphs reach its ends and its radius up to the sphere's tessellation
            # (16 x 12 facets: within 1 - cos(15 deg) < 4% of d).
            half_shaft = (L - d) / 2
            beyond = np.maximum(np.abs(s) - half_shaft, 0.0)
            distance = np.hypot(beyond, radial)
            if distance.max() > d / 2 + tol:
                failures.append(f"spherocylinder of rod {i}: a point {distance.max()} from the "
                                f"shaft, beyond d/2 = {d/2}")
            reach = np.max(np.abs(s))
            if not (L / 2 - 0.04 * d <= reach <= L / 2 + tol):
                failures.append(f"spherocylinder of rod {i}: reaches {reach} along the axis, L/2 = {L/2}")
            if abs(radial.max() - d / 2) > tol:
                failures.append(f"spherocylinder of rod {i}: radius {radial.max()} != d/2")

for f in failures:
    print("FAIL:", f)
print(f"check_paraview_glyphs: {len(failures)} failures over {len(ids)} rods")
sys.exit(1 if failures else 0)
