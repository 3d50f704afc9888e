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
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include <fmt/format.h>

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
  double wallSeconds = 0;  ///< wall time of the earlier parts of a resumed run
  Loading loading;
  std::vector<Vec2> start;  ///< particle positions at the start, by tag
  std::vector<std::string> pictures;
  std::string groups;  ///< the groups' densities after packing, as one line of JSON

  std::string encode() const {
    std::ostringstream o;
    o.precision(17);
    o << step << ' ' << estimatedSteps << ' ' << recordEvery << ' ' << historyRows << ' ' << peakForce
      << ' ' << peakDisp << ' ' << matrixYieldAtFirstInterfaceYield << ' ' << nextPictureAt << ' '
      << vtuFrame << ' ' << shotFirstYield << ' ' << shotDebond << ' ' << wallSeconds << ' '
      << loading.bladeWall << ' ' << loading.speed << '\n';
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
    o << groups << '\n';
    return o.str();
  }

  bool decode(const std::string& text) {
    std::istringstream in(text);
    in >> step >> estimatedSteps >> recordEvery >> historyRows >> peakForce >> peakDisp >>
        matrixYieldAtFirstInterfaceYield >> nextPictureAt >> vtuFrame >> shotFirstYield >>
        shotDebond >> wallSeconds >> loading.bladeWall >> loading.speed;
    auto list = [&](std::vector<std::uint32_t>& v) {
      std::size_t n = 0;
      in >> n;
      v.resize(n);
      for (auto& x : v) in >> x;
    };
    list(loading.driven);
    list(loading.held);
    std::size_t n = 0;
    in >> n;
    start.resize(n);
    for (auto& x : start) in >> x.x >> x.y;
    in >> n;
    pictures.resize(n);
    for (auto& p : pictures) in >> p;
    const bool ok = bool(in);
    // The groups' line came later: a checkpoint without it resumes without it.
    if (ok) std::getline(in >> std::ws, groups);
    return ok;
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
      r["bonds"][w.bondKindNames[k]][s == 0 ? "intact" : s == 1 ? "yielded" : "broken"] =
          k < w.bondCounts.byKind.size() ? w.bondCounts.byKind[k][std::size_t(s)] : 0;
  const EnergyLedger& e = w.energy;
  r["energy"] = {{"wall_work_J", e.wallWork},   {"fixity_work_J", e.fixityWork},
                 {"body_work_J", e.bodyWork},   {"kinetic_J", e.kinetic},
                 {"strain_J", e.strain},        {"damping_J", e.damping},
                 {"friction_J", e.friction},    {"softening_J", e.softening},
                 {"contact_formation_J", e.contactFormation},
                 {"imbalance_J", e.imbalance()}};
  r["kinetic_over_strain_end"] = e.strain > 0 ? e.kinetic / e.strain : 0;
  summary["performance"] = {
      {"wall_time_s", wall},
      {"particle_steps_per_s", wall > 0 ? double(w.particles.size()) * double(st.step) / wall : 0}};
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
                      fmt::format("{}: {} (d = {:.2f} um)", def.name, title,
                                  loadingDisplacement(w, load, st.start) * 1e6));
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
  std::uint32_t failure = 0;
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
    if (def.output.checkpointEvery > 0 ? st.step % def.output.checkpointEvery == 0
                                       : std::chrono::steady_clock::now() - lastCheckpoint >
                                             std::chrono::duration<double>(60 * def.output.checkpointMinutes)) {
      checkpoint();
      lastCheckpoint = std::chrono::steady_clock::now();
    }
    const std::uint32_t s = debond::step(w);
    if (s & (kStepNaN | kStepEnergyBlowUp)) {
      failure = s;
      break;
    }
    const Real force = loadingForce(w, load).x;
    const Real disp = loadingDisplacement(w, load, st.start);
    if (std::abs(force) > std::abs(st.peakForce)) {
      st.peakForce = force;
      st.peakDisp = disp;
    }
    if ((st.step + 1) % st.recordEvery == 0) history.writeRow(historyRow(w, load, st.start));
    if (def.output.vtuEvery > 0 && (st.step + 1) % def.output.vtuEvery == 0)
      writeWorldVtu(w, dir, st.vtuFrame++, pvd);
    if (!st.shotFirstYield && interfaceKind >= 0 && countOf(w, interfaceKind, BondStatus::Yielded) > 0) {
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
        std::abs(force) < def.stop.forceDropFraction * std::abs(st.peakForce) && disp > 1.5 * st.peakDisp)
      break;
    progress.update(fraction(disp), st.step + 1, force);
  }
  progress.update(fraction(loadingDisplacement(w, load, st.start)), st.step, loadingForce(w, load).x,
                  true);
  progress.finish();
  history.writeRow(historyRow(w, load, st.start));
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
    fmt::print("  profile ({} steps, {:.1f} ns per particle-step in the step):\n", st.step,
               st.step > 0 ? 1e9 * total / (double(st.step) * double(w.particles.size())) : 0.0);
    for (int k = 0; k < static_cast<int>(Stage::Count); ++k)
      fmt::print("    {:<24} {:8.2f} s  {:5.1f} %\n", kStageNames[k], w.profile.seconds[std::size_t(k)],
                 total > 0 ? 100 * w.profile.seconds[std::size_t(k)] / total : 0.0);
  }
  fmt::print("  steps: {}   wall time: {}   peak force: {:.4g} N at {:.3g} um\n", st.step,
             Progress::formatSeconds(wall), st.peakForce, st.peakDisp * 1e6);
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

}  // namespace

