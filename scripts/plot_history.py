#!/usr/bin/python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: debond authors
#
# Plot curves from debond history CSV files (one header line of column names
# with SI units, e.g. time_s,disp_m,force_x_N, then rows of numbers). One or
# more y columns from one or more files go on one plot, so that the variants
# of a scenario (loading rates, vise angles, particle sizes) can be compared.
# Meant to be re-run and edited by hand. Run it with /usr/bin/python3: the
# python3 on PATH may be a pyenv without matplotlib.
#
# Examples:
#   plot_history.py runs/microbond/history.csv --x disp_m --y force_x_N \
#       --xscale 1e6 --yscale 1e-3 --xlabel "blade displacement (um)" \
#       --ylabel "cutting force (kN/m)" --out force.png
#   plot_history.py a/history.csv --overlay b/history.csv --label "v=0.02" \
#       --label "v=0.1" --x strain --y stress_Pa --yscale 1e-6 --out ss.png
import argparse
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend choice)


def read_columns(path):
    """The CSV as {column name: list of floats}, in file order."""
    with open(path, newline="") as f:
        reader = csv.reader(f)
        try:
            header = [h.strip() for h in next(reader)]
        except StopIteration:
            sys.exit(f"{path}: empty file")
        columns = {name: [] for name in header}
        for line, row in enumerate(reader, start=2):
            if len(row) != len(header):
                # A run still writing (or killed) may leave a partial last row.
                print(f"{path}:{line}: {len(row)} values for {len(header)} columns, skipped",
                      file=sys.stderr)
                continue
            for name, cell in zip(header, row):
                try:
                    columns[name].append(float(cell))
                except ValueError:
                    columns[name].append(math.nan)
    return columns


def pick(columns, name, path):
    if name not in columns:
        sys.exit(f"{path}: no column '{name}'; columns are: {', '.join(columns)}")
    return columns[name]


def parse_args(argv):
    p = argparse.ArgumentParser(description="Plot columns of debond history CSV files.")
    p.add_argument("csv", nargs="+", help="history CSV file(s)")
    p.add_argument("--overlay", action="append", default=[], metavar="CSV",
                   help="another CSV drawn on the same axes (repeatable)")
    p.add_argument("--label", action="append", default=[],
                   help="legend label per file, in order: positional files, then overlays")
    p.add_argument("--x", required=True, help="x column name")
    p.add_argument("--y", action="append", required=True, help="y column name (repeatable)")
    p.add_argument("--xscale", type=float, default=1.0, help="multiply x by this (e.g. 1e6 for m -> um)")
    p.add_argument("--yscale", type=float, default=1.0, help="multiply y by this (e.g. 1e-3 for N -> kN)")
    p.add_argument("--xlabel", help="x axis label (default: the column name)")
    p.add_argument("--ylabel", help="y axis label (default: the column name(s))")
    p.add_argument("--title", default="")
    p.add_argument("--xlim", type=float, nargs=2, metavar=("MIN", "MAX"))
    p.add_argument("--ylim", type=float, nargs=2, metavar=("MIN", "MAX"))
    p.add_argument("--logy", action="store_true", help="logarithmic y axis")
    p.add_argument("--style", default="-", help="matplotlib line style, e.g. '-', '--', 'o-'")
    p.add_argument("--width", type=float, default=6.4, help="figure width (inches)")
    p.add_argument("--height", type=float, default=4.4, help="figure height (inches)")
    p.add_argument("--dpi", type=int, default=150)
    p.add_argument("--out", required=True, help="output image (PNG; .svg and .pdf also work)")
    return p.parse_args(argv)


def main(argv=None):
    args = parse_args(argv)
    files = args.csv + args.overlay
    if len(args.label) > len(files):
        sys.exit(f"{len(args.label)} labels for {len(files)} files")
    labels = args.label + [os.path.basename(os.path.dirname(os.path.abspath(f))) or f
                           for f in files[len(args.label):]]

    fig, ax = plt.subplots(figsize=(args.width, args.height))
    for path, label in zip(files, labels):
        columns = read_columns(path)
        x = [v * args.xscale for v in pick(columns, args.x, path)]
        for ycol in args.y:
            y = [v * args.yscale for v in pick(columns, ycol, path)]
            name = label if len(args.y) == 1 else f"{label}: {ycol}"
            ax.plot(x, y, args.style, label=name, linewidth=1.4, markersize=3)

    ax.set_xlabel(args.xlabel or args.x)
    ax.set_ylabel(args.ylabel or ", ".join(args.y))
    if args.title:
        ax.set_title(args.title)
    if args.xlim:
        ax.set_xlim(*args.xlim)
    if args.ylim:
        ax.set_ylim(*args.ylim)
    if args.logy:
        ax.set_yscale("log")
    ax.grid(True, alpha=0.3)
    if len(files) > 1 or len(args.y) > 1:
        ax.legend(frameon=False)
    fig.tight_layout()
    fig.savefig(args.out, dpi=args.dpi)
    plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main())
