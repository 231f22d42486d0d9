#!/usr/bin/env pvpython
"""Renders rods from a rodbed snapshot as oriented glyphs and saves a PNG, without a window.

usage:
  pvpython --force-offscreen-rendering tools/paraview_screenshot.py SNAPSHOT -o rods.png
      [--time T] [--spherocylinders] [--size 1200 900] [--view front|side|top|iso]
      [--range LO HI]

SNAPSHOT is a rods .vtp, a rods.pvd collection, or a run folder (its snapshots/rods.pvd is
used). Without a display, run it under
  xvfb-run -a -s "-screen 0 1600x1200x24 -noreset" pvpython --force-offscreen-rendering ...
(Debian's ParaView needs X even offscreen; -noreset avoids sporadic "bad X server connection").
With a collection the last time is shown unless --time picks another (the nearest
frame). Rods are cylinders of length L_p and diameter d_p along their axis (the glyph_scale
and axis arrays the snapshot carries); --spherocylinders draws the shaft as a cylinder and two
spheres of diameter d_p at the cap centres instead. Colour is the vertical velocity (velocity Z,
m/s) with a colour bar, symmetric about zero unless --range fixes it (e.g. for all frames of a
movie).
"""
import argparse
import os
import sys

from paraview.simple import (  # noqa: F401  (paraview.simple is the pvpython API)
    Calculator,
    ColorBy,
    GetActiveViewOrCreate,
    GetColorTransferFunction,
    GetScalarBar,
    Glyph,
    Hide,
    OpenDataFile,
    Render,
    ResetCamera,
    SaveScreenshot,
    Show,
)


def parse_arguments(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[1])
    p.add_argument("snapshot", help="rods .vtp, rods.pvd, or a run folder")
    p.add_argument("-o", "--output", default="rods.png", help="PNG file to write")
    p.add_argument("--time", type=float, default=None, help="simulated time to show (s)")
    p.add_argument("--spherocylinders", action="store_true", help="draw hemispherical caps")
    p.add_argument("--size", type=int, nargs=2, default=[1200, 900], metavar=("W", "H"))
    p.add_argument("--range", type=float, nargs=2, default=None, metavar=("LO", "HI"),
                   help="colour range of the vertical velocity (m/s); default symmetric, from the data")
    p.add_argument("--view", choices=["front", "side", "top", "iso"], default="front",
                   help="front looks along +y (the bed's thin direction)")
    return p.parse_args(argv)


def resolve_snapshot(path):
    if os.path.isdir(path):
        path = os.path.join(path, "snapshots", "rods.pvd")
    if not os.path.exists(path):
        sys.exit(f"paraview_screenshot: {path} does not exist")
    return path


def pick_time(reader, wanted):
    times = list(getattr(reader, "TimestepValues", []) or [])
    if isinstance(times, float):
        times = [times]
    if not times:
        return None
    if wanted is None:
        return times[-1]
    return min(times, key=lambda t: abs(t - wanted))


def oriented_glyph(source, glyph_type, scale_array):
    g = Glyph(Input=source, GlyphType=glyph_type)
    # The Glyph filter turns the glyph's x axis onto the orientation array after stretching x,
    # y, z by the scale array ("Scale by Components"). VTK's cylinder lies along y, so it is
    # first turned onto x (-90 degrees about z); then x is the rod axis: (L, d, d) per rod.
    if glyph_type == "Cylinder":
        g.GlyphTransform.Rotate = [0.0, 0.0, -90.0]
    g.OrientationArray = ["POINTS", "axis"]
    g.ScaleArray = ["POINTS", scale_array]
    g.VectorScaleMode = "Scale by Components"
    g.ScaleFactor = 1.0
    g.GlyphMode = "All Points"
    if glyph_type == "Cylinder":
        g.GlyphType.Resolution = 24
    else:
        g.GlyphType.ThetaResolution = 16
        g.GlyphType.PhiResolution = 12
    return g


