// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// `debond run` and `debond resume`. A run parses and validates first
// (nothing is written before the scenario and the world are known to be
// good), makes a fresh run folder, then steps with a progress bar, records
// the history, takes the pictures at the stages it detects, writes
// checkpoints atomically, and finishes with summary.json and the plot.
// `resume` loads the last checkpoint of a folder, cuts history.csv back to
// the rows the checkpoint had seen and continues: the result is the same
// file an uninterrupted run writes.
#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <sstream>

#include "app/commands.h"
#include "app/progress.h"
#include "io/atomic_file.h"
#include "io/csv_writer.h"
#include "io/json_summary.h"
#include "report/world_report.h"
#include "scenario/parse.h"
#include "setup/build_world.h"
#include "world/world_file.h"

namespace debond {

namespace fs = std::filesystem;

namespace {

/// Everything the driver carries from step to step besides the World; it is
/// stored in the checkpoint beside the world.
struct RunState {
  std::int64_t step = 0;
  std::int64_t estimatedSteps = 0;  ///< from the first dt; sets the history interval
  std::int64_t recordEvery = 1;
  std::int64_t historyRows = 0;
  Real peakForce = 0, peakDisp = 0;
  Real matrixYieldAtFirstInterfaceYield = 0;
  int nextPictureAt = 0;
  int vtuFrame = 0;
  bool shotFirstYield = false, shotDebond = false;
  double wallSeconds = 0;      ///< wall time of the earlier parts of a resumed run
  double steppingSeconds = 0;  ///< time inside the step itself, all parts of the run
  Loading loading;
  std::vector<Vec2> start;  ///< particle positions at the start, by tag
  std::vector<std::string> pictures;
  std::string groups;  ///< the groups' densities after packing, as one line of JSON

  std::string encode() const {
    std::ostringstream o;
    o.precision(17);
    o << step << ' ' << estimatedSteps << ' ' << recordEvery << ' ' << historyRows << ' '
      << peakForce << ' ' << peakDisp << ' ' << matrixYieldAtFirstInterfaceYield << ' '
      << nextPictureAt << ' ' << vtuFrame << ' ' << shotFirstYield << ' ' << shotDebond << ' '
      << wallSeconds << ' ' << loading.bladeWall << ' ' << loading.speed << ' ' << loading.wall
      << '\n';
    auto list = [&](const std::vector<std::uint32_t>& v) {
      o << v.size();
      for (auto x : v) o << ' ' << x;
      o << '\n';
    };
    list(loading.driven);
    list(loading.held);
    o << start.size();
    for (auto x : start) o << ' ' << x.x << ' ' << x.y;
    o << '\n' << pictures.size() << '\n';
    for (const auto& p : pictures) o << p << '\n';
    o << "stepping_s " << steppingSeconds << '\n';
    if (!groups.empty()) o << "groups " << groups << '\n';
    return o.str();
  }

