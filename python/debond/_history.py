# SPDX-License-Identifier: MIT
"""history.csv of a run folder as NumPy arrays."""
import csv
import os

import numpy as np


def read_history(path):
    """The columns of a history.csv (or of the history.csv in a run folder)
    as a dict of column name -> float64 array, in the file's order."""
    if os.path.isdir(path):
        path = os.path.join(path, "history.csv")
    with open(path, newline="") as f:
        rows = list(csv.reader(f))
    if not rows:
        raise ValueError(f"{path}: empty file, no header")
    header, body = rows[0], [r for r in rows[1:] if r]
    for n, r in enumerate(body, start=2):
        if len(r) != len(header):
            raise ValueError(f"{path}:{n}: {len(r)} values for {len(header)} columns")
    data = np.array(body, dtype=np.float64).reshape(len(body), len(header))
    return {name: data[:, k].copy() for k, name in enumerate(header)}
