#!/usr/bin/python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: debond authors
#
# The embedded-length study of the 3D microbond test (docs/interface-outputs.md):
# given run folders (each with summary.json and history.csv), draws
#   fmax_vs_area.png   peak force F_max against the embedded area pi d_f L_e,
#                      with the line through the origin of least squares
#                      (its slope is the IFSS a constant strength would give);
#   ifss_vs_length.png apparent IFSS = F_max / (pi d_f L_e) against L_e;
#   force_curves.png   the force-displacement curves of all runs on one plot;
# and prints one table line per run. The defaults read what a debond 3D
# microbond run writes (summary.json "results" -> "microbond": F_max_N,
# IFSS_MPa, embedded_length_m, fibre_radius_m; history.csv: blade_disp_m,
# blade_force_x_N, already whole-specimen forces); the keys and columns are
# options, and a key is looked up in "results" -> "microbond", "results",
# then the top level. Meant to be re-run and edited by hand. Run it with
# /usr/bin/python3: the python3 on PATH may be a pyenv without matplotlib.
#
# Examples:
#   microbond3d_plots.py runs/le-60 runs/le-120 runs/le-180 --out-dir plots
#   microbond3d_plots.py runs/study runs/study/le-60 ...  (as a study's `post`
#       script: the first folder, a study's, holds summary.csv and gets the plots)
#
# Exit 0: plots written; 2: a run folder, file, key or column is missing or
# unreadable (the message names the file and the key).
import argparse
import csv
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend choice)


def fail(message):
    print(f"microbond3d_plots: {message}", file=sys.stderr)
    sys.exit(2)


def lookup(summary, keys):
    """The first of `keys` found in summary["results"]["microbond"], summary["results"] or the
    summary itself, with its key."""
    results = summary.get("results", {})
    results = results if isinstance(results, dict) else {}
    microbond = results.get("microbond", {})
    for key in keys:
        for where in (microbond, results, summary):
            if isinstance(where, dict) and key in where and where[key] is not None:
                return float(where[key]), key
    return None, None


def read_summary(run, args):
    path = os.path.join(run, "summary.json")
    try:
        with open(path) as f:
            summary = json.load(f)
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    except json.JSONDecodeError as e:
        fail(f"{path}:{e.lineno}: not JSON ({e.msg})")
    force, _ = lookup(summary, [args.force_key] + args.force_fallback)
    if force is None:
        fail(f"{path}: no key '{args.force_key}' (nor {', '.join(args.force_fallback)})")
    length, _ = lookup(summary, [args.length_key])
    if length is None:
        fail(f"{path}: no key '{args.length_key}'")
    length_m = length * args.length_unit
    diameter_m = args.fibre_diameter_um * 1e-6
    if args.fibre_radius_key:
        radius, _ = lookup(summary, [args.fibre_radius_key])
        if radius is not None and radius > 0:
            diameter_m = 2 * radius
    area = math.pi * diameter_m * length_m
    ifss, key = lookup(summary, [args.ifss_key])
    if ifss is None:  # from its definition
        ifss = abs(force) / area * 1e-6
    else:
        ifss *= args.ifss_unit * 1e-6
    label = summary.get("name", os.path.basename(os.path.normpath(run)))
    return {"run": run, "label": label, "force_N": abs(force) * args.force_factor,
            "length_um": length_m * 1e6, "area_um2": area * 1e12, "ifss_MPa": ifss}


def read_curve(run, args):
    path = os.path.join(run, "history.csv")
    try:
        with open(path, newline="") as f:
            reader = csv.reader(f)
            header = [h.strip() for h in next(reader, [])]
            for name in (args.x_column, args.y_column):
                if name not in header:
                    fail(f"{path}: no column '{name}'; columns are: {', '.join(header)}")
            ix, iy = header.index(args.x_column), header.index(args.y_column)
            xs, ys = [], []
            for row in reader:
                if len(row) != len(header):
                    continue  # a partial last row of a run still writing
                try:
                    xs.append(float(row[ix]) * args.x_scale)
                    ys.append(float(row[iy]) * args.y_scale * args.force_factor)
                except ValueError:
                    continue
    except OSError as e:
        fail(f"{path}: {e.strerror}")
    return xs, ys


