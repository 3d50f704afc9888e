// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// _debond: the library's scenario parser, world builder, step and history
// row bound for Python (docs/python.md). The pure-Python package `debond`
// wraps it: exceptions, dict scenarios, callbacks and run folders live there.
// Particle and bond arrays are handed out as read-only NumPy views whose base
// is the Core object, so a view keeps its World alive. A view points into a
// store only where that store is never reallocated after the build: the
// particle and bond stores are sized once at installation and change their
// buffers only when re-sorted along the Hilbert curve (world.sort_interval >
// 0), in which case every array is a copy. Contacts are rebuilt as the
// particles move and are always copied.
#include <omp.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstddef>
#include <cstring>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "report/world_report.h"
#include "run/run_driver.h"
#include "scenario/parse.h"
#include "setup/build_world.h"
#include "world/world.h"
#include "world/world_file.h"

namespace py = pybind11;

namespace debond {
namespace {

static_assert(sizeof(Vec2) == 2 * sizeof(double), "Vec2 is two packed doubles");

/// The first line of the extra state this module stores in a world file.
constexpr const char* kExtraHeader = "debond-python 1";

/// One World being stepped from Python, with what a run measures beside it.
struct Core {
  std::optional<ScenarioDef> def;  ///< absent for a world loaded from a file
  World world;
  Loading loading;
  std::vector<Vec2> start;  ///< particle positions at the start, by tag
  std::int64_t recordEvery = 1;
  std::int64_t steps = 0;  ///< steps taken since the start (build or the saved run)
  std::vector<std::string> columns;
  std::vector<double> history;  ///< rows of `columns`, flat
  std::int64_t lastRowStep = -1;
  Real peakForce = 0, peakDisp = 0;
  std::vector<std::string> notes;

  void record() {
    const std::vector<double> row = historyRow(world, loading, start);
    history.insert(history.end(), row.begin(), row.end());
    lastRowStep = world.stepCount;
  }

  /// Arrays share memory with the stores unless a re-sort may reallocate them.
  bool zeroCopy() const { return world.settings.sortInterval == 0; }

  std::string encodeExtra() const {
    std::ostringstream o;
    o.precision(17);
    o << kExtraHeader << '\n'
      << steps << ' ' << recordEvery << ' ' << peakForce << ' ' << peakDisp << ' '
      << loading.bladeWall << ' ' << loading.wall << ' ' << loading.speed << '\n';
    for (const auto* v : {&loading.driven, &loading.held}) {
      o << v->size();
      for (auto x : *v) o << ' ' << x;
      o << '\n';
    }
    o << start.size();
    for (auto x : start) o << ' ' << x.x << ' ' << x.y;
    o << '\n';
    return o.str();
  }

