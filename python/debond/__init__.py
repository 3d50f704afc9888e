# SPDX-License-Identifier: MIT
"""debond from Python: build a scenario, step it, read its particles, bonds and
history as NumPy arrays, or run it into a run folder as `debond run` does.

    import debond
    sim = debond.Simulation("scenarios/main.toml", set={"world.density_scale": 400})
    sim.run_until(displacement=0.5e-6)
    print(sim.displacement, sim.force, sim.pos.shape)
    h = sim.history                      # dict: history.csv column -> array

See docs/python.md for the whole interface.
"""
import os
import tempfile
from collections import namedtuple

from . import _debond, _paths
from ._history import read_history
from ._toml import dumps as _dumps_toml
from ._toml import value as _toml_value

__all__ = [
    "Simulation", "ScenarioError", "BuildError", "RunFailed", "Diagnostic", "run",
    "resume", "read_history", "parse", "toml", "set_threads", "threads", "version",
]

version = _debond.version
set_threads = _debond.set_threads
threads = _debond.threads
# One OpenMP thread unless OMP_NUM_THREADS says otherwise, as the debond
# program does (DESIGN.md: at a few thousand particles the fork/join of a
# parallel step costs more than it gains on few cores).
if not os.environ.get("OMP_NUM_THREADS"):
    set_threads(1)


class Diagnostic(namedtuple("Diagnostic", "file line column key message")):
    """One mistake in a scenario; str() is the line `debond run` prints,
    "file:line:column: key: message"."""
    __slots__ = ()

    def __str__(self):
        key = f"{self.key}: " if self.key else ""
        return f"{self.file}:{self.line}:{self.column}: {key}{self.message}"


class ScenarioError(ValueError):
    """The scenario has mistakes: `.diagnostics` lists them (file, line,
    column, key, message); str() is their lines as `debond run` prints them."""

    def __init__(self, diagnostics, source=None):
        self.diagnostics = list(diagnostics)
        self.source = source  # the TOML text of a scenario given as a dict
        super().__init__("\n".join(str(d) for d in self.diagnostics))


class BuildError(ValueError):
    """The scenario parses but its world cannot be built (e.g. a region that
    holds no particles): `.errors` lists the messages, each naming its file."""

    def __init__(self, errors):
        self.errors = list(errors)
        super().__init__("\n".join(self.errors))


class RunFailed(RuntimeError):
    """The run blew up (a NaN, runaway energy, an unstable time step); the
    message is that of `debond run`. `.status` holds the step's status bits."""

    def __init__(self, message, status=0):
        self.status = status
        super().__init__(message)


def _overrides(values):
    """`set` as --set strings: a dict {"key.path": value} or a list of "k=v"."""
    if values is None:
        return []
    if isinstance(values, dict):
        out = []
        for k, v in values.items():
            out.append(f"{k}={v if isinstance(v, str) else _toml_value(v)}")
        return out
    if isinstance(values, str):
        return [values]
    return [str(v) for v in values]


def _diagnostics(raw, rename=None):
    out = []
    for file, line, column, key, message, _text in raw:
        if rename:
            file = file.replace(*rename)
            message = message.replace(*rename)
        out.append(Diagnostic(file, line, column, key, message))
    return out


class _ScenarioFile:
    """A path to parse: the file itself, or a dict written as TOML into a
    temporary file of `base_dir` (relative paths in it resolve there)."""

    def __init__(self, scenario, base_dir):
        self.text = None
        self.tmp = None
        if isinstance(scenario, dict):
            if "name" not in scenario:  # not the temporary file's name
                scenario = {"name": "scenario", **scenario}
            self.text = _dumps_toml(scenario)
            base = os.path.abspath(base_dir if base_dir is not None else os.getcwd())
            fd, self.tmp = tempfile.mkstemp(prefix=".debond-scenario-", suffix=".toml", dir=base)
            with os.fdopen(fd, "w") as f:
                f.write(self.text)
            self.path = self.tmp
            self.rename = (self.tmp, "<dict>")
        else:
            self.path = os.fspath(scenario)
            self.rename = None

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        if self.tmp:
            os.unlink(self.tmp)


def parse(scenario, set=None, base_dir=None):
    """The resolved scenario as TOML text (what `debond check` prints); raises
    ScenarioError on a mistake."""
    with _ScenarioFile(scenario, base_dir) as f:
        text, raw = _debond.parse(f.path, _overrides(set))
        if text is None:
            raise ScenarioError(_diagnostics(raw, f.rename), f.text)
        return text


