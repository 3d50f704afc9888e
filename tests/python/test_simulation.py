# SPDX-License-Identifier: MIT
"""The Python module: physics read through the views, errors, callbacks,
zero-copy views and their lifetime, history, save and load."""
import gc
import math
import subprocess

import numpy as np
import pytest

import debond


def two_discs(here, **kw):
    return debond.Simulation(here / "two_discs.toml", **kw)


def test_two_disc_collision_lasts_half_a_period_and_conserves_momentum(here):
    sim = two_discs(here)
    assert len(sim) == 2
    m = sim.mass
    r = sim.radius
    # m = rho pi R^2 t, K_n as given: the contact lasts pi sqrt(m_eff / K_n).
    assert m[0] == pytest.approx(1000 * math.pi * 1e-12 * 1.0, rel=1e-12)
    m_eff = m[0] * m[1] / (m[0] + m[1])
    expected = math.pi * math.sqrt(m_eff / 1e4)
    pos = sim.pos  # a view: it follows the engine without being fetched again
    in_contact = []
    momentum = []

    def watch(s):
        gap = np.linalg.norm(pos[1] - pos[0]) - (r[0] + r[1])
        in_contact.append(gap < 0)
        momentum.append((s.mass[:, None] * s.vel).sum(axis=0))

    sim.every(1, watch)
    sim.run(400)
    assert len(in_contact) == 400
    duration = sum(in_contact) * sim.dt
    assert duration == pytest.approx(expected, abs=2 * sim.dt)
    assert duration == pytest.approx(expected, rel=0.02)
    p = np.array(momentum)
    scale = m[0] * 0.1
    assert np.abs(p).max() < 1e-12 * scale
    # Undamped, frictionless, head on: the discs part with their velocities reversed.
    assert sim.vel[0, 0] == pytest.approx(-0.1, rel=1e-3)
    assert sim.vel[1, 0] == pytest.approx(0.1, rel=1e-3)
    assert abs(sim.vel[:, 1]).max() == 0


def test_particle_arrays_are_zero_copy_read_only_views(here):
    sim = two_discs(here)
    assert sim.zero_copy
    a, b = sim.pos, sim.pos
    assert a.shape == (2, 2) and a.dtype == np.float64
    assert np.shares_memory(a, b)
    assert a.__array_interface__["data"][0] == b.__array_interface__["data"][0]
    assert not a.flags.writeable
    with pytest.raises(ValueError):
        a[0, 0] = 1.0
    before = a.copy()
    sim.run(150)
    # The engine's writes are seen through the view taken before the steps.
    assert not np.array_equal(before, a)
    assert np.array_equal(a, sim.pos)
    for name in ("vel", "spin", "radius", "mass", "tag", "group", "angle", "inertia"):
        x = getattr(sim, name)
        assert np.shares_memory(x, getattr(sim, name)), name
        assert len(x) == 2


def test_a_view_outlives_its_simulation(here):
    sim = two_discs(here)
    sim.run(10)
    pos, radius = sim.pos, sim.radius
    expected = pos.copy()
    del sim
    gc.collect()
    # The array's base keeps the world alive: the memory is still the world's.
    assert pos.base is not None
    assert np.array_equal(pos, expected)
    assert np.all(radius == 1e-6)
    junk = [np.ones(1000) for _ in range(100)]  # reuse of freed memory would show here
    assert np.array_equal(pos, expected) and len(junk) == 100


def test_resorted_stores_hand_out_copies(here):
    sim = two_discs(here, set={"world.sort_interval": 1})
    assert not sim.zero_copy
    a, b = sim.pos, sim.pos
    assert not np.shares_memory(a, b)
    assert np.array_equal(a, b)