  /// Parse the text of encode(); an empty string on success, else what is
  /// wrong. Every count is checked against what the rest of the text could
  /// hold, every tag against the world's `particles` and the blade against
  /// its `walls`, before anything is sized by it.
  std::string decode(const std::string& text, std::size_t particles, std::size_t walls) {
    std::istringstream in(text);
    in >> step >> estimatedSteps >> recordEvery >> historyRows >> peakForce >> peakDisp >>
        matrixYieldAtFirstInterfaceYield >> nextPictureAt >> vtuFrame >> shotFirstYield >>
        shotDebond >> wallSeconds >> loading.bladeWall >> loading.speed >> loading.wall;
    if (!in) return "the counters on its first line are unreadable";
    if (step < 0 || estimatedSteps < 0 || recordEvery < 1 || historyRows < 0 || nextPictureAt < 0 ||
        vtuFrame < 0)
      return "a negative step, row or picture count (or a record interval below 1)";
    for (Real x : {peakForce, peakDisp, matrixYieldAtFirstInterfaceYield, loading.speed})
      if (!std::isfinite(x)) return "a peak force, displacement or speed that is not finite";
    if (!std::isfinite(wallSeconds) || wallSeconds < 0)
      return "a wall time that is negative or not finite";
    if (loading.bladeWall < -1 || loading.bladeWall >= int(walls))
      return fmt::format("blade wall {} of a world with {} walls", loading.bladeWall, walls);
    if (loading.wall < -1 || loading.wall >= int(walls))
      return fmt::format("loading wall {} of a world with {} walls", loading.wall, walls);
    // Each entry takes at least two characters (a separator and a digit).
    auto count = [&](std::size_t& n, const char* what) -> std::string {
      long long v = -1;
      in >> v;
      if (!in) return fmt::format("the {} count is unreadable", what);
      const auto left = in.eof() ? 0 : std::streamoff(text.size()) - std::streamoff(in.tellg());
      if (v < 0 || (v > 0 && std::streamoff(v) > left / 2))
        return fmt::format("the {} count is unreadable or larger than the rest of the text holds",
                           what);
      n = std::size_t(v);
      return {};
    };
    auto list = [&](std::vector<std::uint32_t>& v, const char* what) -> std::string {
      std::size_t n = 0;
      if (std::string e = count(n, what); !e.empty()) return e;
      v.resize(n);
      for (auto& x : v) {
        long long t = -1;
        in >> t;
        if (!in || t < 0 || std::uint64_t(t) >= particles)
          return fmt::format("a {} tag is unreadable or not one of the {} particles", what,
                             particles);
        x = std::uint32_t(t);
      }
      return {};
    };
    if (std::string e = list(loading.driven, "driven"); !e.empty()) return e;
    if (std::string e = list(loading.held, "held"); !e.empty()) return e;
    std::size_t n = 0;
    if (std::string e = count(n, "start position"); !e.empty()) return e;
    if (n != particles) return fmt::format("{} start positions for {} particles", n, particles);
    start.resize(n);
    for (auto& x : start) {
      in >> x.x >> x.y;
      if (!in || !std::isfinite(x.x) || !std::isfinite(x.y))
        return "a start position is unreadable or not finite";
    }
    if (std::string e = count(n, "picture"); !e.empty()) return e;
    pictures.resize(n);
    for (auto& p : pictures) {
      in >> p;
      if (!in || p.find('/') != std::string::npos || p == "." || p == "..")
        return "a picture name is unreadable or not a plain file name";
    }
    // Optional lines (absent from older checkpoints), each led by its name:
    // the stepping time so far, and the groups' densities after packing.
    std::string name;
    while (in >> name) {
      if (name == "stepping_s") {
        if (!(in >> steppingSeconds) || !std::isfinite(steppingSeconds) || steppingSeconds < 0)
          return "the stepping time is unreadable, negative or not finite";
      } else if (name == "groups") {
        std::getline(in >> std::ws, groups);
        if (!nlohmann::json::accept(groups)) return "the groups' line is not JSON";
      } else {
        return "unexpected text after the last picture";
      }
    }
    return {};
  }
};

int kindIndex(const World& w, const std::string& name) {
  for (std::size_t k = 0; k < w.bondKindNames.size(); ++k)
    if (w.bondKindNames[k] == name) return int(k);
  return -1;
}

std::uint64_t countOf(const World& w, int kind, BondStatus s) {
  if (kind < 0 || std::size_t(kind) >= w.bondCounts.byKind.size()) return 0;
  return w.bondCounts.byKind[std::size_t(kind)][static_cast<int>(s)];
}

void writeSummary(const fs::path& dir, const ScenarioDef& def, const std::string& scenarioFile,
                  World& w, const RunState& st, double wall, std::uint32_t failure) {
  updateStrainEnergy(w);
  nlohmann::json summary = makeSummary(def.name);
  summary["scenario_file"] = scenarioFile;
  summary["particles"] = w.particles.size();
  summary["steps"] = w.stepCount;
  summary["time_step_s"] = w.dt;
  summary["density_scale"] = def.densityScale;
  // Per group: the discs' density and the packed assembly's bulk density
  // (disc density x solid fraction), both before density scaling.
  if (!st.groups.empty()) summary["groups"] = nlohmann::json::parse(st.groups);
  auto& r = summary["results"];
  r["peak_force_x_N"] = st.peakForce;
  r["displacement_at_peak_m"] = st.peakDisp;
  r["final_displacement_m"] = loadingDisplacement(w, st.loading, st.start);
  if (st.loading.bladeWall >= 0 && def.specimen.region.shape == RegionDef::Shape::Union) {
    // Apparent interfacial shear strength of the half model, F_max / (L_e t).
    Real embedded = 0;
    for (const auto& part : def.specimen.region.parts)
      if (part.shape == RegionDef::Shape::HalfEllipse || part.shape == RegionDef::Shape::Ellipse)
        embedded = 2 * part.semiAxes.x;
    if (embedded > 0) r["apparent_ifss_Pa"] = std::abs(st.peakForce) / (embedded * def.thickness);
  }
  r["debonded_length_m"] = debondedLength(w);
  r["matrix_yielded_at_first_interface_yield"] = st.matrixYieldAtFirstInterfaceYield;
  for (std::size_t k = 0; k < w.bondKindNames.size(); ++k)
    for (int s = 0; s < 3; ++s)
      r["bonds"][w.bondKindNames[k]][s == 0   ? "intact"
                                     : s == 1 ? "yielded"
                                              : "broken"] =
          k < w.bondCounts.byKind.size() ? w.bondCounts.byKind[k][std::size_t(s)] : 0;
  const EnergyLedger& e = w.energy;
  r["energy"] = {{"wall_work_J", e.wallWork},
                 {"fixity_work_J", e.fixityWork},
                 {"body_work_J", e.bodyWork},
                 {"kinetic_J", e.kinetic},
                 {"strain_J", e.strain},
                 {"damping_J", e.damping},
                 {"friction_J", e.friction},
                 {"softening_J", e.softening},
                 {"contact_formation_J", e.contactFormation},
                 {"imbalance_J", e.imbalance()}};
  r["kinetic_over_strain_end"] = e.strain > 0 ? e.kinetic / e.strain : 0;
  // The rate from the time in the step alone, not the pictures, checkpoints
  // and files around it.
  const double stepping = st.steppingSeconds;
  summary["performance"] = {
      {"wall_time_s", wall},
      {"stepping_time_s", stepping},
      {"particle_steps_per_s",
       stepping > 0 ? double(w.particles.size()) * double(st.step) / stepping : 0}};
  summary["status"] = failure ? describeStatus(w, failure) : "completed";
  writeJsonFile(dir / "summary.json", summary);
}

/// The stepping loop shared by run and resume.
int drive(const fs::path& dir, const ScenarioDef& def, const std::string& scenarioFile, World& w,
          RunState& st, CsvWriter& history, const std::string& sourceDir, bool profile) {
  w.profile.enabled = profile;
  const Loading& load = st.loading;
  PvdIndex pvd;
  if (fs::exists(dir / "particles.pvd")) pvd = PvdIndex::read(dir / "particles.pvd");
  const int interfaceKind = kindIndex(w, "interface");
  const int matrixKind = kindIndex(w, "matrix");
  auto stage = [&](const std::string& file, const std::string& title) {
    writeWorldPicture(w, dir / (file + ".png"), dir / (file + ".svg"),
                      fmt::format("{}: {} (d = {})", def.name, title,
                                  formatLength(loadingDisplacement(w, load, st.start))));
    st.pictures.push_back(file + ".png");
  };
  Progress progress(load.bladeWall >= 0 ? "cutting force [N]" : "force [N]");
  auto checkpoint = [&] {
    history.flush();
    st.historyRows = history.rowCount();
    if (def.output.vtuEvery > 0) pvd.write(dir / "particles.pvd");
    RunState saved = st;
    saved.wallSeconds += progress.elapsed();
    saveWorld(dir / "checkpoint.dbw", w, saved.encode());
  };

  auto lastCheckpoint = std::chrono::steady_clock::now();
  std::int64_t lastRowStep = -1;  ///< world step of the last history row written here
  std::uint32_t failure = 0;
  bool warnedDt = false;  // the fixed step above the estimate, said once
  // Stop on the first condition met: steps, loading displacement or time
  // (the step is re-estimated as contacts change, so the step count of a
  // displacement is not known in advance).
  auto fraction = [&](Real disp) {
    double f = 0;
    if (def.stop.steps > 0) f = std::max(f, double(st.step) / double(def.stop.steps));
    if (def.stop.displacement > 0) f = std::max(f, double(disp / def.stop.displacement));
    if (def.stop.time > 0) f = std::max(f, double(w.time / def.stop.time));
    return f;
  };
  for (; fraction(loadingDisplacement(w, load, st.start)) < 1; ++st.step) {
    if (def.output.checkpointEvery > 0
            ? st.step % def.output.checkpointEvery == 0
            : std::chrono::steady_clock::now() - lastCheckpoint >
                  std::chrono::duration<double>(60 * def.output.checkpointMinutes)) {
      checkpoint();
      lastCheckpoint = std::chrono::steady_clock::now();
    }
    const auto stepStart = std::chrono::steady_clock::now();
    const std::uint32_t s = debond::step(w);
    st.steppingSeconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - stepStart).count();
    if (s & kStepFailure) {
      failure = s;
      break;
    }
    if ((s & kStepDtAboveEstimate) && !warnedDt) {
      warnedDt = true;
      fmt::print(stderr,
                 "debond: warning: world.time_step.fixed = {:.3e} s exceeds the stability "
                 "estimate {:.3e} s at step {} (the run fails above {:.3e} s)\n",
                 w.settings.fixedTimeStep, w.dtEstimate, w.stepCount, 2 * w.dtEstimate);
    }
    const Real force = loadingForce(w, load).x;
    const Real disp = loadingDisplacement(w, load, st.start);
    if (std::abs(force) > std::abs(st.peakForce)) {
      st.peakForce = force;
      st.peakDisp = disp;
    }
    if ((st.step + 1) % st.recordEvery == 0) {
      history.writeRow(historyRow(w, load, st.start));
      lastRowStep = w.stepCount;
    }
    if (def.output.vtuEvery > 0 && (st.step + 1) % def.output.vtuEvery == 0)
      writeWorldVtu(w, dir, st.vtuFrame++, pvd);
    if (!st.shotFirstYield && interfaceKind >= 0 &&
        countOf(w, interfaceKind, BondStatus::Yielded) > 0) {
      stage("stage1-interface-yields", "first interface yielding");
      st.shotFirstYield = true;
      st.matrixYieldAtFirstInterfaceYield = Real(countOf(w, matrixKind, BondStatus::Yielded));
    }
    if (!st.shotDebond && interfaceKind >= 0 && countOf(w, interfaceKind, BondStatus::Broken) > 0) {
      stage("stage2-debond-starts", "crack reaches the interface");
      st.shotDebond = true;
    }
    if (st.nextPictureAt < int(def.output.pictureAt.size()) &&
        disp >= def.output.pictureAt[std::size_t(st.nextPictureAt)]) {
      stage(fmt::format("at-{:.1f}um", disp * 1e6), "picture");
      ++st.nextPictureAt;
    }
    if (def.stop.forceDropFraction > 0 && std::abs(st.peakForce) > 0 &&
        std::abs(force) < def.stop.forceDropFraction * std::abs(st.peakForce) &&
        disp > 1.5 * st.peakDisp)
      break;
    progress.update(fraction(disp), st.step + 1, force, false, disp);
  }
  progress.update(fraction(loadingDisplacement(w, load, st.start)), st.step,
                  loadingForce(w, load).x, true, loadingDisplacement(w, load, st.start));
  progress.finish();
  // The final state, unless the last step was a record step and wrote it.
  if (w.stepCount != lastRowStep) history.writeRow(historyRow(w, load, st.start));
  history.close();
  stage("stage3-end", "end");
  if (def.output.contactNetwork && load.bladeWall >= 0) {
    const Vec2 tip = w.walls[std::size_t(load.bladeWall)].vertex(1);
    const Real half = 25e-6;
    writeWorldPicture(w, dir / "contact-network.png", dir / "contact-network.svg",
                      def.name + ": contact network near the blade tip",
                      PictureBox{{tip.x - half, std::max<Real>(0, tip.y - half)},
                                 {tip.x + 2 * half, tip.y + 1.5 * half}},
                      true);
    st.pictures.push_back("contact-network.png");
  }
  if (def.output.vtuEvery > 0) {
    writeWorldVtu(w, dir, st.vtuFrame++, pvd);
    pvd.write(dir / "particles.pvd");
  }
  const double wall = st.wallSeconds + progress.elapsed();
  writeSummary(dir, def, scenarioFile, w, st, wall, failure);
  // The state the run ended in, for `debond export`; the checkpoint goes.
  saveWorld(dir / "final.dbw", w);
  fs::remove(dir / "checkpoint.dbw");