def rod_glyphs(reader, spherocylinders):
    if not spherocylinders:
        return [oriented_glyph(reader, "Cylinder", "glyph_scale")]
    # Shaft: a cylinder of length L_p - d_p; caps: spheres of diameter d_p at +-(L_p - d_p)/2.
    shaft = Calculator(Input=reader)
    shaft.ResultArrayName = "shaft_scale"
    shaft.Function = "(length-diameter)*iHat + diameter*jHat + diameter*kHat"
    sphere_scale = "diameter*iHat + diameter*jHat + diameter*kHat"
    glyphs = [oriented_glyph(shaft, "Cylinder", "shaft_scale")]
    for sign in ("+", "-"):
        cap = Calculator(Input=reader)
        cap.CoordinateResults = 1
        cap.Function = f"coords {sign} axis*(length-diameter)/2"
        cap_scale = Calculator(Input=cap)
        cap_scale.ResultArrayName = "cap_scale"
        cap_scale.Function = sphere_scale
        glyphs.append(oriented_glyph(cap_scale, "Sphere", "cap_scale"))
    return glyphs


def place_camera(view, which, bounds, size):
    directions = {  # (camera position direction, view up)
        "front": ((0, -1, 0), (0, 0, 1)),
        "side": ((1, 0, 0), (0, 0, 1)),
        "top": ((0, 0, 1), (0, 1, 0)),
        "iso": ((1, -1.5, 0.8), (0, 0, 1)),
    }
    direction, up = directions[which]
    view.CameraFocalPoint = [0, 0, 0]
    view.CameraPosition = list(direction)
    view.CameraViewUp = list(up)
    view.CameraParallelProjection = 1 if which != "iso" else 0
    ResetCamera(view)
    if which != "iso":
        # Fit the rods' extent in the picture plane (ResetCamera fits a bounding sphere, which
        # leaves a flat bed small).
        across, up_axis = {"front": (0, 2), "side": (1, 2), "top": (0, 1)}[which]
        width = bounds[2 * across + 1] - bounds[2 * across]
        height = bounds[2 * up_axis + 1] - bounds[2 * up_axis]
        aspect = size[0] / size[1]
        view.CameraParallelScale = 0.55 * max(height, width / aspect, 1e-9)


def main(argv):
    args = parse_arguments(argv)
    path = resolve_snapshot(args.snapshot)
    reader = OpenDataFile(path)
    if reader is None:
        sys.exit(f"paraview_screenshot: ParaView cannot open {path}")
    time = pick_time(reader, args.time)

    view = GetActiveViewOrCreate("RenderView")
    view.ViewSize = list(args.size)
    view.Background = [1, 1, 1]
    try:  # ParaView >= 5.10 keeps the background in a palette unless told otherwise
        view.UseColorPaletteForBackground = 0
    except AttributeError:
        pass
    view.OrientationAxesVisibility = 1
    if time is not None:
        view.ViewTime = time

    colour = GetColorTransferFunction("velocity")
    glyphs = rod_glyphs(reader, args.spherocylinders)
    for g in glyphs:
        shown = Show(g, view)
        ColorBy(shown, ("POINTS", "velocity", "Z"))
        shown.LookupTable = colour
    colour.VectorMode = "Component"
    colour.VectorComponent = 2
    colour.ApplyPreset("Cool to Warm", True)
    if args.range is not None:
        low, high = args.range
    else:  # symmetric about zero, so that white is at rest, red rising and blue falling
        reader.UpdatePipeline(time if time is not None else 0.0)
        low, high = reader.PointData["velocity"].GetRange(2)
        extent = max(abs(low), abs(high), 1e-6)
        low, high = -extent, extent
    colour.RescaleTransferFunction(low, high)
    bar = GetScalarBar(colour, view)
    bar.Title = "vertical velocity (m/s)"
    bar.ComponentTitle = ""
    bar.TitleColor = [0, 0, 0]
    bar.LabelColor = [0, 0, 0]
    bar.Visibility = 1
    Hide(reader, view)

    place_camera(view, args.view, glyphs[0].GetDataInformation().GetBounds(), args.size)
    Render(view)
    SaveScreenshot(args.output, view, ImageResolution=list(args.size))
    print(f"paraview_screenshot: wrote {args.output}"
          + (f" (t = {time:g} s)" if time is not None else ""))


if __name__ == "__main__":
    main(sys.argv[1:])