def parse_args(argv):
    p = argparse.ArgumentParser(description="Plots of the 3D microbond embedded-length study.")
    p.add_argument("runs", nargs="+",
                   help="run folders (summary.json, history.csv); a first folder that is a "
                        "study's (summary.csv, no summary.json) is where the plots go")
    p.add_argument("--out-dir", default=None,
                   help="folder for the three PNG files (default: the study folder, else .)")
    p.add_argument("--force-key", default="F_max_N", help="summary key of the peak force (N)")
    p.add_argument("--force-fallback", action="append", default=["peak_force_N"],
                   help="keys tried when --force-key is missing")
    p.add_argument("--ifss-key", default="IFSS_MPa",
                   help="summary key of the apparent IFSS; missing: F_max / (pi d_f L_e)")
    p.add_argument("--ifss-unit", type=float, default=1e6,
                   help="Pa per unit of --ifss-key (1e6 for MPa, 1 for Pa)")
    p.add_argument("--length-key", default="embedded_length_m",
                   help="summary key of the embedded length L_e")
    p.add_argument("--length-unit", type=float, default=1,
                   help="metres per unit of --length-key (1 for m, 1e-6 for um)")
    p.add_argument("--fibre-radius-key", default="fibre_radius_m",
                   help="summary key of r_f in metres (missing: --fibre-diameter-um)")
    p.add_argument("--fibre-diameter-um", type=float, default=28.34,
                   help="d_f (um) where the summary has no fibre radius")
    p.add_argument("--x-column", default="blade_disp_m",
                   help="history column of the displacement")
    p.add_argument("--y-column", default="blade_force_x_N", help="history column of the force")
    p.add_argument("--x-scale", type=float, default=1e6, help="factor on x (1e6: m to um)")
    p.add_argument("--y-scale", type=float, default=1, help="factor on the force column")
    p.add_argument("--force-factor", type=float, default=1,
                   help="factor on every force (e.g. 4 for a quarter model's quarter force)")
    args = p.parse_args(argv)
    if not args.fibre_diameter_um > 0:
        fail("--fibre-diameter-um must be > 0")
    return args


def main(argv):
    args = parse_args(argv)
    first = args.runs[0]
    if (os.path.isfile(os.path.join(first, "summary.csv"))
            and not os.path.exists(os.path.join(first, "summary.json"))):
        args.runs = args.runs[1:]
        if args.out_dir is None:
            args.out_dir = first
        if not args.runs:
            fail(f"{first}: a study folder, but no run folders follow it")
    if args.out_dir is None:
        args.out_dir = "."
    for run in args.runs:
        if not os.path.isdir(run):
            fail(f"{run}: not a run folder")
    points = sorted((read_summary(run, args) for run in args.runs),
                    key=lambda r: r["length_um"])
    os.makedirs(args.out_dir, exist_ok=True)

    print("run,embedded_length_um,embedded_area_um2,F_max_N,ifss_MPa")
    for r in points:
        print(f"{r['run']},{r['length_um']:.6g},{r['area_um2']:.6g},{r['force_N']:.6g},"
              f"{r['ifss_MPa']:.6g}")

    area = [r["area_um2"] for r in points]
    force = [r["force_N"] for r in points]
    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    ax.plot(area, force, "o", label="runs")
    sxx = sum(a * a for a in area)
    if sxx > 0:
        slope = sum(a * f for a, f in zip(area, force)) / sxx  # N per um^2
        top = max(area) * 1.05
        ax.plot([0, top], [0, slope * top], "--", color="0.4",
                label=f"through 0: {slope * 1e6:.1f} MPa")
    ax.set_xlabel("embedded area pi d_f L_e (um^2)")
    ax.set_ylabel("peak force F_max (N)")
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.grid(True, alpha=0.3)
    ax.legend()
    ax.set_title("3D microbond: peak force against embedded area")
    fig.tight_layout()
    fig.savefig(os.path.join(args.out_dir, "fmax_vs_area.png"), dpi=150)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(6.4, 4.8))
    ax.plot([r["length_um"] for r in points], [r["ifss_MPa"] for r in points], "o-")
    ax.set_xlabel("embedded length L_e (um)")
    ax.set_ylabel("apparent IFSS F_max / (pi d_f L_e) (MPa)")
    ax.set_xlim(left=0)
    ax.set_ylim(bottom=0)
    ax.grid(True, alpha=0.3)
    ax.set_title("3D microbond: apparent IFSS against embedded length")
    fig.tight_layout()
    fig.savefig(os.path.join(args.out_dir, "ifss_vs_length.png"), dpi=150)
    plt.close(fig)

    fig, ax = plt.subplots(figsize=(7.2, 4.8))
    for r in points:
        xs, ys = read_curve(r["run"], args)
        ax.plot(xs, ys, label=f"L_e = {r['length_um']:.4g} um")
    ax.set_xlabel("blade displacement (um)")
    ax.set_ylabel("pull-out force (N)")
    ax.grid(True, alpha=0.3)
    ax.legend()
    ax.set_title("3D microbond: force against displacement")
    fig.tight_layout()
    fig.savefig(os.path.join(args.out_dir, "force_curves.png"), dpi=150)
    plt.close(fig)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
