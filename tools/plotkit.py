"""Shared helpers of the rodbed plotting scripts: reading the CSV tables that `rodbed analyse`
writes, a consistent figure style, and the command line every plot_*.py script takes."""

import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display needed
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402


def read_table(path):
    """A CSV table with a header row as a dict of column name -> numpy array.

    Numeric columns become float arrays (empty fields are NaN); others stay strings."""
    with open(path, encoding="utf-8") as f:
        lines = [ln.rstrip("\r\n") for ln in f if ln.strip() and not ln.startswith("#")]
    if not lines:
        raise ValueError(f"{path}: empty table")
    names = [n.strip() for n in lines[0].split(",")]
    rows = [ln.split(",") for ln in lines[1:]]
    table = {}
    for c, name in enumerate(names):
        raw = [r[c].strip() if c < len(r) else "" for r in rows]
        try:
            table[name] = np.array([float(v) if v != "" else np.nan for v in raw])
        except ValueError:
            table[name] = np.array(raw)
    return table


def run_args(description, default_png):
    """The common command line: RUN_DIR [--out PNG]. Tables are read from RUN_DIR/analysis."""
    p = argparse.ArgumentParser(description=description)
    p.add_argument("run_dir", help="run folder (tables in RUN_DIR/analysis/)")
    p.add_argument("--out", help=f"output PNG (default RUN_DIR/analysis/{default_png})")
    a = p.parse_args()
    a.analysis = os.path.join(a.run_dir, "analysis")
    if a.out is None:
        a.out = os.path.join(a.analysis, default_png)
    return a


def need(path):
    """Exits quietly (status 0) when an optional input table is absent."""
    if not os.path.exists(path):
        print(f"skipped: {path} not found")
        sys.exit(0)
    return path


def grid_from_columns(x, z, *values):
    """Reshapes cell columns written x fastest into (nz, nx) arrays; returns xs, zs, arrays."""
    xs = np.unique(x)
    zs = np.unique(z)
    shaped = [np.asarray(v, dtype=float).reshape(len(zs), len(xs)) for v in values]
    return xs, zs, shaped


def save(fig, path):
    os.makedirs(os.path.dirname(os.path.abspath(path)), exist_ok=True)
    fig.savefig(path, dpi=120, bbox_inches="tight")
    plt.close(fig)
    print(f"wrote {path}")


def solids_height_column(table):
    """The column of bed_height_frames.csv with the height below which a share of the solids lie
    (`bed_height_<P>pct_solids_m`) and P as text, or (None, None) when the table has none."""
    for name in table:
        if name.startswith("bed_height_") and name.endswith("pct_solids_m"):
            return name, name[len("bed_height_"):-len("pct_solids_m")]
    return None, None