  // Plot of the main curve, by the script the user can edit and re-run.
  const std::string plot = (dir / "force.png").string();
  const std::string cmd = fmt::format(
      "/usr/bin/python3 '{}/scripts/plot_history.py' '{}' --x disp_m --y force_x_N --xscale 1e6 "
      "--yscale 1e-3 --xlabel 'displacement (um)' --ylabel 'force (kN per m thickness)' "
      "--out '{}' > /dev/null 2>&1",
      sourceDir, (dir / "history.csv").string(), plot);
  const bool plotted = std::system(cmd.c_str()) == 0;

  if (profile) {
    double total = 0;
    for (double t : w.profile.seconds) total += t;
    const double particleSteps = double(st.step) * double(w.particles.size());
    fmt::print("  profile ({} steps, {:.1f} ns per particle-step in the step):\n", st.step,
               particleSteps > 0 ? 1e9 * total / particleSteps : 0.0);
    for (int k = 0; k < static_cast<int>(Stage::Count); ++k) {
      const double t = w.profile.seconds[std::size_t(k)];
      fmt::print("    {:<24} {:10.1f} ms  {:5.1f} %  {:7.2f} ns per particle-step\n",
                 kStageNames[k], 1e3 * t, total > 0 ? 100 * t / total : 0.0,
                 particleSteps > 0 ? 1e9 * t / particleSteps : 0.0);
    }
  }
  fmt::print("  steps: {}   wall time: {} (stepping {})   peak force: {:.4g} N at {}\n", st.step,
             Progress::formatSeconds(wall), Progress::formatSeconds(st.steppingSeconds),
             st.peakForce, formatLength(st.peakDisp));
  updateStrainEnergy(w);
  fmt::print("  quasi-static check: kinetic / strain energy at the end = {:.3g}\n",
             w.energy.strain > 0 ? w.energy.kinetic / w.energy.strain : 0.0);
  if (failure) {
    fmt::print(stderr, "debond: {}\n", describeStatus(w, failure));
    fmt::print("  partial results in {}\n", dir.string());
    return 1;
  }
  fmt::print("wrote {}\n", dir.string());
  if (plotted) fmt::print("  force plot:      {}\n", plot);
  for (const auto& p : st.pictures) fmt::print("  damage picture:  {}\n", (dir / p).string());
  fmt::print("  history:         {}\n  summary:         {}\n", (dir / "history.csv").string(),
             (dir / "summary.json").string());
  return 0;
}

/// Why a run could not write to `base`, or an empty string: a name with a
/// NUL byte, an existing folder (unless `suffix`: the next free name is then
/// taken), or a file standing where a folder must be. The --force hint is
/// given only where --force would help: the folder exists and its parent is
/// a writable folder.
std::string outputFolderProblem(const fs::path& base, bool suffix) {
  if (base.native().find('\0') != std::string::npos)
    return "the output folder name contains a NUL byte";
  std::error_code ec;
  if (!suffix && fs::exists(base, ec)) {
    const fs::path parent = base.parent_path().empty() ? fs::path(".") : base.parent_path();
    const bool forceHelps = fs::is_directory(parent, ec) && ::access(parent.c_str(), W_OK) == 0;
    return fmt::format("run folder '{}' already exists; choose another name or remove it{}",
                       base.string(),
                       forceHelps ? " (or use --force to write to the next free name)" : "");
  }
  // The nearest existing ancestor must be a folder.
  for (fs::path p = base.parent_path(); !p.empty(); p = p.parent_path()) {
    if (fs::exists(p, ec)) {
      if (!fs::is_directory(p, ec))
        return fmt::format("cannot make run folder '{}': '{}' is not a folder", base.string(),
                           p.string());
      break;
    }
    if (p == p.parent_path()) break;
  }
  return {};
}

}  // namespace