class Simulation:
    """One scenario's world, stepped from Python.

    ``Simulation(scenario, set=None, base_dir=None, record_every=None)``:
    `scenario` is a scenario file or a dict of its TOML tables; `set` the
    overrides of ``debond run --set`` ({"blade.velocity": "0.05 m/s"}); a
    dict's relative paths resolve against `base_dir` (default: the current
    folder). `record_every`: history rows every this many steps (default as
    `debond run`: output.record_every, else about 1000 rows over the run).
    """

    def __init__(self, scenario, set=None, base_dir=None, record_every=None, _core=None):
        self._callbacks = []
        if _core is not None:
            self._core = _core
            return
        with _ScenarioFile(scenario, base_dir) as f:
            core, diags, errors = _debond.Core.build(f.path, _overrides(set), record_every or 0)
            if core is None:
                if diags:
                    raise ScenarioError(_diagnostics(diags, f.rename), f.text)
                raise BuildError([e.replace(*f.rename) if f.rename else e for e in errors])
        self._core = core

    # --- files ---------------------------------------------------------------
    @classmethod
    def load(cls, path):
        """A world file (a saved Simulation, a run's final.dbw or specimen.dbw).
        A file not saved by Simulation.save starts a new history and measures
        displacements from its own positions, with no loading (see docs)."""
        core, err = _debond.Core.load(os.fspath(path))
        if core is None:
            raise ValueError(err)
        return cls(None, _core=core)

    def save(self, path):
        """Write the world (and this Simulation's counters) as a world file,
        atomically; Simulation.load continues it bit for bit."""
        self._core.save(os.fspath(path))

    # --- stepping ------------------------------------------------------------
    def every(self, n, fn):
        """Call fn(sim) after every n-th step (counted from the start);
        returning False stops the run. Returns fn (usable as a decorator)."""
        n = int(n)
        if n < 1:
            raise ValueError("every: n must be >= 1")
        if not callable(fn):
            raise TypeError("every: fn must be callable")
        self._callbacks.append((n, fn))
        return fn

    def clear_callbacks(self):
        self._callbacks.clear()

    def _advance(self, limit=-1, displacement=None, time=None, scenario_stop=False,
                 condition=None):
        nan = float("nan")
        taken, status, message, reason = self._core.advance(
            int(limit), nan if displacement is None else float(displacement),
            nan if time is None else float(time), bool(scenario_stop), list(self._callbacks),
            self, condition)
        self.stop_reason = reason
        if status:
            raise RunFailed(message, status)
        return taken

    def step(self):
        """One time step; False when a callback asked to stop."""
        self._advance(1)
        return self.stop_reason != "callback"

    def run(self, n):
        """Up to n steps (fewer when a callback returns False); returns the
        number taken. Raises RunFailed on a blow-up."""
        return self._advance(max(0, int(n)))

    def run_until(self, displacement=None, steps=None, time=None, condition=None):
        """Step until the loading displacement (m) reaches `displacement`,
        `steps` more steps are taken, the simulated time (s) reaches `time`,
        condition(sim) is true, or a callback returns False, whichever comes
        first. With none of them: the scenario's [stop] conditions, as
        `debond run` applies them. Returns the number of steps taken;
        `sim.stop_reason` says why it stopped."""
        if displacement is None and steps is None and time is None and condition is None:
            if not self._core.has_scenario:
                raise ValueError("run_until: a loaded world has no [stop]: give a condition")
            return self._advance(-1, scenario_stop=True)
        return self._advance(-1 if steps is None else max(0, int(steps)), displacement, time,
                             False, condition)

    # --- state ---------------------------------------------------------------
    name = property(lambda self: self._core.name)
    step_count = property(lambda self: self._core.step_count, doc="steps of the world")
    time = property(lambda self: self._core.time, doc="simulated time (s)")
    dt = property(lambda self: self._core.dt, doc="time step (s)")
    thickness = property(lambda self: self._core.thickness, doc="out-of-plane thickness (m)")
    record_every = property(lambda self: self._core.record_every)
    notes = property(lambda self: list(self._core.notes))
    displacement = property(lambda self: self._core.displacement,
                            doc="loading displacement (m), as history.csv's disp_m")
    force = property(lambda self: self._core.force,
                     doc="loading force (N) along and across the loading, as force_x_N, force_y_N")
    peak_force = property(lambda self: self._core.peak_force)
    energy = property(lambda self: self._core.energy, doc="energy ledger terms (J)")
    bond_counts = property(lambda self: self._core.bond_counts)
    group_names = property(lambda self: list(self._core.group_names))
    bond_kind_names = property(lambda self: list(self._core.bond_kind_names))
    zero_copy = property(lambda self: self._core.zero_copy,
                         doc="True when particle and bond arrays are views (see docs)")
    scenario_text = property(lambda self: self._core.scenario_text)

    def __len__(self):
        return self._core.size

    # Particle arrays, in the store's current order (index; `tag` is identity).
    pos = property(lambda self: self._core.particle_array("pos"), doc="centres (N, 2), m")
    vel = property(lambda self: self._core.particle_array("vel"), doc="velocities (N, 2), m/s")
    force_on = property(lambda self: self._core.particle_array("force"),
                        doc="force accumulators of the last step (N, 2), N")
    applied_force = property(lambda self: self._core.particle_array("applied_force"))
    spin = property(lambda self: self._core.particle_array("spin"), doc="rad/s")
    moment = property(lambda self: self._core.particle_array("moment"), doc="N m")
    angle = property(lambda self: self._core.particle_array("angle"), doc="rad")
    radius = property(lambda self: self._core.particle_array("radius"), doc="m")
    mass = property(lambda self: self._core.particle_array("mass"), doc="kg (density-scaled)")
    inertia = property(lambda self: self._core.particle_array("inertia"), doc="kg m^2")
    fixity = property(lambda self: self._core.particle_array("fixity"))
    group = property(lambda self: self._core.particle_array("group"))
    tag = property(lambda self: self._core.particle_array("tag"))
    index_of_tag = property(lambda self: self._core.particle_array("index_of_tag"))
    start = property(lambda self: self._core.start, doc="positions at the start, by tag")

    @property
    def bonds(self):
        """dict: bond model ("contact_bond", "parallel_bond", "softening_bond")
        -> dict of arrays tag_i, tag_j, i, j, kind, normal, shear, moment,
        plastic_disp, dissipated, status (0 intact, 1 yielded, 2 broken)."""
        return self._core.bonds()

    @property
    def contacts(self):
        """dict of copies: i, j (particle indices), shear, kn, ks, mu."""
        return self._core.contacts()

    @property
    def wall_contacts(self):
        return self._core.wall_contacts()

    @property
    def walls(self):
        return self._core.walls()

    @property
    def columns(self):
        return list(self._core.columns)

    @property
    def history(self):
        """dict: history.csv column -> array of the rows recorded so far (a copy)."""
        table = self._core.history
        return {name: table[:, k].copy() for k, name in enumerate(self._core.columns)}

    def __repr__(self):
        return (f"<debond.Simulation {self.name!r}: {len(self)} particles, "
                f"step {self.step_count}, t = {self.time:.4g} s>")


