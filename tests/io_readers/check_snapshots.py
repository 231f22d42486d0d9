#!/usr/bin/env python3
"""Independent check of rodbed's ParaView snapshots with VTK's own XML readers.

usage: check_snapshots.py RUN_DIR EXPECTED.json

EXPECTED holds the state the test wrote (per frame: time, rods with id, shape, position,
orientation quaternion w,x,y,z, velocity, omega, coordination, total length and diameter of the
shape; gas grid and cell fields). The axis is checked against R(q) e_y computed here, the gas
velocity against the linear face fields the test set (u = 1 + 2x, v = -0.5 + 3y, w = 0.7 + 0.1z)
evaluated at cell centres. Exit status 0 when everything matches.
"""
import json
import math
import os
import sys
import xml.etree.ElementTree as ET

from vtkmodules.vtkIOXML import vtkXMLImageDataReader, vtkXMLPolyDataReader
from vtkmodules.util.numpy_support import vtk_to_numpy
import numpy as np

failures = []


def check(condition, what):
    if not condition:
        failures.append(what)


def rotate_ey(q):
    w, x, y, z = q
    # Second column of the rotation matrix of a unit quaternion.
    return np.array([2 * (x * y - w * z), 1 - 2 * (x * x + z * z), 2 * (y * z + w * x)])


def read_binary_header(path):
    with open(path, "rb") as f:
        head = f.read(4096).split(b"<AppendedData")[0].decode()
    return head


def read_pvd(path):
    root = ET.parse(path).getroot()
    check(root.get("type") == "Collection", f"{path}: not a Collection")
    return [(float(d.get("timestep")), d.get("file")) for d in root.iter("DataSet")]


def check_rods(path, frame):
    head = read_binary_header(path)
    check('header_type="UInt64"' in head, f"{path}: header_type is not UInt64")
    check('byte_order="LittleEndian"' in head, f"{path}: not little endian")
    check('format="ascii"' not in head, f"{path}: has ASCII arrays")
    reader = vtkXMLPolyDataReader()
    reader.SetFileName(path)
    reader.Update()
    poly = reader.GetOutput()
    rods = frame["rods"]
    n = len(rods)
    check(poly.GetNumberOfPoints() == n, f"{path}: {poly.GetNumberOfPoints()} points, expected {n}")
    if poly.GetNumberOfPoints() != n:
        return
    pd = poly.GetPointData()

    def arr(name):
        a = pd.GetArray(name)
        check(a is not None, f"{path}: no point array {name}")
        return None if a is None else vtk_to_numpy(a)

    times = poly.GetFieldData().GetArray("TimeValue")
    check(times is not None and times.GetValue(0) == frame["time"], f"{path}: TimeValue")
    pts = vtk_to_numpy(poly.GetPoints().GetData())
    ids, shape, axis = arr("id"), arr("shape"), arr("axis")
    vel, omega, coord = arr("velocity"), arr("omega"), arr("coordination")
    length, diameter, scale = arr("length"), arr("diameter"), arr("glyph_scale")
    check(pd.GetArray("id").GetDataTypeAsString() in ("long", "long long", "idtype"),
          f"{path}: id is {pd.GetArray('id').GetDataTypeAsString()}, expected a 64-bit integer")
    check(pd.GetArray("id").GetDataTypeSize() == 8, f"{path}: id is not 64-bit")
    check(pd.GetArray("coordination").GetDataTypeSize() == 4, f"{path}: coordination is not Int32")
    check(pd.GetArray("shape").GetDataTypeSize() == 4, f"{path}: shape is not Int32")
    for i, r in enumerate(rods):
        tag = f"{path} rod {r['id']}"
        check(ids[i] == r["id"], f"{tag}: id {ids[i]}")
        check(shape[i] == r["shape"], f"{tag}: shape {shape[i]}")
        check(np.array_equal(pts[i], r["position"]), f"{tag}: position {pts[i]} != {r['position']}")
        check(np.array_equal(vel[i], r["velocity"]), f"{tag}: velocity {vel[i]}")
        check(np.array_equal(omega[i], r["omega"]), f"{tag}: omega {omega[i]}")
        check(coord[i] == r["coordination"], f"{tag}: coordination {coord[i]}")
        q = np.array(r["orientation"], dtype=float)
        q /= np.linalg.norm(q)
        expected_axis = rotate_ey(q)
        check(np.allclose(axis[i], expected_axis, rtol=0, atol=1e-14),
              f"{tag}: axis {axis[i]} != R(q) e_y = {expected_axis}")
        check(abs(np.linalg.norm(axis[i]) - 1) < 1e-14, f"{tag}: axis not unit")
        check(math.isclose(length[i], r["length"], rel_tol=1e-14), f"{tag}: length {length[i]}")
        check(math.isclose(diameter[i], r["diameter"], rel_tol=1e-14), f"{tag}: diameter {diameter[i]}")
        check(np.allclose(scale[i], [r["length"], r["diameter"], r["diameter"]], rtol=1e-14, atol=0),
              f"{tag}: glyph_scale {scale[i]}")