  /// Reads encodeExtra's text; an empty string on success.
  std::string decodeExtra(const std::string& text) {
    std::istringstream in(text);
    std::string header;
    std::getline(in, header);
    if (header != kExtraHeader) return "not written by the Python module";
    in >> steps >> recordEvery >> peakForce >> peakDisp >> loading.bladeWall >> loading.wall >>
        loading.speed;
    const std::size_t n = world.particles.size(), walls = world.walls.size();
    if (!in || steps < 0 || recordEvery < 1 || loading.bladeWall < -1 ||
        loading.bladeWall >= int(walls) || loading.wall < -1 || loading.wall >= int(walls))
      return "its counters are unreadable or out of range";
    for (auto* v : {&loading.driven, &loading.held}) {
      long long count = -1;
      in >> count;
      if (!in || count < 0 || std::size_t(count) > n) return "a tag list is unreadable";
      v->resize(std::size_t(count));
      for (auto& t : *v) {
        long long x = -1;
        in >> x;
        if (!in || x < 0 || std::size_t(x) >= n) return "a tag is not one of the particles";
        t = std::uint32_t(x);
      }
    }
    long long count = -1;
    in >> count;
    if (!in || count < 0 || std::size_t(count) != n) return "the start positions do not match";
    start.resize(n);
    for (auto& x : start)
      if (!(in >> x.x >> x.y)) return "a start position is unreadable";
    return {};
  }
};

/// Start positions by tag.
std::vector<Vec2> startPositions(const World& w) {
  std::vector<Vec2> start(w.particles.size());
  for (std::size_t p = 0; p < w.particles.size(); ++p)
    start[w.particles.tag[p]] = w.particles.pos[p];
  return start;
}

/// `base` + `offset` bytes, or null for an empty store (no arithmetic on null).
const char* field(const void* base, std::size_t offset) {
  return base ? static_cast<const char*>(base) + offset : nullptr;
}

void markReadOnly(py::array& a) {
  py::detail::array_proxy(a.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
}

/// An array of `shape` over `count` elements of T at `data` (byte stride
/// `stride` between elements; a trailing dimension of `inner` Ts), a
/// read-only view kept alive by `owner` where `view`, else a copy.
template <class T>
py::array makeArray(py::handle owner, bool view, const void* data, std::size_t count,
                    std::size_t stride, std::size_t inner = 0) {
  std::vector<py::ssize_t> shape{py::ssize_t(count)};
  std::vector<py::ssize_t> strides{py::ssize_t(stride)};
  if (inner > 0) {
    shape.push_back(py::ssize_t(inner));
    strides.push_back(py::ssize_t(sizeof(T)));
  }
  if (view && count > 0) {
    py::array a(py::dtype::of<T>(), shape, strides, data, owner);
    markReadOnly(a);
    return a;
  }
  py::array_t<T> a(shape);
  auto* out = reinterpret_cast<char*>(a.mutable_data());
  const auto* in = static_cast<const char*>(data);
  const std::size_t row = inner > 0 ? inner * sizeof(T) : sizeof(T);
  for (std::size_t k = 0; k < count; ++k) std::memcpy(out + k * row, in + k * stride, row);
  return a;
}

template <class T>
py::array vectorArray(py::handle owner, bool view, const std::vector<T>& v) {
  return makeArray<T>(owner, view, v.data(), v.size(), sizeof(T));
}

py::array vec2Array(py::handle owner, bool view, const std::vector<Vec2>& v) {
  return makeArray<double>(owner, view, v.data(), v.size(), sizeof(Vec2), 2);
}

py::list diagnosticsList(const std::vector<Diagnostic>& errors) {
  py::list out;
  for (const Diagnostic& d : errors)
    out.append(py::make_tuple(d.file, d.line, d.column, d.key, d.message, formatDiagnostic(d)));
  return out;
}

/// Steps until a stop; returns (steps taken, failure bits, message, reason).
/// `limit` < 0: no step limit. `untilDisp`, `untilTime`: NaN for none.
/// `callbacks`: (every, fn) pairs; fn(owner) returning False stops the run.
/// `condition`: None or fn(owner) returning true to stop (after a step).
py::tuple advance(Core& c, std::int64_t limit, double untilDisp, double untilTime,
                  bool scenarioStop, const py::list& callbacks, py::object owner,
                  py::object condition) {
  World& w = c.world;
  std::vector<std::pair<std::int64_t, py::object>> cbs;
  for (py::handle h : callbacks) {
    auto t = h.cast<py::tuple>();
    cbs.emplace_back(t[0].cast<std::int64_t>(), py::reinterpret_borrow<py::object>(t[1]));
  }
  const StopDef stop = c.def ? c.def->stop : StopDef{};
  const std::int64_t first = c.steps;
  auto scenarioDone = [&](Real disp) {
    if (!scenarioStop) return false;
    // As the run driver decides it: the fraction of each condition reaching 1.
    double f = 0;
    if (stop.steps > 0) f = std::max(f, double(c.steps) / double(stop.steps));
    if (stop.displacement > 0) f = std::max(f, double(disp / stop.displacement));
    if (stop.time > 0) f = std::max(f, double(w.time / stop.time));
    return f >= 1;
  };
  std::int64_t taken = 0;
  std::string reason = "steps";
  while (true) {
    const Real disp = loadingDisplacement(w, c.loading, c.start);
    if (limit >= 0 && taken >= limit) break;
    if (!std::isnan(untilDisp) && disp >= untilDisp) {
      reason = "displacement";
      break;
    }
    if (!std::isnan(untilTime) && w.time >= untilTime) {
      reason = "time";
      break;
    }
    if (scenarioDone(disp)) {
      reason = "scenario";
      break;
    }
    const std::uint32_t s = step(w);
    ++c.steps;
    ++taken;
    if (s & kStepFailure) {
      if (w.stepCount != c.lastRowStep) c.record();
      return py::make_tuple(taken, s, describeStatus(w, s), "failed");
    }
    const Real force = loadingForce(w, c.loading).x;
    const Real now = loadingDisplacement(w, c.loading, c.start);
    if (std::abs(force) > std::abs(c.peakForce)) {
      c.peakForce = force;
      c.peakDisp = now;
    }
    if (c.steps % c.recordEvery == 0) c.record();
    bool stopNow = false;
    for (auto& [every, fn] : cbs)
      if (c.steps % every == 0) {
        py::object r = fn(owner);
        if (r.is(py::bool_(false))) {
          stopNow = true;
          reason = "callback";
        }
      }
    if (!stopNow && !condition.is_none() && py::bool_(condition(owner))) {
      stopNow = true;
      reason = "condition";
    }
    if (!stopNow && scenarioStop && stop.forceDropFraction > 0 && std::abs(c.peakForce) > 0 &&
        std::abs(force) < stop.forceDropFraction * std::abs(c.peakForce) &&
        now > 1.5 * c.peakDisp) {
      stopNow = true;
      reason = "scenario";
    }
    if (stopNow) break;
    if ((c.steps - first) % 256 == 0 && PyErr_CheckSignals() != 0) throw py::error_already_set();
  }
  // The run's end by its scenario: the final row, unless the last step wrote
  // it, as the run driver ends history.csv.
  if (reason == "scenario" && w.stepCount != c.lastRowStep) c.record();
  return py::make_tuple(taken, 0u, std::string(), reason);
}

std::shared_ptr<Core> fromBuild(ScenarioDef def, BuildResult built, std::int64_t recordEvery) {
  auto c = std::make_shared<Core>();
  c->world = std::move(built.world);
  c->loading = std::move(built.loading);
  c->notes = std::move(built.notes);
  c->start = startPositions(c->world);
  // The history interval of `debond run`: about 1000 rows over the run.
  if (recordEvery <= 0) recordEvery = def.output.recordEvery;
  if (recordEvery <= 0) {
    const Real speed = std::abs(c->loading.speed) > 0 ? std::abs(c->loading.speed) : 1;
    std::int64_t estimated = def.stop.steps;
    if (estimated == 0 && def.stop.displacement > 0)
      estimated = std::int64_t(std::ceil(def.stop.displacement / speed / c->world.dt));
    if (estimated == 0 && def.stop.time > 0)
      estimated = std::int64_t(std::ceil(def.stop.time / c->world.dt));
    recordEvery = std::max<std::int64_t>(1, estimated / 1000);
  }
  c->recordEvery = recordEvery;
  c->def = std::move(def);
  c->columns = historyColumns(c->world);
  c->record();
  return c;
}

py::dict bondStores(py::handle owner, Core& c) {
  py::dict out;
  const bool view = c.zeroCopy();
  forEachStore(c.world.bonds, [&](auto& store) {
    using Model = typename std::remove_cvref_t<decltype(store)>::Model;
    py::dict d;
    d["tag_i"] = vectorArray(owner, view, store.tagI);
    d["tag_j"] = vectorArray(owner, view, store.tagJ);
    d["i"] = vectorArray(owner, view, store.i);
    d["j"] = vectorArray(owner, view, store.j);
    d["kind"] = vectorArray(owner, view, store.kind);
    const void* base = store.state.data();
    const std::size_t n = store.size(), stride = sizeof(BondState);
    d["normal"] =
        makeArray<double>(owner, view, field(base, offsetof(BondState, normal)), n, stride);
    d["shear"] = makeArray<double>(owner, view, field(base, offsetof(BondState, shear)), n, stride);
    d["moment"] =
        makeArray<double>(owner, view, field(base, offsetof(BondState, moment)), n, stride);
    d["plastic_disp"] =
        makeArray<double>(owner, view, field(base, offsetof(BondState, plasticDisp)), n, stride);
    d["dissipated"] =
        makeArray<double>(owner, view, field(base, offsetof(BondState, dissipated)), n, stride);
    static_assert(sizeof(BondStatus) == 1);
    d["status"] =
        makeArray<std::uint8_t>(owner, view, field(base, offsetof(BondState, status)), n, stride);
    out[py::str(std::string(Model::kName))] = d;
  });
  return out;
}

/// A run of the library's driver with the GIL held: `fn(info)` every
/// `every` steps (False ends the run), and Ctrl-C ends it too (the
/// KeyboardInterrupt is raised after the driver has written its files).
/// Returns (code, folder, messages).
template <class Call>
py::tuple driverRun(bool quiet, std::int64_t every, py::object fn, Call call) {
  RunHooks hooks;
  hooks.out = quiet ? nullptr : stdout;
  RunProgress last;
  hooks.progress = [&](const RunProgress& p) { last = p; };
  std::optional<py::error_already_set> raised;
  // Signals are looked at every 1000 steps where no callback is asked for.
  hooks.callbackEvery = fn.is_none() ? 1000 : every;
  hooks.callback = [&](World& w, std::int64_t steps) {
    if (PyErr_CheckSignals() != 0) {
      raised.emplace();
      return false;
    }
    if (fn.is_none()) return true;
    try {
      py::dict info;
      info["steps"] = steps;
      info["time"] = w.time;
      info["step_count"] = w.stepCount;
      info["fraction"] = last.fraction;
      info["force"] = last.force;
      info["displacement"] = last.displacement;
      return !fn(info).is(py::bool_(false));
    } catch (py::error_already_set& e) {
      raised.emplace(std::move(e));
      return false;
    }
  };
  std::fflush(stdout);
  RunOutcome outcome = call(hooks);
  std::fflush(stdout);
  if (raised) throw std::move(*raised);
  return py::make_tuple(outcome.code, outcome.dir.string(), outcome.messages);
}

}  // namespace
}  // namespace debond

PYBIND11_MODULE(_debond, m) {
  using namespace debond;
  m.doc() = "debond's engine (use the `debond` package)";
  m.attr("version") = DEBOND_VERSION;
  m.attr("step_failure") = kStepFailure;

  m.def(
      "parse",
      [](const std::string& path, const std::vector<std::string>& overrides) {
        ParseResult r = parseScenario(path, overrides);
        py::object text =
            r.scenario ? py::object(py::str(formatScenario(*r.scenario))) : py::none();
        return py::make_tuple(text, diagnosticsList(r.errors));
      },
      py::arg("path"), py::arg("overrides"),
      "(resolved TOML text or None, diagnostics as (file, line, column, key, message, text))");

  m.def(
      "run_scenario",
      [](const std::string& scenario, const std::vector<std::string>& overrides,
         const std::string& out, bool force, const std::string& sourceDir, bool quiet,
         std::int64_t every, py::object fn) {
        RunRequest r{scenario, overrides, out, force, sourceDir};
        return driverRun(quiet, every, fn, [&](const RunHooks& h) { return runScenario(r, h); });
      },
      py::arg("scenario"), py::arg("overrides"), py::arg("out"), py::arg("force"),
      py::arg("source_dir"), py::arg("quiet"), py::arg("every"), py::arg("fn"));
  m.def(
      "resume_run",
      [](const std::string& dir, const std::string& sourceDir, bool quiet, std::int64_t every,
         py::object fn) {
        return driverRun(quiet, every, fn,
                         [&](const RunHooks& h) { return resumeRun(dir, sourceDir, h); });
      },
      py::arg("dir"), py::arg("source_dir"), py::arg("quiet"), py::arg("every"), py::arg("fn"));
  m.def(
      "set_threads", [](int n) { omp_set_num_threads(n); }, py::arg("n"));
  m.def("threads", [] { return omp_get_max_threads(); });

  py::class_<Core, std::shared_ptr<Core>>(m, "Core")
      .def_static(
          "build",
          [](const std::string& path, const std::vector<std::string>& overrides,
             std::int64_t recordEvery) {
            ParseResult r = parseScenario(path, overrides);
            if (!r.scenario)
              return py::make_tuple(py::none(), diagnosticsList(r.errors), py::list());
            BuildResult built = buildWorld(*r.scenario);
            if (!built.errors.empty())
              return py::make_tuple(py::none(), py::list(), py::cast(built.errors));
            return py::make_tuple(py::cast(fromBuild(*r.scenario, std::move(built), recordEvery)),
                                  py::list(), py::list());
          },
          py::arg("path"), py::arg("overrides"), py::arg("record_every"))
      .def_static(
          "load",
          [](const std::string& path) {
            auto c = std::make_shared<Core>();
            std::string extra;
            if (std::string err = loadWorld(path, c->world, &extra); !err.empty())
              return py::make_tuple(py::none(), err);
            restoreDerived(c->world);
            if (!extra.empty() && extra.rfind(kExtraHeader, 0) == 0) {
              if (std::string why = c->decodeExtra(extra); !why.empty())
                return py::make_tuple(py::none(),
                                      path + ": the Python state of the file is unusable: " + why);
            } else {
              c->start = startPositions(c->world);
            }
            c->columns = historyColumns(c->world);
            c->record();
            return py::make_tuple(py::cast(c), std::string());
          },
          py::arg("path"))
      .def("save", [](const Core& c,
                      const std::string& path) { saveWorld(path, c.world, c.encodeExtra()); })
      .def("advance", &advance, py::arg("limit"), py::arg("until_disp"), py::arg("until_time"),
           py::arg("scenario_stop"), py::arg("callbacks"), py::arg("owner"), py::arg("condition"))
      .def_readonly("record_every", &Core::recordEvery)
      .def_readonly("steps", &Core::steps)
      .def_readonly("notes", &Core::notes)
      .def_readonly("peak_force", &Core::peakForce)
      .def_readonly("peak_displacement", &Core::peakDisp)
      .def_property_readonly("zero_copy", &Core::zeroCopy)
      .def_property_readonly("has_scenario", [](const Core& c) { return c.def.has_value(); })
      .def_property_readonly("scenario_text",
                             [](const Core& c) {
                               return c.def ? py::object(py::str(formatScenario(*c.def)))
                                            : py::object(py::none());
                             })
      .def_property_readonly("name", [](const Core& c) { return c.def ? c.def->name : ""; })
      .def_property_readonly("step_count", [](const Core& c) { return c.world.stepCount; })
      .def_property_readonly("time", [](const Core& c) { return c.world.time; })
      .def_property_readonly("dt", [](const Core& c) { return c.world.dt; })
      .def_property_readonly("thickness", [](const Core& c) { return c.world.settings.thickness; })
      .def_property_readonly("size", [](const Core& c) { return c.world.particles.size(); })
      .def_property_readonly("group_names", [](const Core& c) { return c.world.groupNames; })
      .def_property_readonly("bond_kind_names", [](const Core& c) { return c.world.bondKindNames; })
      .def_property_readonly(
          "displacement",
          [](const Core& c) { return loadingDisplacement(c.world, c.loading, c.start); })
      .def_property_readonly("force",
                             [](const Core& c) {
                               const Vec2 f = loadingForce(c.world, c.loading);
                               return py::make_tuple(f.x, f.y);
                             })
      .def_property_readonly("energy",
                             [](Core& c) {
                               updateStrainEnergy(c.world);
                               py::dict d;
                               const auto names = energyColumns();
                               const auto values = energyValues(c.world.energy);
                               for (std::size_t k = 0; k < names.size(); ++k)
                                 d[py::str(names[k])] = values[k];
                               return d;
                             })
      .def_property_readonly("bond_counts",
                             [](Core& c) {
                               countBonds(c.world);
                               py::dict d;
                               const auto& by = c.world.bondCounts.byKind;
                               for (std::size_t k = 0; k < c.world.bondKindNames.size(); ++k) {
                                 std::array<std::uint64_t, 3> n{};
                                 if (k < by.size()) n = by[k];
                                 py::dict e;
                                 e["intact"] = n[0];
                                 e["yielded"] = n[1];
                                 e["broken"] = n[2];
                                 d[py::str(c.world.bondKindNames[k])] = e;
                               }
                               return d;
                             })
      .def_property_readonly("columns", [](const Core& c) { return c.columns; })
      .def_property_readonly("history",
                             [](const Core& c) {
                               const std::size_t cols = c.columns.size();
                               const std::size_t rows = cols ? c.history.size() / cols : 0;
                               py::array_t<double> a({py::ssize_t(rows), py::ssize_t(cols)});
                               if (rows * cols > 0)
                                 std::memcpy(a.mutable_data(), c.history.data(),
                                             rows * cols * sizeof(double));
                               return a;
                             })
      .def_property_readonly("start",
                             [](py::object self) {
                               Core& c = self.cast<Core&>();
                               return vec2Array(self, true,
                                                c.start);  // never reallocated after the start
                             })
      .def(
          "particle_array",
          [](py::object self, const std::string& name) -> py::object {
            Core& c = self.cast<Core&>();
            const ParticleStore& P = c.world.particles;
            const bool v = c.zeroCopy();
            if (name == "pos") return vec2Array(self, v, P.pos);
            if (name == "vel") return vec2Array(self, v, P.vel);
            if (name == "force") return vec2Array(self, v, P.force);
            if (name == "applied_force") return vec2Array(self, v, P.appliedForce);
            if (name == "fixed_vel") return vec2Array(self, v, P.fixedVel);
            if (name == "spin") return vectorArray(self, v, P.spin);
            if (name == "moment") return vectorArray(self, v, P.moment);
            if (name == "angle") return vectorArray(self, v, P.angle);
            if (name == "radius") return vectorArray(self, v, P.radius);
            if (name == "mass") return vectorArray(self, v, P.mass);
            if (name == "inertia") return vectorArray(self, v, P.inertia);
            if (name == "fixity") return vectorArray(self, v, P.fixity);
            if (name == "group") return vectorArray(self, v, P.group);
            if (name == "tag") return vectorArray(self, v, P.tag);
            if (name == "index_of_tag") return vectorArray(self, v, P.tagToIndex);
            throw py::key_error("no particle array '" + name + "'");
          },
          py::arg("name"))
      .def("bonds", [](py::object self) { return bondStores(self, self.cast<Core&>()); })
      .def("contacts",
           [](py::object self) {
             // Rebuilt as the particles move: always a copy.
             const ContactStore& s = self.cast<Core&>().world.contacts;
             py::dict d;
             d["i"] =
                 makeArray<std::uint32_t>(self, false, field(s.pair.data(), offsetof(IndexPair, i)),
                                          s.size(), sizeof(IndexPair));
             d["j"] =
                 makeArray<std::uint32_t>(self, false, field(s.pair.data(), offsetof(IndexPair, j)),
                                          s.size(), sizeof(IndexPair));
             d["shear"] = vectorArray(self, false, s.shear);
             d["kn"] = vectorArray(self, false, s.kn);
             d["ks"] = vectorArray(self, false, s.ks);
             d["mu"] = vectorArray(self, false, s.mu);
             return d;
           })
      .def("wall_contacts",
           [](py::object self) {
             const WallContactStore& s = self.cast<Core&>().world.wallContacts;
             py::dict d;
             d["segment"] = vectorArray(self, false, s.segment);
             d["particle"] = vectorArray(self, false, s.particle);
             d["shear"] = vectorArray(self, false, s.shear);
             d["kn"] = vectorArray(self, false, s.kn);
             d["ks"] = vectorArray(self, false, s.ks);
             d["mu"] = vectorArray(self, false, s.mu);
             return d;
           })
      .def("walls", [](py::object self) {
        const World& w = self.cast<Core&>().world;
        py::list out;
        for (const Wall& wall : w.walls) {
          py::dict d;
          d["name"] = wall.name;
          std::vector<Vec2> now(wall.points.size());
          for (std::size_t k = 0; k < now.size(); ++k) now[k] = wall.vertex(k);
          d["points"] = vec2Array(self, false, now);
          d["displacement"] = py::make_tuple(wall.displacement.x, wall.displacement.y);
          d["velocity"] = py::make_tuple(wall.velocity.x, wall.velocity.y);
          d["force"] = py::make_tuple(wall.force.x, wall.force.y);
          d["moment"] = wall.moment;
          out.append(d);
        }
        return out;
      });
}
