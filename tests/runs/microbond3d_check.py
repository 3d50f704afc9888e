#!/usr/bin/env python3
"""Checks a 3D microbond run folder of tests/runs/microbond3d-coarse.toml
(docs/virtual-tests.md, "The microbond test in 3D"); exit 1 with the reason
on the first failed check.

Usage: microbond3d_check.py RUN_FOLDER [EMBEDDED_LENGTH_M] [FIBRE_RADIUS_M]
"""
import csv
import json
import math
import sys


def main():
    d = sys.argv[1]
    le = float(sys.argv[2]) if len(sys.argv) > 2 else 80e-6
    rf = float(sys.argv[3]) if len(sys.argv) > 3 else 14.17e-6
    s = json.load(open(d + "/summary.json"))
    m = s["results"]["microbond"]
    rows = list(csv.DictReader(open(d + "/history.csv")))
    f = [float(r["blade_force_x_N"]) for r in rows]
    u = [float(r["blade_disp_m"]) for r in rows]
    held = [float(r["held_reaction_x_N"]) for r in rows]
    fmax = m["F_max_N"]
    assert m["force_factor"] == 4 and m["symmetry"] == "quarter", m
    # The force rises: a positive peak, the start's force near zero, and the
    # mean force up to the peak well above the start's.
    assert fmax > 0 and abs(f[0]) < 0.05 * fmax, (f[0], fmax)
    ipk = max(range(len(f)), key=lambda i: f[i])
    assert ipk > 0 and sum(f[: ipk + 1]) / (ipk + 1) > 0.2 * fmax, "no rise"
    # IFSS = F_max / (pi d_f L_e), finite and positive.
    ifss = fmax / (math.pi * 2 * rf * le) / 1e6
    assert math.isfinite(m["IFSS_MPa"]) and m["IFSS_MPa"] > 0, m
    assert abs(m["IFSS_MPa"] / ifss - 1) < 1e-9, (m["IFSS_MPa"], ifss)
    # The fibre's stress at F_max, F_max / (pi r_f^2); its bonds do not break
    # (microbond.fibre_breaks defaults to false).
    assert abs(m["fibre_stress_at_F_max_MPa"] / (fmax / (math.pi * rf * rf) / 1e6) - 1) < 1e-9, m
    assert m["fibre_breaks"] is False, m
    assert all(int(r["fibre_broken"]) == 0 for r in rows), "a fibre bond broke"
    # The radial interface pressure column: finite in every row, and the
    # summary's end value is the last row's.
    pr = [float(r["interface_pressure_MPa"]) for r in rows]
    assert all(math.isfinite(x) for x in pr), "interface_pressure_MPa not finite"
    assert abs(m["interface_pressure_end_MPa"] - pr[-1]) <= 1e-9 * max(1.0, abs(pr[-1])), (m, pr[-1])
    # The first damage: an interface bond, or a matrix bond within 3 of the
    # droplet's largest sphere diameters (7 um) of a blade's edge.
    fd = m.get("first_damage")
    assert fd is not None, "no bond yielded or broke"
    assert "interface" in fd["kinds"] or fd["distance_to_blade_edge_m"] < 21e-6, fd
    # The frictionless symmetry walls carry no x-force.
    for w in ("symmetry_y", "symmetry_z"):
        fx = max(abs(float(r[f"wall_{w}_fx_N"])) for r in rows)
        assert fx <= 1e-9 * fmax, (w, fx)
    # The force balance: the held end's reaction against the blade force.
    # On the rising part (the second half of the blade travel to the peak:
    # the first half holds the contact's impact)
    # the held end lags the blade by the time the load takes to cross the
    # droplet and the fibre: with the scaled densities of the coarse
    # specimen (c_matrix ~ 40 m/s over L_e = 80 um, c_fibre ~ 120 m/s over
    # 60 um: 2.5 us, 0.25 um of blade travel at a slope of ~0.05 N/um) about
    # a third of F_max at most; the mean held reaction over the rising part
    # must balance the mean blade force within 30 %. After the peak, where
    # the force changes slowly, within 10 % of F_max.
    i50 = next(i for i in range(len(f)) if u[i] >= 0.5 * u[ipk])
    rise = range(i50, ipk + 1)
    fb = sum(f[i] for i in rise) / len(rise)
    fh = sum(held[i] for i in rise) / len(rise)
    assert -fh / fb > 0.7 and -fh / fb < 1.3, ("rising part: held / blade", fh, fb)
    post = range(ipk + 1, len(f))
    if len(post) >= 10:
        r = sum(f[i] + held[i] for i in post) / len(post)
        assert abs(r) < 0.1 * fmax, ("after the peak: mean of blade + held", r, fmax)
    dev = (m.get("shear_lag") or {}).get("max_relative_deviation")
    print(f"F_max {fmax:.4g} N, IFSS {m['IFSS_MPa']:.4g} MPa, first damage {fd['kinds']}, "
          f"rising part held/blade {-fh / fb:.3f}, shear-lag deviation {dev}")


if __name__ == "__main__":
    try:
        main()
    except AssertionError as e:
        print(f"FAILED: {e}")
        sys.exit(1)