def check_gas(path, frame):
    head = read_binary_header(path)
    check('header_type="UInt64"' in head and 'format="ascii"' not in head, f"{path}: not UInt64 binary")
    reader = vtkXMLImageDataReader()
    reader.SetFileName(path)
    reader.Update()
    img = reader.GetOutput()
    g = frame["gas"]
    nx, ny, nz = g["cells"]
    lx, ly, lz = g["length"]
    h = np.array([lx / nx, ly / ny, lz / nz])
    check(img.GetDimensions() == (nx + 1, ny + 1, nz + 1), f"{path}: dimensions {img.GetDimensions()}")
    check(np.allclose(img.GetSpacing(), h, rtol=1e-15, atol=0), f"{path}: spacing {img.GetSpacing()}")
    check(img.GetNumberOfCells() == nx * ny * nz, f"{path}: {img.GetNumberOfCells()} cells")
    cd = img.GetCellData()
    for name in ("voidage", "pressure"):
        a = cd.GetArray(name)
        check(a is not None and np.array_equal(vtk_to_numpy(a), g[name]), f"{path}: {name}")
    sv = cd.GetArray("solids_velocity")
    check(sv is not None and np.array_equal(vtk_to_numpy(sv), g["solids_velocity"]), f"{path}: solids_velocity")
    gv = vtk_to_numpy(cd.GetArray("gas_velocity"))
    for k in range(nz):
        for j in range(ny):
            for i in range(nx):
                c = i + nx * (j + ny * k)
                # Let VTK say where the cell is: the centre of its bounds.
                b = img.GetCell(c).GetBounds()
                x, y, z = (b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2
                expected = [1 + 2 * x, -0.5 + 3 * y, 0.7 + 0.1 * z]
                check(np.allclose(gv[c], expected, rtol=1e-12, atol=1e-12),
                      f"{path}: gas_velocity of cell ({i},{j},{k}) {gv[c]} != {expected}")


def main():
    run_dir, expected_path = sys.argv[1], sys.argv[2]
    with open(expected_path) as f:
        expected = json.load(f)
    snap = os.path.join(run_dir, "snapshots")
    rods = read_pvd(os.path.join(snap, "rods.pvd"))
    check([t for t, _ in rods] == [fr["time"] for fr in expected["frames"]], f"rods.pvd times {rods}")
    for (t, name), frame in zip(rods, expected["frames"]):
        check_rods(os.path.join(snap, name), frame)
    gas_frames = [fr for fr in expected["frames"] if "gas" in fr]
    gas = read_pvd(os.path.join(snap, "gas.pvd")) if gas_frames else []
    check([t for t, _ in gas] == [fr["time"] for fr in gas_frames], f"gas.pvd times {gas}")
    for (t, name), frame in zip(gas, gas_frames):
        check_gas(os.path.join(snap, name), frame)
    for f in failures:
        print("FAIL:", f)
    print(f"check_snapshots: {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
