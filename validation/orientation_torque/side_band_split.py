#!/usr/bin/python3
"""The side band of the front-wall orientation split in two: rods whose centre lies within half
a rod length of a side wall (where a rod lying in the wall plane does not fit: its tip would be
in the wall), those between half and one rod length, and the centre. Same front-wall rule as
`rodbed analyse` (centre within d_p of y = 0, axis within 15 deg of the wall plane; docs/model.md
section 17), rods pooled over the snapshots from T0 on.

usage: side_band_split.py RUN_DIR D_P L_P WIDTH T0 [SNAPSHOT_INTERVAL]   (lengths in m, T0 in s)
prints one line per band: rods, share standing (|alpha| < 30 deg), share lying (> 60 deg)."""
import glob
import os
import sys

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy


def main():
    if len(sys.argv) < 6:
        sys.exit(__doc__)
    run = sys.argv[1]
    d_p, l_p, width, t0 = (float(v) for v in sys.argv[2:6])
    interval = float(sys.argv[6]) if len(sys.argv) > 6 else 0.05
    bands = {"within L/2 of a side wall": [0, 0, 0], "L/2 to L": [0, 0, 0], "centre": [0, 0, 0]}
    for path in sorted(glob.glob(os.path.join(run, "snapshots", "rods_*.vtp"))):
        index = int(path.rsplit("_", 1)[1].split(".")[0])
        if index * interval < t0 - 1e-9:
            continue
        reader = vtk.vtkXMLPolyDataReader()
        reader.SetFileName(path)
        reader.Update()
        data = reader.GetOutput()
        centre = vtk_to_numpy(data.GetPoints().GetData())
        axis = vtk_to_numpy(data.GetPointData().GetArray("axis"))
        front = (centre[:, 1] < d_p) & (np.abs(axis[:, 1]) < np.sin(np.radians(15.0)))
        in_plane = axis[front][:, [0, 2]]
        cos_alpha = np.abs(in_plane[:, 1]) / np.linalg.norm(in_plane, axis=1)
        alpha = np.degrees(np.arccos(np.clip(cos_alpha, 0.0, 1.0)))
        to_wall = np.minimum(centre[front, 0], width - centre[front, 0])
        masks = (to_wall < 0.5 * l_p, (to_wall >= 0.5 * l_p) & (to_wall < l_p), to_wall >= l_p)
        for counts, mask in zip(bands.values(), masks):
            counts[0] += int(mask.sum())
            counts[1] += int((alpha[mask] < 30.0).sum())
            counts[2] += int((alpha[mask] > 60.0).sum())
    for name, (rods, standing, lying) in bands.items():
        if rods:
            print(f"{name}: {rods} rods, standing {standing / rods:.3f}, lying {lying / rods:.3f}")


if __name__ == "__main__":
    main()