def test_bonds_are_views_of_each_model_store(root):
    sim = debond.Simulation(root / "tests/runs/tension-small.toml")
    bonds = sim.bonds
    assert set(bonds) == {"contact_bond", "parallel_bond", "softening_bond"}
    soft = bonds["softening_bond"]
    n = len(soft["tag_i"])
    assert n > 100  # a hexagonal lattice: about three bonds per disc
    assert len(bonds["contact_bond"]["tag_i"]) == 0
    assert np.all(soft["status"] == 0)
    assert np.shares_memory(soft["normal"], sim.bonds["softening_bond"]["normal"])
    assert soft["normal"].strides == (48,)
    # The endpoints are particles, as tags and as current indices.
    assert np.array_equal(sim.tag[soft["i"]], soft["tag_i"])
    assert np.array_equal(sim.tag[soft["j"]], soft["tag_j"])
    d = np.linalg.norm(sim.pos[soft["i"]] - sim.pos[soft["j"]], axis=1)
    rsum = sim.radius[soft["i"]] + sim.radius[soft["j"]]
    assert np.all(np.abs(d - rsum) < 0.1e-6 + 1e-12)
    normal = soft["normal"]
    sim.run(200)
    # The grips pull the strip apart: the bonds carry tension, seen through the old view.
    assert normal.min() < 0
    assert sim.bond_counts["matrix"]["intact"] == n
    c = sim.contacts
    assert set(c) >= {"i", "j", "shear", "kn"}
    assert not np.shares_memory(c["kn"], sim.contacts["kn"])  # contacts are copies


def test_a_bad_key_is_a_scenario_error_at_its_line(tmp_path, program):
    bad = tmp_path / "bad.toml"
    bad.write_text('[world]\nthickness = 1\nthicknes = 2\n\n[stop]\nsteps = 1\n')
    with pytest.raises(debond.ScenarioError) as e:
        debond.Simulation(bad)
    err = e.value
    assert isinstance(err, ValueError)
    assert err.diagnostics
    d = [x for x in err.diagnostics if x.key == "world.thicknes"]
    assert d and d[0].file == str(bad) and d[0].line == 3 and d[0].column == 1
    assert f"{bad}:3:1: world.thicknes:" in str(err)
    # The same lines as the command line's.
    cli = subprocess.run([program, "check", str(bad)], capture_output=True, text=True)
    assert cli.returncode == 2
    for diag in err.diagnostics:
        assert str(diag) in cli.stderr


def test_a_bad_override_is_reported_as_the_command_line(here):
    with pytest.raises(debond.ScenarioError) as e:
        two_discs(here, set={"world.damping.local": 2})
    assert any(d.file == "<command line>" and d.key == "world.damping.local"
               for d in e.value.diagnostics)


def test_a_scenario_from_a_dict(here):
    tree = {
        "name": "dict-discs",
        "world": {"thickness": 1, "damping": {"local": 0}, "time_step": {"fixed": "1e-8 s"}},
        "material": [{"name": "glassy", "density": "1000 kg/m^3",
                      "contact_stiffness": "1e4 N/m", "friction": 0}],
        "group": [{"name": "disc", "material": "glassy"}],
        "specimen": {"kind": "csv", "particles": "two_discs.csv"},
        "stop": {"steps": 400},
    }
    sim = debond.Simulation(tree, base_dir=here)
    assert sim.name == "dict-discs"
    del tree["name"]
    assert debond.Simulation(tree, base_dir=here).name == "scenario"
    assert not list(here.glob(".debond-scenario-*"))  # the temporary file is gone
    ref = two_discs(here)
    sim.run(300)
    ref.run(300)
    assert np.array_equal(sim.pos, ref.pos)
    tree["world"]["thicknes"] = 1
    with pytest.raises(debond.ScenarioError) as e:
        debond.Simulation(tree, base_dir=here)
    assert any(d.file == "<dict>" and d.key == "world.thicknes" for d in e.value.diagnostics)
    assert "thicknes = 1" in e.value.source


def test_a_build_error(here, tmp_path):
    s = (here / "two_discs.toml").read_text().replace("two_discs.csv", str(here / "two_discs.csv"))
    s = s.replace('name = "disc"', 'name = "other"')
    f = tmp_path / "s.toml"
    f.write_text(s)
    with pytest.raises(ValueError) as e:
        debond.Simulation(f)
    assert "disc" in str(e.value)


def test_callbacks_run_every_n_steps_and_can_stop_the_run(here):
    sim = two_discs(here)
    calls = []
    sim.every(10, lambda s: calls.append(s.step_count))
    assert sim.run(95) == 95
    assert calls == list(range(10, 91, 10))

    sim = two_discs(here)
    seen = []

    def stop_at_30(s):
        seen.append(s.step_count)
        return s.step_count < 30

    sim.every(5, stop_at_30)
    assert sim.run(1000) == 30
    assert sim.step_count == 30 and seen == [5, 10, 15, 20, 25, 30]
    assert sim.stop_reason == "callback"


