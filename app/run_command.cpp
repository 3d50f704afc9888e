// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// `debond run`: parse and validate (nothing is written before the scenario
// and the world are known to be good), make a fresh run folder, step with a
// progress bar, record the history, take the pictures at the stages the run
// detects, and finish with summary.json and the plot.
#include "app/commands.h"

#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <fmt/format.h>

#include "io/atomic_file.h"
#include "io/csv_writer.h"
#include "io/json_summary.h"
#include "report/world_report.h"
#include "scenario/parse.h"
#include "setup/build_world.h"

namespace debond {

namespace fs = std::filesystem;

namespace {

/// Progress on a terminal: one line redrawn; elsewhere a log line now and then.
class Progress {
 public:
  explicit Progress(std::string quantity) : m_quantity(std::move(quantity)), m_tty(isatty(2)) {}

  void update(double fraction, std::int64_t steps, double value, bool force = false) {
    const auto now = std::chrono::steady_clock::now();
    const double sinceDraw = std::chrono::duration<double>(now - m_lastDraw).count();
    if (!force && sinceDraw < (m_tty ? 0.2 : 15.0)) return;
    m_lastDraw = now;
    const double elapsed = std::chrono::duration<double>(now - m_start).count();
    const double rate = elapsed > 0 ? double(steps) / elapsed : 0;
    const double eta = fraction > 1e-6 ? elapsed * (1 - fraction) / fraction : 0;
    const int width = 30;
    const int filled = std::clamp(int(fraction * width), 0, width);
    const std::string bar = std::string(std::size_t(filled), '#') + std::string(std::size_t(width - filled), '.');
    const std::string line = fmt::format("[{}] {:5.1f}%  {:>9.0f} steps/s  ETA {:>6}  {} {:.4g}", bar,
                                         100 * fraction, rate, formatSeconds(eta), m_quantity, value);
    if (m_tty) fmt::print(stderr, "\r{}", line);
    else fmt::print(stderr, "{}\n", line);
  }
  void finish() {
    if (m_tty) fmt::print(stderr, "\n");
  }
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
  }

  static std::string formatSeconds(double s) {
    if (s >= 3600) return fmt::format("{}h{:02d}m", int(s / 3600), int(s / 60) % 60);
    if (s >= 60) return fmt::format("{}m{:02d}s", int(s / 60), int(s) % 60);
    return fmt::format("{}s", int(s));
  }

 private:
  std::string m_quantity;
  bool m_tty;
  std::chrono::steady_clock::time_point m_start = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point m_lastDraw{};
};

/// Index of the first bond kind with this name, or -1.
int kindIndex(const World& w, const std::string& name) {
  for (std::size_t k = 0; k < w.bondKindNames.size(); ++k)
    if (w.bondKindNames[k] == name) return int(k);
  return -1;
}

std::uint64_t countOf(const World& w, int kind, BondStatus s) {
  if (kind < 0 || std::size_t(kind) >= w.bondCounts.byKind.size()) return 0;
  return w.bondCounts.byKind[std::size_t(kind)][static_cast<int>(s)];
}

}  // namespace

