#!/usr/bin/python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: debond authors
#
# Plots of DCB runs written by `debond dcb` (docs/virtual-tests.md section 4),
# drawn into OUT_DIR:
#   force-opening.png   pulling force against total opening for every run,
#                       with the beam-theory curve (simple, and the elastic
#                       line of the corrected theory), the paper's Fig. 8;
#   crack-length.png    crack length against opening, with beam theory;
#   interface-traction.png  the interface normal stress (force over the
#                       interface area a bond stands for) at the last opening,
#                       every run on one plot: the distribution's convergence with R;
#   interface-<run>.png normal force of the interface bonds (tension > 0)
#                       against distance ahead of the current crack tip at
#                       the recorded openings, the paper's Fig. 9 (interface.png
#                       when OUT_DIR is the run's own folder).
# `debond dcb` calls it on its run folder (OUT_DIR = RUN_DIR); studies/dcb.toml
# names it as the study's post-processing script, which `debond study` calls
# with the study folder and the completed run folders. Meant to be re-run and
# edited by hand. Run it with /usr/bin/python3: the python3 on PATH may be a
# pyenv without matplotlib.
#
# Usage: plot_dcb.py OUT_DIR [RUN_DIR ...]   (default: every run folder in OUT_DIR)
import argparse
import csv
import json
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402  (after the backend choice)


def read_columns(path):
    """The CSV as {column name: list of floats}."""
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        cols = {h: [] for h in header}
        for row in reader:
            for h, v in zip(header, row):
                cols[h].append(float(v) if v not in ("", "nan") else float("nan"))
    return cols


def label_of(summary):
    return f"R = {summary['radius_m'] * 1e3:g} mm"


def plot_force_opening(runs, out):
    fig, ax = plt.subplots(figsize=(7, 4.8))
    theory = None
    top = 0
    for name in runs:
        h = read_columns(os.path.join(name, "history.csv"))
        s = json.load(open(os.path.join(name, "summary.json")))
        ax.plot([d * 1e3 for d in h["opening_m"]], h["force_N"], lw=1, label=label_of(s))
        theory = theory or (name, s)
        top = max(top, s["results"]["quasi_static_peak_force_N"], s["results"]["peak_force_simple_N"])
    if theory:
        # The beam theory of the finest run (they differ only by the measured E).
        name, s = min(((n, json.load(open(os.path.join(n, "summary.json")))) for n in runs),
                      key=lambda ns: ns[1]["radius_m"])
        b = read_columns(os.path.join(name, "beam_theory.csv"))
        e = s["beam_theory"]["modulus_Pa"] * 1e-9
        ax.plot([d * 1e3 for d in b["opening_m"]], b["force_N"], "k--", lw=1.5,
                label=f"beam theory (E = {e:.1f} GPa)")
        ax.plot([d * 1e3 for d in b["opening_corrected_m"]], b["force_corrected_N"], "k:", lw=1.2,
                label="corrected beam theory (root rotation)")
    ax.set_xlabel("opening (mm)")
    ax.set_ylabel("pulling force (N per m of width)")
    ax.set_title("DCB: force against opening (cf. paper Fig. 8)")
    ax.set_xlim(left=0)
    # The scale of the quasi-static curves; the force spikes of a dynamic
    # crack burst (coarse radii) are cut off.
    ax.set_ylim(0, 1.25 * top)
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=150)
    plt.close(fig)


def plot_crack_length(runs, out):
    fig, ax = plt.subplots(figsize=(7, 4.2))
    last = None
    for name in runs:
        h = read_columns(os.path.join(name, "history.csv"))
        s = json.load(open(os.path.join(name, "summary.json")))
        ax.plot([d * 1e3 for d in h["opening_m"]], [a * 1e3 for a in h["crack_length_m"]], lw=1,
                label=label_of(s))
        last = name
    if last:
        b = read_columns(os.path.join(last, "beam_theory.csv"))
        ax.plot([d * 1e3 for d in b["opening_m"]], [a * 1e3 for a in b["crack_length_m"]], "k--",
                lw=1.5, label="beam theory")
    ax.set_xlabel("opening (mm)")
    ax.set_ylabel("crack length a (mm)")
    ax.set_title("DCB: crack length (first intact interface bond) against opening")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=150)
    plt.close(fig)


def plot_interface(name, out):
    c = read_columns(os.path.join(name, "interface.csv"))
    s = json.load(open(os.path.join(name, "summary.json")))
    fig, ax = plt.subplots(figsize=(7, 4.5))
    openings = sorted(set(c["opening_m"]))
    for d in openings:
        rows = [k for k, o in enumerate(c["opening_m"]) if o == d and c["status"][k] != 2]
        eta = [c["eta_m"][k] * 1e3 for k in rows]
        tension = [c["tension_N"][k] for k in rows]
        ax.plot(eta, tension, marker=".", ms=3, lw=1, label=f"opening {d * 1e3:.2f} mm")
    ax.axhline(0, color="k", lw=0.6)
    ax.set_xlim(-0.2, 8)
    ax.set_xlabel("distance ahead of the crack tip (mm)")
    ax.set_ylabel("interface bond normal force, tension > 0 (N)")
    ax.set_title(f"DCB {label_of(s)}: interface forces ahead of the tip (cf. paper Fig. 9)")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=150)
    plt.close(fig)


def plot_tractions(runs, out):
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for name in runs:
        c = read_columns(os.path.join(name, "interface.csv"))
        s = json.load(open(os.path.join(name, "summary.json")))
        last = max(c["opening_m"])
        rows = [k for k, o in enumerate(c["opening_m"]) if o == last and c["status"][k] != 2]
        ax.plot([c["eta_m"][k] * 1e3 for k in rows], [c["traction_Pa"][k] * 1e-6 for k in rows],
                marker=".", ms=3, lw=1, label=f"{label_of(s)}, opening {last * 1e3:.2f} mm")
    ax.axhline(0, color="k", lw=0.6)
    ax.set_xlim(-0.2, 6)
    ax.set_xlabel("distance ahead of the crack tip (mm)")
    ax.set_ylabel("interface normal stress, tension > 0 (MPa)")
    ax.set_title("DCB: interface stress ahead of the tip for each radius")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=150)
    plt.close(fig)


def main():
    p = argparse.ArgumentParser(description=__doc__)
    p.add_argument("out", help="folder to draw into (a study folder, or a run folder)")
    p.add_argument("runs", nargs="*",
                   help="run folders (default: every folder in OUT_DIR with a summary.json)")
    a = p.parse_args()
    if a.runs:
        # A name of a folder inside OUT_DIR is taken as that folder.
        runs = [r if os.path.isdir(r) else os.path.join(a.out, r) for r in a.runs]
    else:
        runs = sorted(os.path.join(a.out, d) for d in os.listdir(a.out)
                      if os.path.isfile(os.path.join(a.out, d, "summary.json")))
    runs.sort(key=lambda n: -json.load(open(os.path.join(n, "summary.json")))["radius_m"])
    plot_force_opening(runs, os.path.join(a.out, "force-opening.png"))
    plot_crack_length(runs, os.path.join(a.out, "crack-length.png"))
    plot_tractions(runs, os.path.join(a.out, "interface-traction.png"))
    names = []
    for run in runs:
        own = os.path.realpath(run) == os.path.realpath(a.out)
        names.append("interface.png" if own else f"interface-{os.path.basename(os.path.normpath(run))}.png")
        plot_interface(run, os.path.join(a.out, names[-1]))
    print(f"plots in {a.out}: force-opening.png, crack-length.png, interface-traction.png, "
          + ", ".join(names))


if __name__ == "__main__":
    main()