int runCommand(const RunOptions& opt) {
  const ParseResult parsed = parseScenario(opt.scenario, opt.overrides);
  if (!parsed.scenario) return reportScenarioErrors(parsed);
  const ScenarioDef& def = *parsed.scenario;
  fmt::print("debond {}: {} ({})\n", DEBOND_VERSION, def.name, opt.scenario);
  BuildResult built = buildWorld(def);
  if (!built.errors.empty()) {
    for (const auto& e : built.errors) fmt::print(stderr, "{}: {}\n", opt.scenario, e);
    fmt::print(stderr, "debond: the scenario cannot be built; nothing was run or written.\n");
    return 2;
  }
  World& w = built.world;
  if (built.packing.overBoundingBox)
    fmt::print("  particles: {}   porosity {:.3f} (over the discs' bounding box, {:.4g} um^2)   "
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
    const fs::path base = opt.outDir.empty() ? fs::path("runs") / def.name : fs::path(opt.outDir);
    if (!base.parent_path().empty()) fs::create_directories(base.parent_path());
    const bool suffix = opt.outDir.empty() || opt.force;
    dir = makeRunDirectory(base, suffix ? ExistingRunDir::AddSuffix : ExistingRunDir::Refuse);
  } catch (const std::exception& e) {
    fmt::print(stderr, "debond: {} (use --force to write to the next free name)\n", e.what());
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
  if (st.estimatedSteps == 0 && def.stop.time > 0) st.estimatedSteps = std::int64_t(std::ceil(def.stop.time / w.dt));
  st.recordEvery = def.output.recordEvery > 0 ? def.output.recordEvery
                                              : std::max<std::int64_t>(1, st.estimatedSteps / 1000);
  st.start.resize(w.particles.size());
  for (std::size_t p = 0; p < w.particles.size(); ++p) st.start[w.particles.tag[p]] = w.particles.pos[p];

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
  if (!st.decode(extra)) {
    fmt::print(stderr, "debond: {}: the checkpoint's run state is unreadable\n", runDir);
    return 2;
  }
  fmt::print("debond {}: resuming {} at step {} (about {} in all)\n", DEBOND_VERSION, def.name, st.step,
             st.estimatedSteps);
  CsvWriter history = CsvWriter::resume(dir / "history.csv", historyColumns(w), st.historyRows);
  return drive(dir, def, (dir / "scenario.toml").string(), w, st, history, sourceDir, profile);
}

}  // namespace debond