int runCommand(const RunOptions& opt) {
  const ParseResult parsed = parseScenario(opt.scenario, opt.overrides);
  if (!parsed.scenario) {
    for (const auto& d : parsed.errors) fmt::print(stderr, "{}\n", formatDiagnostic(d));
    fmt::print(stderr, "debond: {} problem(s) in the scenario; nothing was run or written.\n",
               parsed.errors.size());
    return 2;
  }
  const ScenarioDef& def = *parsed.scenario;
  fmt::print("debond {}: {} ({})\n", DEBOND_VERSION, def.name, opt.scenario);
  BuildResult built = buildWorld(def);
  if (!built.errors.empty()) {
    for (const auto& e : built.errors) fmt::print(stderr, "{}: {}\n", opt.scenario, e);
    fmt::print(stderr, "debond: the scenario cannot be built; nothing was run or written.\n");
    return 2;
  }
  World& w = built.world;
  const Loading& load = built.loading;
  fmt::print("  particles: {}   porosity {:.3f}   coordination {:.2f}\n", w.particles.size(),
             built.packing.porosity, built.packing.meanCoordination);
  for (const auto& n : built.notes) fmt::print("  {}\n", n);
  fmt::print("  time step: {:.3e} s   density scale: {}\n", w.dt, def.densityScale);

  // Fresh run folder; never overwrite.
  fs::path dir;
  try {
    const fs::path base = opt.outDir.empty() ? fs::path("runs") / def.name : fs::path(opt.outDir);
    if (!base.parent_path().empty()) fs::create_directories(base.parent_path());
    // An explicit -o folder that exists is refused unless --force, which
    // then takes the next free suffix; the default folder always does.
    const bool suffix = opt.outDir.empty() || opt.force;
    dir = makeRunDirectory(base, suffix ? ExistingRunDir::AddSuffix : ExistingRunDir::Refuse);
  } catch (const std::exception& e) {
    fmt::print(stderr, "debond: {}\n", e.what());
    return 1;
  }
  writeFileAtomic(dir / "scenario.toml", formatScenario(def));

  // Stop condition: the loading displacement, else time, else steps.
  const Real speed = std::abs(load.speed) > 0 ? std::abs(load.speed) : 1;
  std::int64_t totalSteps = def.stop.steps;
  if (totalSteps == 0 && def.stop.displacement > 0)
    totalSteps = std::int64_t(std::ceil(def.stop.displacement / speed / w.dt));
  if (totalSteps == 0 && def.stop.time > 0) totalSteps = std::int64_t(std::ceil(def.stop.time / w.dt));
  const std::int64_t recordEvery =
      def.output.recordEvery > 0 ? def.output.recordEvery : std::max<std::int64_t>(1, totalSteps / 1000);

  std::vector<Vec2> start(w.particles.size());
  for (std::size_t p = 0; p < w.particles.size(); ++p) start[w.particles.tag[p]] = w.particles.pos[p];

  CsvWriter history = CsvWriter::create(dir / "history.csv", historyColumns(w));
  history.writeRow(historyRow(w, load, start));
  writeWorldPicture(w, dir / "start.png", dir / "start.svg", def.name + ": start");

  PvdIndex pvd;
  int vtuFrame = 0;
  if (def.output.vtuEvery > 0) writeWorldVtu(w, dir, vtuFrame++, pvd);

  const int interfaceKind = kindIndex(w, "interface");
  const int matrixKind = kindIndex(w, "matrix");
  bool shotFirstYield = false, shotDebond = false;
  std::vector<std::string> pictures{"start.png"};
  auto stage = [&](const std::string& file, const std::string& title) {
    writeWorldPicture(w, dir / (file + ".png"), dir / (file + ".svg"),
                      fmt::format("{}: {} (d = {:.2f} um)", def.name, title,
                                  loadingDisplacement(w, load, start) * 1e6));
    pictures.push_back(file + ".png");
  };

  Progress progress(load.bladeWall >= 0 ? "F_x [N]" : "F [N]");
  Real peakForce = 0, peakDisp = 0, peakMatrixYield = 0;
  std::uint32_t failure = 0;
  std::int64_t k = 0;
  for (; k < totalSteps; ++k) {
    const std::uint32_t s = step(w);
    if (s & (kStepNaN | kStepEnergyBlowUp)) {
      failure = s;
      break;
    }
    const Real force = loadingForce(w, load).x;
    if (std::abs(force) > std::abs(peakForce)) {
      peakForce = force;
      peakDisp = loadingDisplacement(w, load, start);
    }
    if ((k + 1) % recordEvery == 0) history.writeRow(historyRow(w, load, start));
    if (def.output.vtuEvery > 0 && (k + 1) % def.output.vtuEvery == 0) writeWorldVtu(w, dir, vtuFrame++, pvd);
    if (!shotFirstYield && interfaceKind >= 0 && countOf(w, interfaceKind, BondStatus::Yielded) > 0) {
      stage("stage1-interface-yields", "first interface yielding");
      shotFirstYield = true;
      peakMatrixYield = Real(countOf(w, matrixKind, BondStatus::Yielded));
    }
    if (!shotDebond && interfaceKind >= 0 && countOf(w, interfaceKind, BondStatus::Broken) > 0) {
      stage("stage2-debond-starts", "crack reaches the interface");
      shotDebond = true;
    }
    if (def.stop.forceDropFraction > 0 && std::abs(peakForce) > 0 &&
        std::abs(force) < def.stop.forceDropFraction * std::abs(peakForce) &&
        loadingDisplacement(w, load, start) > 1.5 * peakDisp)
      break;
    progress.update(double(k + 1) / double(totalSteps), k + 1, force);
  }
  progress.update(double(k) / double(std::max<std::int64_t>(totalSteps, 1)), k, loadingForce(w, load).x, true);
  progress.finish();
  history.writeRow(historyRow(w, load, start));
  history.close();
  stage("stage3-end", "end");
  if (def.output.contactNetwork && load.bladeWall >= 0) {
    const Vec2 tip = w.walls[std::size_t(load.bladeWall)].vertex(1);
    const Real half = 25e-6;
    writeWorldPicture(w, dir / "contact-network.png", dir / "contact-network.svg",
                      def.name + ": contact network near the blade tip",
                      PictureBox{{tip.x - half, std::max<Real>(0, tip.y - half)}, {tip.x + 2 * half, tip.y + 1.5 * half}},
                      true);
    pictures.push_back("contact-network.png");
  }
  if (def.output.vtuEvery > 0) {
    writeWorldVtu(w, dir, vtuFrame++, pvd);
    pvd.write(dir / "particles.pvd");
  }

  // Summary.
  updateStrainEnergy(w);
  const double wall = progress.elapsed();
  nlohmann::json summary = makeSummary(def.name);
  summary["scenario_file"] = opt.scenario;
  summary["particles"] = w.particles.size();
  summary["steps"] = w.stepCount;
  summary["time_step_s"] = w.dt;
  summary["density_scale"] = def.densityScale;
  auto& r = summary["results"];
  r["peak_force_x_N"] = peakForce;
  r["displacement_at_peak_m"] = peakDisp;
  r["final_displacement_m"] = loadingDisplacement(w, load, start);
  if (load.bladeWall >= 0 && def.specimen.region.shape == RegionDef::Shape::Union) {
    // Apparent interfacial shear strength of the half model, F_max / (L_e t).
    Real embedded = 0;
    for (const auto& part : def.specimen.region.parts)
      if (part.shape == RegionDef::Shape::HalfEllipse || part.shape == RegionDef::Shape::Ellipse)
        embedded = 2 * part.semiAxes.x;
    if (embedded > 0) r["apparent_ifss_Pa"] = std::abs(peakForce) / (embedded * def.thickness);
  }
  r["debonded_length_m"] = debondedLength(w);
  r["matrix_yielded_at_first_interface_yield"] = peakMatrixYield;
  for (std::size_t kk = 0; kk < w.bondKindNames.size(); ++kk)
    for (int s = 0; s < 3; ++s)
      r["bonds"][w.bondKindNames[kk]][s == 0 ? "intact" : s == 1 ? "yielded" : "broken"] =
          kk < w.bondCounts.byKind.size() ? w.bondCounts.byKind[kk][s] : 0;
  r["energy"] = {{"wall_work_J", w.energy.wallWork},   {"fixity_work_J", w.energy.fixityWork},
                 {"kinetic_J", w.energy.kinetic},      {"strain_J", w.energy.strain},
                 {"damping_J", w.energy.damping},      {"friction_J", w.energy.friction},
                 {"softening_J", w.energy.softening},  {"imbalance_J", w.energy.imbalance()}};
  r["kinetic_over_strain_end"] = w.energy.strain > 0 ? w.energy.kinetic / w.energy.strain : 0;
  summary["performance"] = {{"wall_time_s", wall},
                            {"particle_steps_per_s", wall > 0 ? double(w.particles.size()) * double(k) / wall : 0}};
  summary["status"] = failure ? describeStatus(w, failure) : "completed";
  writeJsonFile(dir / "summary.json", summary);

  // Plot of the main curve, by the script the user can edit and re-run.
  const std::string plot = (dir / "force.png").string();
  const std::string cmd = fmt::format(
      "/usr/bin/python3 {}/scripts/plot_history.py '{}' --x disp_m --y force_x_N --xscale 1e6 "
      "--yscale 1e-3 --xlabel 'displacement (um)' --ylabel 'force (kN per m thickness)' --out '{}' "
      "> /dev/null 2>&1",
      opt.sourceDir, (dir / "history.csv").string(), plot);
  const bool plotted = std::system(cmd.c_str()) == 0;

  fmt::print("  steps: {}   wall time: {}   peak force: {:.4g} N at {:.3g} um\n", k,
             Progress::formatSeconds(wall), peakForce, peakDisp * 1e6);
  fmt::print("  quasi-static check: kinetic / strain energy at the end = {:.3g}\n",
             w.energy.strain > 0 ? w.energy.kinetic / w.energy.strain : 0.0);
  if (failure) {
    fmt::print(stderr, "debond: {}\n", describeStatus(w, failure));
    fmt::print("  partial results in {}\n", dir.string());
    return 1;
  }
  fmt::print("wrote {}\n", dir.string());
  if (plotted) fmt::print("  force plot:      {}\n", plot);
  for (const auto& p : pictures) fmt::print("  damage picture:  {}\n", (dir / p).string());
  fmt::print("  history:         {}\n  summary:         {}\n", (dir / "history.csv").string(),
             (dir / "summary.json").string());
  return 0;
}

}  // namespace debond
