#!/usr/bin/python3
# SPDX-License-Identifier: MIT
# SPDX-FileCopyrightText: debond authors
#
# Smoke test of scripts/plot_history.py: two small history CSVs (one with a
# partial last row, as a running job leaves it) drawn on one plot with two y
# columns and scaled axes; the PNG must exist and be a PNG. Exits 77 (skipped
# under ctest) when /usr/bin/python3 has no matplotlib.
# Usage: /usr/bin/python3 test_plot_history.py PATH/TO/plot_history.py
import os
import subprocess
import sys
import tempfile

try:
    import matplotlib  # noqa: F401
except ImportError:
    print("matplotlib missing: skipped")
    sys.exit(77)


def write_csv(path, slope, partial=False):
    with open(path, "w") as f:
        f.write("time_s,disp_m,force_x_N,energy_J\n")
        for k in range(50):
            d = 1e-6 * k
            f.write(f"{1e-8 * k!r},{d!r},{slope * d!r},{0.5 * slope * d * d!r}\n")
        if partial:
            f.write("5e-07,4")


def main():
    script = sys.argv[1]
    with tempfile.TemporaryDirectory() as tmp:
        a, b = os.path.join(tmp, "a.csv"), os.path.join(tmp, "b.csv")
        write_csv(a, 2e9)
        write_csv(b, 3e9, partial=True)
        out = os.path.join(tmp, "force.png")
        cmd = ["/usr/bin/python3", script, a, "--overlay", b, "--label", "soft", "--label", "stiff",
               "--x", "disp_m", "--y", "force_x_N", "--y", "energy_J", "--xscale", "1e6",
               "--yscale", "1e-3", "--xlabel", "displacement (um)", "--ylabel", "kN/m", "--out", out]
        subprocess.run(cmd, check=True)
        with open(out, "rb") as f:
            assert f.read(8) == b"\x89PNG\r\n\x1a\n", "not a PNG"
        assert os.path.getsize(out) > 5000, "PNG suspiciously small"
        bad = subprocess.run(["/usr/bin/python3", script, a, "--x", "disp_m", "--y", "nope",
                              "--out", out], capture_output=True, text=True)
        assert bad.returncode != 0 and "columns are" in bad.stderr, bad.stderr
    print("plot_history: ok")


if __name__ == "__main__":
    main()