int runCommand(const RunOptions& opt) {
  const ParseResult parsed = parseScenario(opt.scenario, opt.overrides);
  if (!parsed.scenario) return reportScenarioErrors(parsed);
  const ScenarioDef& def = *parsed.scenario;
  const fs::path base = opt.outDir.empty() ? fs::path("runs") / def.name : fs::path(opt.outDir);
  // The output folder is checked before the specimen is packed (which may
  // take minutes) and made only after it is built, so that a run refused
  // for either reason leaves nothing behind.
  if (const std::string why = outputFolderProblem(base, opt.outDir.empty() || opt.force);
      !why.empty()) {
    fmt::print(stderr, "debond: {}\n", why);
    return 2;
  }
  fmt::print("debond {}: {} ({})\n", DEBOND_VERSION, def.name, opt.scenario);
  BuildResult built = buildWorld(def);
  if (!built.errors.empty()) {
    for (const auto& e : built.errors) fmt::print(stderr, "{}\n", e);  // each names its file
    fmt::print(stderr, "debond: the scenario cannot be built; nothing was run or written.\n");
    return 2;
  }
  World& w = built.world;
  if (built.packing.overBoundingBox)
    fmt::print(
        "  particles: {}   porosity {:.3f} (over the discs' bounding box, {:.4g} um^2)   "
        "coordination {:.2f} (contacts), {:.2f} (bonds)\n",
        w.particles.size(), built.packing.porosity, built.packing.regionArea * 1e12,
        built.packing.meanCoordination, built.packing.bondCoordination);
  else
    fmt::print("  particles: {}   porosity {:.3f}   coordination {:.2f}\n", w.particles.size(),
               built.packing.porosity, built.packing.meanCoordination);
  for (const auto& n : built.notes) fmt::print("  {}\n", n);
  // The two speed-ups a user may have chosen, printed where the run starts.
  if (w.settings.fixedTimeStep > 0)
    fmt::print("  time step: {:.3e} s (fixed)   density scale: {}\n", w.dt, def.densityScale);
  else
    fmt::print("  time step: {:.3e} s ({} of the stable estimate)   density scale: {}\n", w.dt,
               w.settings.timeStepSafety, def.densityScale);

  // Fresh run folder; never overwrite. An explicit -o folder that exists is
  // refused unless --force, which then takes the next free suffix.
  fs::path dir;
  try {
    if (!base.parent_path().empty()) fs::create_directories(base.parent_path());
    const bool suffix = opt.outDir.empty() || opt.force;
    dir = makeRunDirectory(base, suffix ? ExistingRunDir::AddSuffix : ExistingRunDir::Refuse);
  } catch (const std::exception& e) {
    // Taken since the check above: --force would take the next free name.
    const bool taken = !opt.force && fs::exists(base);
    fmt::print(stderr, "debond: {}{}\n", e.what(),
               taken ? " (or use --force to write to the next free name)" : "");
    return 2;
  }
  writeFileAtomic(dir / "scenario.toml", formatScenario(def));
  // The specimen (particles, groups, bonds) for reuse: specimen.kind = "file".
  writeFileAtomic(dir / "specimen.dbw", built.specimen);

  RunState st;
  st.loading = built.loading;
  {
    nlohmann::json groups = nlohmann::json::array();
    for (const GroupDensity& d : built.groups)
      groups.push_back({{"name", d.name},
                        {"particles", d.particles},
                        {"solid_fraction", d.solidFraction},
                        {"disc_density_kg_m3", d.discDensity},
                        {"bulk_density_kg_m3", d.bulkDensity},
                        {"given", d.fromBulk ? "bulk_density" : "density (of the discs)"}});
    st.groups = groups.dump();
  }
  const Real speed = std::abs(st.loading.speed) > 0 ? std::abs(st.loading.speed) : 1;
  st.estimatedSteps = def.stop.steps;
  if (st.estimatedSteps == 0 && def.stop.displacement > 0)
    st.estimatedSteps = std::int64_t(std::ceil(def.stop.displacement / speed / w.dt));
  if (st.estimatedSteps == 0 && def.stop.time > 0)
    st.estimatedSteps = std::int64_t(std::ceil(def.stop.time / w.dt));
  st.recordEvery = def.output.recordEvery > 0 ? def.output.recordEvery
                                              : std::max<std::int64_t>(1, st.estimatedSteps / 1000);
  st.start.resize(w.particles.size());
  for (std::size_t p = 0; p < w.particles.size(); ++p)
    st.start[w.particles.tag[p]] = w.particles.pos[p];

  CsvWriter history = CsvWriter::create(dir / "history.csv", historyColumns(w));
  history.writeRow(historyRow(w, st.loading, st.start));
  writeWorldPicture(w, dir / "start.png", dir / "start.svg", def.name + ": start");
  st.pictures.push_back("start.png");
  if (def.output.vtuEvery > 0) {
    PvdIndex pvd;
    writeWorldVtu(w, dir, st.vtuFrame++, pvd);
    pvd.write(dir / "particles.pvd");
  }
  return drive(dir, def, opt.scenario, w, st, history, opt.sourceDir, opt.profile);
}

