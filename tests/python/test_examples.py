# SPDX-License-Identifier: MIT
"""examples/vise_variants.py: its figure from small histories, and
debond.run / read_history on a small scenario."""
import importlib.util
import json
import subprocess

import numpy as np
import pytest

import debond


def load_example(root):
    spec = importlib.util.spec_from_file_location("vise_variants",
                                                  root / "examples" / "vise_variants.py")
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_fig17_draws_five_curves(root, tmp_path):
    pytest.importorskip("matplotlib")
    ex = load_example(root)
    d = np.linspace(0, 50e-6, 20)
    hist = {v: {"disp_m": d, "force_x_N": (k + 1) * 1e3 * np.sin(d / 50e-6 * np.pi)}
            for k, v in enumerate(ex.VARIANTS)}
    out = ex.plot_fig17(hist, tmp_path / "fig17.png")
    data = (tmp_path / "fig17.png").read_bytes()
    assert out == tmp_path / "fig17.png" and data[:8] == b"\x89PNG\r\n\x1a\n"
    assert ex.label("inclined-30") == "inclined 30 deg"


def test_the_example_lists_the_shipped_variants(root):
    ex = load_example(root)
    for v in ex.VARIANTS:
        assert (root / "scenarios" / "paper" / f"microbond-{v}.toml").is_file()


def test_run_writes_the_command_lines_run_folder(root, tmp_path, program):
    out = tmp_path / "platen"
    folder = debond.run(root / "tests/runs/platen-disc.toml", out=out,
                        set={"stop.displacement": "0.02 um"}, quiet=True)
    assert folder == str(out)
    for f in ("history.csv", "summary.json", "scenario.toml", "final.dbw", "start.png"):
        assert (out / f).is_file(), f
    h = debond.read_history(out)
    s = json.loads((out / "summary.json").read_text())
    assert s["status"] == "completed"
    assert h["disp_m"][-1] >= 0.02e-6
    assert s["results"]["final_displacement_m"] == pytest.approx(h["disp_m"][-1], rel=1e-12)
    # The program's run of the same scenario writes the same history, byte for byte.
    subprocess.run([program, "run", str(root / "tests/runs/platen-disc.toml"), "-o",
                    str(tmp_path / "cli"), "--set", "stop.displacement=0.02 um"],
                   check=True, capture_output=True)
    assert (tmp_path / "cli" / "history.csv").read_bytes() == (out / "history.csv").read_bytes()
    # An existing folder is refused unless force, which takes the next free name.
    with pytest.raises(debond.BuildError):
        debond.run(root / "tests/runs/platen-disc.toml", out=out, quiet=True,
                   set={"stop.displacement": "0.02 um"})
    again = debond.run(root / "tests/runs/platen-disc.toml", out=out, force=True, quiet=True,
                       set={"stop.displacement": "0.02 um"})
    assert again != str(out)
    with pytest.raises(debond.ScenarioError):
        debond.run(root / "tests/runs/platen-disc.toml", out=tmp_path / "x",
                   set={"stop.displacment": "1 um"})
    assert not (tmp_path / "x").exists()


def test_a_run_callback_sees_the_run_and_can_stop_it(root, tmp_path):
    seen = []

    def cb(info):
        seen.append(info["steps"])
        return info["steps"] < 30

    out = debond.run(root / "tests/runs/platen-disc.toml", out=tmp_path / "r", quiet=True,
                     every=10, callback=cb)
    assert seen == [10, 20, 30]
    s = json.loads((tmp_path / "r" / "summary.json").read_text())
    assert s["steps"] == 30 and s["status"].startswith("stopped")
    assert out == str(tmp_path / "r")
    # A finished run has nothing to resume.
    with pytest.raises(debond.BuildError) as e:
        debond.resume(out, quiet=True)
    assert "nothing to resume" in str(e.value)


def test_a_failing_run_raises_run_failed_with_its_folder(here, tmp_path):
    over = {"world.time_step.fixed": "2e-6 s",
            "specimen.particles": str(here / "two_discs_apart.csv")}
    with pytest.raises(debond.RunFailed) as e:
        debond.run(here / "two_discs.toml", out=tmp_path / "f", set=over, quiet=True)
    assert "stability limit" in str(e.value)
    assert e.value.folder == str(tmp_path / "f")
    assert (tmp_path / "f" / "summary.json").is_file()