def test_run_until_each_condition(root, here):
    sim = two_discs(here)
    assert sim.run_until(steps=7) == 7
    assert sim.run_until(condition=lambda s: s.vel[0, 0] < 0) > 0
    assert sim.vel[0, 0] < 0 and sim.stop_reason == "condition"
    sim = two_discs(here)
    assert sim.run_until() == 400 and sim.stop_reason == "scenario"
    t = debond.Simulation(root / "tests/runs/tension-small.toml")
    t.run_until(displacement=0.01e-6)
    # The grips move 0.5 m/s x dt a step: it stops at the first step past the target.
    assert 0.01e-6 <= t.displacement < 0.01e-6 + 0.5 * t.dt * (1 + 1e-9)
    assert t.stop_reason == "displacement"


def test_a_blow_up_raises_run_failed(here, program, tmp_path):
    # Discs beyond each other's neighbour skin: no interaction at the start, so a
    # fixed step above the contact's critical step is accepted, and fails at the contact.
    over = {"world.time_step.fixed": "2e-6 s",
            "specimen.particles": str(here / "two_discs_apart.csv")}
    sim = two_discs(here, set=over)
    with pytest.raises(debond.RunFailed) as e:
        sim.run(400)
    assert isinstance(e.value, RuntimeError)
    assert e.value.status & debond._debond.step_failure
    assert "stability limit" in str(e.value)
    assert sim.step_count < 400
    # The message is the command line's.
    cmd = [program, "run", str(here / "two_discs.toml"), "-o", str(tmp_path / "r")]
    for k, v in over.items():
        cmd += ["--set", f"{k}={v}"]
    cli = subprocess.run(cmd, capture_output=True, text=True)
    assert cli.returncode == 1
    assert str(e.value) in cli.stderr
    # Refused at the start where the contact is known then.
    with pytest.raises(debond.BuildError) as e:
        two_discs(here, set={"world.time_step.fixed": "2e-6 s"})
    assert "stability limit" in str(e.value)


def test_history_is_the_command_lines_history(root, tmp_path, program):
    over = {"stop.steps": 60, "output.record_every": 25}
    sim = debond.Simulation(root / "tests/runs/tension-small.toml", set=over)
    assert sim.record_every == 25
    sim.run_until()
    h = sim.history
    assert list(h) == sim.columns
    # The start, every 25 steps, and the end of the run.
    assert np.array_equal(h["step"], [0, 25, 50, 60])
    out = tmp_path / "run"
    cmd = [program, "run", str(root / "tests/runs/tension-small.toml"), "-o", str(out)]
    for k, v in over.items():
        cmd += ["--set", f"{k}={v}"]
    subprocess.run(cmd, check=True, capture_output=True)
    cli = debond.read_history(out)
    assert list(cli) == list(h)
    for name in h:
        assert np.array_equal(cli[name], h[name]), name


def test_default_record_interval_is_the_command_lines(root):
    sim = debond.Simulation(root / "tests/runs/tension-small.toml")
    # About 1000 rows over the run: the steps the stop displacement takes / 1000.
    expected = max(1, math.ceil(0.1e-6 / 0.5 / sim.dt) // 1000)
    assert sim.record_every == expected


def test_save_and_load_continue_bit_for_bit(root, tmp_path):
    a = debond.Simulation(root / "tests/runs/tension-small.toml")
    a.run(50)
    a.save(tmp_path / "w.dbw")
    b = debond.Simulation.load(tmp_path / "w.dbw")
    assert b.step_count == 50 and len(b) == len(a)
    assert b.displacement == a.displacement
    a.run(100)
    b.run(100)
    assert np.array_equal(a.pos, b.pos)
    assert np.array_equal(a.vel, b.vel)
    assert a.force == b.force and a.displacement == b.displacement
    with pytest.raises(ValueError):
        debond.Simulation.load(tmp_path / "missing.dbw")
    (tmp_path / "junk.dbw").write_bytes(b"not a world file")
    with pytest.raises(ValueError):
        debond.Simulation.load(tmp_path / "junk.dbw")