int resumeCommand(const std::string& runDir, const std::string& sourceDir, bool profile) {
  const fs::path dir(runDir);
  if (!fs::exists(dir / "checkpoint.dbw")) {
    fmt::print(stderr, "debond: {} has no checkpoint.dbw: nothing to resume{}\n", runDir,
               fs::exists(dir / "summary.json") ? " (the run finished)" : "");
    return 2;
  }
  const ParseResult parsed = parseScenario((dir / "scenario.toml").string(), {});
  if (!parsed.scenario) {
    for (const auto& d : parsed.errors) fmt::print(stderr, "{}\n", formatDiagnostic(d));
    return 2;
  }
  const ScenarioDef& def = *parsed.scenario;
  World w;
  std::string extra;
  if (const std::string err = loadWorld(dir / "checkpoint.dbw", w, &extra); !err.empty()) {
    fmt::print(stderr, "debond: {}\n", err);
    return 2;
  }
  restoreDerived(w);
  RunState st;
  if (const std::string why = st.decode(extra, w.particles.size(), w.walls.size()); !why.empty()) {
    fmt::print(stderr, "debond: {}: the run state of the checkpoint is unusable: {}\n",
               (dir / "checkpoint.dbw").string(), why);
    return 2;
  }
  // The history and the ParaView index the checkpoint continues: missing,
  // shortened or foreign ones are bad input, refused before anything is written.
  if (!fs::is_regular_file(dir / "history.csv")) {
    fmt::print(stderr, "debond: {} is missing: the checkpoint cannot be resumed\n",
               (dir / "history.csv").string());
    return 2;
  }
  std::optional<CsvWriter> history;
  try {
    if (def.output.vtuEvery > 0 && fs::exists(dir / "particles.pvd"))
      (void)PvdIndex::read(dir / "particles.pvd");
    if (CsvWriter::countRows(dir / "history.csv") < st.historyRows)
      throw std::runtime_error(fmt::format(
          "{} has {} complete rows, the checkpoint saw {}", (dir / "history.csv").string(),
          CsvWriter::countRows(dir / "history.csv"), st.historyRows));
    history.emplace(CsvWriter::resume(dir / "history.csv", historyColumns(w), st.historyRows));
  } catch (const std::exception& e) {
    fmt::print(stderr, "debond: {}: cannot resume: {}\n", runDir, e.what());
    return 2;
  }
  fmt::print("debond {}: resuming {} at step {} (about {} in all)\n", DEBOND_VERSION, def.name,
             st.step, st.estimatedSteps);
  return drive(dir, def, (dir / "scenario.toml").string(), w, st, *history, sourceDir, profile);
}

}  // namespace debond
