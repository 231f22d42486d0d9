#!/usr/bin/env python3
"""Loads a rodbed time series as a reader of CSV with a header would, by column name.

usage: check_timeseries.py FILE ROWS [COLUMN:LAST_VALUE ...]

Checks the number of rows and the last value of the named columns. Uses pandas when installed,
else numpy.genfromtxt with names from the header. Exit status 0 when all match.
"""
import sys

import numpy as np


def load(path):
    try:
        import pandas

        frame = pandas.read_csv(path)
        return {c: frame[c].to_numpy() for c in frame.columns}
    except ImportError:
        data = np.genfromtxt(path, delimiter=",", names=True)
        return {c: np.atleast_1d(data[c]) for c in data.dtype.names}


def main():
    path, rows = sys.argv[1], int(sys.argv[2])
    columns = load(path)
    failures = []
    for name, values in columns.items():
        if len(values) != rows:
            failures.append(f"column {name} has {len(values)} rows, expected {rows}")
    for spec in sys.argv[3:]:
        name, value = spec.split(":")
        if name not in columns:
            failures.append(f"no column {name} in {list(columns)}")
        elif columns[name][-1] != float(value):
            failures.append(f"last {name} is {columns[name][-1]}, expected {value}")
    for f in failures:
        print("FAIL:", f)
    print(f"check_timeseries: {len(failures)} failures")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
