#!/usr/bin/env python3
# SPDX-License-Identifier: MIT
"""The paper's microbond study from Python: the five vise variants
(scenarios/paper/microbond-*.toml), each run into a run folder as
`debond run` does, then the cutting force against the blade's displacement
for all five on one figure (the paper's Fig. 17).

    PYTHONPATH=build/python python3 examples/vise_variants.py --density-scale 300 --out runs/vise

A variant whose folder already holds a summary.json is not run again. With
the real density a variant takes hours; x300 tens of minutes (see
docs/virtual-tests.md). `--stop 0.2um` ends every run early (a quick look,
or a check that everything works).
"""
import argparse
import os
import pathlib
import sys

VARIANTS = ["vertical-7", "vertical-14", "inclined-7", "inclined-14", "inclined-30"]
ROOT = pathlib.Path(__file__).resolve().parent.parent


def label(variant):
    style, angle = variant.split("-")
    return f"{style} {angle} deg"


def run_variants(out, density_scale=None, stop=None, threads=None, variants=VARIANTS):
    """Runs each variant into out/<variant>; returns {variant: folder}."""
    import debond

    folders = {}
    os.makedirs(out, exist_ok=True)
    for v in variants:
        folder = os.path.join(out, v)
        if os.path.exists(os.path.join(folder, "summary.json")):
            folders[v] = folder
            continue
        overrides = {}
        if density_scale is not None:
            overrides["world.density_scale"] = density_scale
        if stop is not None:
            overrides["stop.displacement"] = stop
        scenario = ROOT / "scenarios" / "paper" / f"microbond-{v}.toml"
        print(f"== {v}", flush=True)
        folders[v] = debond.run(scenario, out=folder, set=overrides, force=True, threads=threads)
    return folders


def plot_fig17(histories, path):
    """histories: {variant: dict with disp_m and force_x_N arrays (as
    debond.read_history returns)}. Draws the five cutting-force curves to path."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    for v, h in histories.items():
        ax.plot(h["disp_m"] * 1e6, h["force_x_N"] * 1e-3, label=label(v))
    ax.set_xlabel("cutting displacement (um)")
    ax.set_ylabel("cutting force (kN per m thickness)")
    ax.set_title("Microbond test: five vise variants")
    ax.grid(True, alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=150)
    plt.close(fig)
    return path


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("--out", default="runs/vise-variants", help="folder of the five run folders")
    p.add_argument("--density-scale", type=float, default=None,
                   help="world.density_scale of every run (default: the scenarios')")
    p.add_argument("--stop", default=None,
                   help="stop.displacement of every run, e.g. '0.2 um' (default: 50 um)")
    p.add_argument("--threads", type=int, default=None, help="OpenMP threads per run")
    p.add_argument("--variants", nargs="+", default=VARIANTS, choices=VARIANTS)
    a = p.parse_args(argv)

    import debond

    folders = run_variants(a.out, a.density_scale, a.stop, a.threads, a.variants)
    histories = {v: debond.read_history(f) for v, f in folders.items()}
    fig = plot_fig17(histories, os.path.join(a.out, "fig17-cutting-force.png"))
    print(f"wrote {fig}")
    for v, h in histories.items():
        k = abs(h["force_x_N"]).argmax()
        peak = h["force_x_N"][k] * 1e-3 + 0.0  # no "-0"
        print(f"{v}: peak {peak:.3g} kN/m at {h['disp_m'][k] * 1e6:.2f} um")
    return 0


if __name__ == "__main__":
    sys.exit(main())