def _driver_result(code, folder, messages):
    if code == 2:
        raise BuildError(messages)
    if code != 0:
        e = RunFailed("\n".join(messages) or f"the run failed (exit code {code})")
        e.folder = folder or None
        raise e
    return folder


def _with_threads(n, fn):
    if not n:
        return fn()
    before = threads()
    set_threads(int(n))
    try:
        return fn()
    finally:
        set_threads(before)


def run(scenario, out=None, set=None, force=False, threads=None, quiet=False, every=None,
        callback=None):
    """Run a scenario file into a run folder as `debond run` does, with the
    library's run driver: the same files (history.csv, summary.json, the
    pictures, final.dbw, the plot) and the same report on stdout (none when
    `quiet`). Returns the run folder.

    `out` is `-o` (default runs/<name>, with a free suffix), `force` is
    `--force`, `set` the --set overrides, `threads` the OpenMP threads of this
    run. `callback(info)` is called every `every` steps with a dict (steps,
    step_count, time, fraction, force, displacement); returning False ends the
    run there (summary.json's status "stopped by the caller ..."). Raises ScenarioError for a
    bad scenario and BuildError when it cannot be built or the folder cannot
    be made (nothing written then), RunFailed when the run fails (its partial
    results are in the error's `.folder`)."""
    if isinstance(scenario, dict):
        raise TypeError("debond.run takes a scenario file (a dict: write it with debond.toml)")
    scenario = os.fspath(scenario)
    overrides = _overrides(set)
    parse(scenario, overrides)  # the scenario's mistakes as a ScenarioError
    if callback is not None and (every is None or int(every) < 1):
        raise ValueError("run: a callback needs every >= 1")
    result = _with_threads(threads, lambda: _debond.run_scenario(
        scenario, overrides, "" if out is None else os.fspath(out), bool(force),
        _paths.source_dir, bool(quiet), int(every or 0), callback))
    return _driver_result(*result)


def resume(folder, threads=None, quiet=False, every=None, callback=None):
    """Continue a stopped run from its checkpoint.dbw, as `debond resume`
    does; the files are those an uninterrupted run writes. Returns the folder."""
    if callback is not None and (every is None or int(every) < 1):
        raise ValueError("resume: a callback needs every >= 1")
    result = _with_threads(threads, lambda: _debond.resume_run(
        os.fspath(folder), _paths.source_dir, bool(quiet), int(every or 0), callback))
    return _driver_result(*result)


def toml(tree):
    """The TOML text of a scenario given as a dict (what Simulation parses)."""
    return _dumps_toml(tree)
