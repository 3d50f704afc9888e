// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// `debond calibrate TARGETS [-o FILE]`: read the targets (docs/calibration.md),
// run the virtual tension tests of the search (calibrate/search.h), print
// each test's outcome, and write the material file with its header of
// targets, achieved values and errors. `debond tension SCENARIO`: one virtual
// tension test of a scenario of type "tension" into a fresh run folder
// (tension.csv, summary.json, pictures at the start and the end, and the
// stress-strain plot), the tool behind Figs. 4, 5, 10 and 11. A scenario with
// world.dimension = 3 runs the sphere world's test (calibrate/tension3.h),
// with the same files and the lateral strain and Poisson's ratio in z beside y.
#include "app/calibrate_command.h"

#include <fmt/format.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "app/commands.h"
#include "calibrate/material_file.h"
#include "calibrate/search.h"
#include "calibrate/targets.h"
#include "calibrate/tension.h"
#include "calibrate/tension3.h"
#include "io/atomic_file.h"
#include "io/csv_writer.h"
#include "io/json_summary.h"
#include "report/picture3.h"
#include "report/world_report.h"
#include "scenario/parse.h"

namespace debond {

namespace fs = std::filesystem;

namespace {

/// NaN is not JSON: null instead.
nlohmann::json number(Real v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(); }

/// The end of a tension run's folder, either dimension: the energy ledger
/// and performance into summary.json, then the stress-strain plot (`plot`);
/// true when the plot was drawn.
template <class W>
bool finishTensionRun(W& w, const TensionResult& r, nlohmann::json& summary, const fs::path& dir,
                      const std::string& sourceDir, const std::string& plot) {
  updateStrainEnergy(w);
  const std::vector<std::string> energyNames = energyColumns();
  const std::vector<double> energy = energyValues(w.energy);
  for (std::size_t k = 0; k < energyNames.size(); ++k)
    summary["results"]["energy"][energyNames[k]] = energy[k];
  summary["performance"] = {
      {"wall_time_s", r.wallSeconds},
      {"particle_steps_per_s",
       r.wallSeconds > 0 ? double(r.particleCount) * double(r.steps) / r.wallSeconds : 0}};
  summary["status"] = r.ok() ? r.status : r.errors.front();
  writeJsonFile(dir / "summary.json", summary);
  const std::string cmd = fmt::format(
      "/usr/bin/python3 {}/scripts/plot_history.py '{}' --x strain --y stress_Pa --xscale 100 "
      "--yscale 1e-6 --xlabel 'strain (%)' --ylabel 'stress (MPa)' --out '{}' > /dev/null 2>&1",
      sourceDir, (dir / "tension.csv").string(), plot);
  return std::system(cmd.c_str()) == 0;
}

nlohmann::json resultJson(const TensionResult& r) {
  return {{"modulus_Pa", number(r.modulus)},
          {"grip_modulus_Pa", number(r.gripModulus)},
          {"poisson", number(r.poisson)},
          {"linearity_r2", number(r.linearity)},
          {"window_strain", {number(r.windowLo), number(r.windowHi)}},
          {"yield_stress_Pa", number(r.hasYield ? r.yieldStress : NAN)},
          {"yield_strain", number(r.hasYield ? r.yieldStrain : NAN)},
          {"peak_stress_Pa", number(r.peakStress)},
          {"peak_strain", number(r.peakStrain)},
          {"plateau_end_strain", number(r.plateauStrain)},
          {"failure_strain", number(r.failureStrain)},
          {"gauge_length_m", r.gaugeLength},
          {"width_m", r.width}};
}

/// The sphere world's tension test: the 2D command's outputs, with the
/// lateral strain in z beside the one in y and both Poisson's ratios.
int tensionCommand3(const TensionCommandOptions& opt, const ScenarioDef& def, const fs::path& dir,
                    TensionOptions topt) {
  BuildResult3 built;
  const TensionResult3 r = runTension3(def, topt, built);
  if (!built.errors.empty()) {
    for (const auto& e : built.errors) fmt::print(stderr, "{}: {}\n", opt.scenario, e);
    return 2;
  }
  World3& w = built.world;
  for (const auto& n : built.notes) fmt::print("  {}\n", n);
  std::vector<std::string> columns = {"time_s",
                                      "step",
                                      "strain",
                                      "stress_Pa",
                                      "axial_strain_middle",
                                      "lateral_strain_middle",
                                      "lateral_strain_z_middle",
                                      "force_left_N",
                                      "force_right_N",
                                      "kinetic_over_strain",
                                      "bonds_yielded",
                                      "bonds_broken"};
  for (const std::string& c : energyColumns()) columns.push_back(c);
  {
    CsvWriter csv = CsvWriter::create(dir / "tension.csv", columns);
    for (std::size_t k = 0; k < r.samples.size(); ++k) {
      const TensionSample& s = r.samples[k];
      std::vector<double> row = {s.time,
                                 double(s.step),
                                 s.strain,
                                 s.stress,
                                 s.axialStrainMiddle,
                                 s.lateralStrain,
                                 r.lateralStrainZ[k],
                                 s.forceLeft,
                                 s.forceRight,
                                 s.kineticOverStrain,
                                 double(s.yielded),
                                 double(s.broken)};
      for (double e : energyValues(s.energy)) row.push_back(e);
      csv.writeRow(row);
    }
    csv.close();
  }
  // The end picture: the section through the spheres' mid-plane in z.
  SectionView3 view;
  if (w.particles.size() > 0) {
    Real zLo = w.particles.pos[0].z, zHi = zLo;
    for (const Vec3& x : w.particles.pos) zLo = std::min(zLo, x.z), zHi = std::max(zHi, x.z);
    view.origin = {0, 0, 0.5 * (zLo + zHi)};
  }
  writeWorldPicture3(
      w, dir / "end.png", dir / "end.svg",
      fmt::format("{}: end (strain {:.3f} %), section z = {:.3g} m", def.name,
                  r.samples.empty() ? 0.0 : 100 * r.samples.back().strain, view.origin.z),
      view);

  nlohmann::json summary = makeSummary(def.name);
  summary["scenario_file"] = opt.scenario;
  summary["dimension"] = 3;
  summary["particles"] = r.particleCount;
  summary["packing"] = {{"porosity", built.packing.stats.porosity},
                        {"mean_coordination", built.packing.stats.meanCoordination},
                        {"bond_coordination", built.packing.bondCoordination},
                        {"fabric_anisotropy", built.packing.stats.anisotropy}};
  summary["steps"] = r.steps;
  summary["time_step_s"] = r.timeStep;
  summary["results"] = resultJson(r);
  summary["results"]["poisson_y"] = number(r.poissonY);
  summary["results"]["poisson_z"] = number(r.poissonZ);
  summary["results"]["area_m2"] = r.area;
  summary["results"].erase("width_m");
  const std::string plot = (dir / "stress-strain.png").string();
  const bool plotted = finishTensionRun(w, r, summary, dir, opt.sourceDir, plot);

  fmt::print("  spheres {}   steps {}   dt {:.3e} s   wall {:.1f} s\n", r.particleCount, r.steps,
             r.timeStep, r.wallSeconds);
  fmt::print(
      "  E = {:.4g} GPa (grip strain: {:.4g} GPa)   nu = {:.4f} (y {:.4f}, z {:.4f})   peak "
      "{:.4g} MPa at {:.4f} %\n",
      r.modulus * 1e-9, r.gripModulus * 1e-9, r.poisson, r.poissonY, r.poissonZ,
      r.peakStress * 1e-6, 100 * r.peakStrain);
  if (r.hasYield)
    fmt::print("  yield (0.2 % offset) {:.4g} MPa at {:.4f} %\n", r.yieldStress * 1e-6,
               100 * r.yieldStrain);
  if (r.hasPlateauEnd) fmt::print("  plateau ends at {:.4f} %\n", 100 * r.plateauStrain);
  if (r.failed) fmt::print("  failed at {:.4f} %\n", 100 * r.failureStrain);
  fmt::print("wrote {}\n", dir.string());
  if (plotted) fmt::print("  stress-strain plot: {}\n", plot);
  if (!r.ok()) {
    for (const auto& e : r.errors) fmt::print(stderr, "debond: {}\n", e);
    return 1;
  }
  return 0;
}

}  // namespace

int tensionCommand(const TensionCommandOptions& opt) {
  const ParseResult parsed = parseScenario(opt.scenario, opt.overrides);
  if (!parsed.scenario) return reportScenarioErrors(parsed);
  if (opt.window.size() == 2 &&
      !(opt.window[0] >= 0 && opt.window[0] < opt.window[1] && opt.window[1] <= 1)) {
    fmt::print(stderr,
               "debond: --window LO HI needs 0 <= LO < HI <= 1 (fractions of the peak stress)\n");
    return 2;
  }
  const ScenarioDef& def = *parsed.scenario;
  if (def.type != "tension")
    fmt::print(stderr, "debond: note: scenario type is '{}', not 'tension'\n", def.type);
  fs::path dir;
  try {
    const fs::path base = opt.outDir.empty() ? fs::path("runs") / def.name : fs::path(opt.outDir);
    const bool suffix = opt.outDir.empty() || opt.force;
    dir = makeRunDirectory(base, suffix ? ExistingRunDir::AddSuffix : ExistingRunDir::Refuse);
  } catch (const std::exception& e) {
    fmt::print(stderr, "debond: {}\n", e.what());
    return 1;
  }
  writeFileAtomic(dir / "scenario.toml", formatScenario(def));
  fmt::print("debond {}: tension test {} ({})\n", DEBOND_VERSION, def.name, opt.scenario);

  TensionOptions topt;
  topt.targetStrain = opt.strain;
  topt.samples = 1000;
  topt.rampStrain = opt.rampStrain;
  if (opt.window.size() == 2)
    topt.window = {TensionWindow::Basis::PeakStress, opt.window[0], opt.window[1]};
  Real lastShown = 0;
  topt.onSample = [&](const TensionSample& s) {
    if (s.strain < lastShown + 0.05 * std::max(topt.targetStrain, Real(1e-3))) return;
    lastShown = s.strain;
    fmt::print(stderr, "  strain {:.4f} %  stress {:9.4g} MPa  yielded {}  broken {}\n",
               100 * s.strain, s.stress * 1e-6, s.yielded, s.broken);
  };
  if (def.dimension == 3) return tensionCommand3(opt, def, dir, topt);
  BuildResult built;
  const TensionResult r = runTension(def, topt, built);
  if (!built.errors.empty()) {
    for (const auto& e : built.errors) fmt::print(stderr, "{}: {}\n", opt.scenario, e);
    return 2;
  }
  World& w = built.world;
  for (const auto& n : built.notes) fmt::print("  {}\n", n);

  // The record: one row per sample.
  std::vector<std::string> columns = {"time_s",
                                      "step",
                                      "strain",
                                      "stress_Pa",
                                      "axial_strain_middle",
                                      "lateral_strain_middle",
                                      "force_left_N",
                                      "force_right_N",
                                      "kinetic_over_strain",
                                      "bonds_yielded",
                                      "bonds_broken"};
  for (const std::string& c : energyColumns()) columns.push_back(c);
  {
    CsvWriter csv = CsvWriter::create(dir / "tension.csv", columns);
    for (const TensionSample& s : r.samples) {
      std::vector<double> row = {s.time,
                                 double(s.step),
                                 s.strain,
                                 s.stress,
                                 s.axialStrainMiddle,
                                 s.lateralStrain,
                                 s.forceLeft,
                                 s.forceRight,
                                 s.kineticOverStrain,
                                 double(s.yielded),
                                 double(s.broken)};
      for (double e : energyValues(s.energy)) row.push_back(e);
      csv.writeRow(row);
    }
    csv.close();
  }
  writeWorldPicture(w, dir / "end.png", dir / "end.svg",
                    fmt::format("{}: end (strain {:.3f} %)", def.name,
                                r.samples.empty() ? 0.0 : 100 * r.samples.back().strain));

  nlohmann::json summary = makeSummary(def.name);
  summary["scenario_file"] = opt.scenario;
  summary["particles"] = r.particleCount;
  summary["packing"] = {{"porosity", built.packing.porosity},
                        {"bulk_porosity", built.packing.bulkPorosity},
                        {"mean_coordination", built.packing.meanCoordination},
                        {"fabric_anisotropy", built.packing.anisotropy}};
  summary["steps"] = r.steps;
  summary["time_step_s"] = r.timeStep;
  summary["results"] = resultJson(r);
  // The energy ledger at the end, as `debond run` reports it.
  const std::string plot = (dir / "stress-strain.png").string();
  const bool plotted = finishTensionRun(w, r, summary, dir, opt.sourceDir, plot);

  fmt::print("  particles {}   steps {}   dt {:.3e} s   wall {:.1f} s\n", r.particleCount, r.steps,
             r.timeStep, r.wallSeconds);
  fmt::print(
      "  E = {:.4g} GPa (grip strain: {:.4g} GPa)   nu = {:.4f}   peak {:.4g} MPa at {:.4f} %\n",
      r.modulus * 1e-9, r.gripModulus * 1e-9, r.poisson, r.peakStress * 1e-6, 100 * r.peakStrain);
  if (r.hasYield)
    fmt::print("  yield (0.2 % offset) {:.4g} MPa at {:.4f} %\n", r.yieldStress * 1e-6,
               100 * r.yieldStrain);
  if (r.hasPlateauEnd) fmt::print("  plateau ends at {:.4f} %\n", 100 * r.plateauStrain);
  if (r.failed) fmt::print("  failed at {:.4f} %\n", 100 * r.failureStrain);
  fmt::print("wrote {}\n", dir.string());
  if (plotted) fmt::print("  stress-strain plot: {}\n", plot);
  if (!r.ok()) {
    for (const auto& e : r.errors) fmt::print(stderr, "debond: {}\n", e);
    return 1;
  }
  return 0;
}

int calibrateCommand(const CalibrateOptions& opt) {
  const TargetsParse parsed = parseTargets(opt.targets);
  if (!parsed.targets) {
    for (const auto& d : parsed.errors) fmt::print(stderr, "{}\n", formatDiagnostic(d));
    fmt::print(stderr, "debond: {} problem(s) in the targets file; nothing was run or written.\n",
               parsed.errors.size());
    return 2;
  }
  const CalibrationTargets& t = *parsed.targets;
  // Refuse to start a long search whose result could not be written.
  if (!opt.output.empty()) {
    const fs::path parent = fs::path(opt.output).parent_path();
    if (!parent.empty() && !fs::is_directory(parent)) {
      fmt::print(stderr, "debond: folder '{}' of the output file does not exist\n",
                 parent.string());
      return 2;
    }
  }
  fmt::print("debond {}: calibrating '{}' ({}) from {}\n", DEBOND_VERSION, t.name, t.model,
             opt.targets);
  fmt::print("  targets: E = {:.4g} GPa, nu = {:.4g}", t.modulus * 1e-9, t.poisson);
  if (t.softening())
    fmt::print(", yield = {:.4g} MPa, plateau end = {:.4g} %", t.yieldStress * 1e-6,
               100 * t.plateauStrain);
  if (t.specimen.dimension == 3)
    fmt::print("\n  specimen: {:g} x {:g} x {:g} um of spheres ({}), at most {} virtual tests\n",
               t.specimen.length * 1e6, t.specimen.width * 1e6, t.specimen.height * 1e6,
               t.specimen.kind, t.maxTests);
  else
    fmt::print("\n  specimen: {:g} x {:g} um, at most {} virtual tests\n", t.specimen.length * 1e6,
               t.specimen.width * 1e6, t.maxTests);
  const auto report = [&](const CalibrationTest& test) {
    if (opt.quiet) return;
    fmt::print("  {}  ({} particles, {:.0f} s)\n", describeTest(test), test.result.particleCount,
               test.result.wallSeconds);
    std::fflush(stdout);
  };
  const CalibrationOutcome out = calibrate(t, report);
  for (const auto& e : out.errors) fmt::print(stderr, "debond: {}\n", e);
  if (out.checks.empty()) {
    fmt::print(stderr, "debond: no test completed; nothing was written.\n");
    return 1;
  }
  fmt::print("result after {} tests ({:.0f} s):\n", out.tests.size(), out.wallSeconds);
  for (const auto& c : out.checks) fmt::print("  {}\n", describeCheck(c));
  const std::string text = materialFileText(t, out, opt.commandLine);
  if (opt.output.empty()) {
    fmt::print("\n{}", text);
  } else {
    writeFileAtomic(opt.output, text);
    fmt::print("wrote {}\n", opt.output);
  }
  bool reachableMet = out.errors.empty();
  for (const auto& c : out.checks) reachableMet = reachableMet && (c.met || !c.reachable);
  return reachableMet ? 0 : 1;
}

}  // namespace debond
