// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// `debond_dcb`: the DCB study (docs/virtual-tests.md section 4, paper Figs. 7-9) in
// one command. For each scenario given (one per particle radius), it first
// measures the arms' modulus by a tension test of one arm (dcb/arm_tension.h),
// then runs the DCB (dcb/dcb_run.h) and compares it with beam theory. A study
// folder (never reused) gets one folder per scenario with history.csv,
// interface.csv (the forces of every interface bond at the chosen openings),
// beam_theory.csv (the analytic force-opening curve) and summary.json, plus
// study.csv (one row per run) and the plots drawn by scripts/plot_dcb.py:
// force-opening.png (Fig. 8) and interface-<name>.png (Fig. 9).
#include <fmt/format.h>
#include <omp.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "dcb/arm_tension.h"
#include "dcb/dcb_run.h"
#include "io/atomic_file.h"
#include "io/csv_writer.h"
#include "io/json_summary.h"
#include "io/progress.h"
#include "scenario/parse.h"
#include "setup/build_world.h"

#ifndef DEBOND_SOURCE_DIR
#define DEBOND_SOURCE_DIR "."
#endif

namespace debond {
namespace {

namespace fs = std::filesystem;

struct StudyOptions {
  std::vector<std::string> scenarios;
  std::vector<std::string> overrides;
  std::string outDir = "runs/dcb/study";
  Real opening = 0;               ///< (unit: m); 0 = 2 x [stop] displacement
  std::vector<Real> profiles;     ///< (unit: m); empty = 1/6, 2/6, ..., 1 of the opening
  Real quasiStaticFrom = 0.5e-3;  ///< (unit: m)
  Real rampTime = 0;              ///< smooth start (unit: s); 0 = none
  bool plot = true;
};

void writeHistory(const fs::path& path, const DcbResult& r) {
  CsvWriter csv = CsvWriter::create(path, {"time_s",
                                           "step",
                                           "opening_m",
                                           "force_N",
                                           "force_upper_N",
                                           "force_lower_N",
                                           "force_now_N",
                                           "crack_tip_m",
                                           "crack_length_m",
                                           "kinetic_J",
                                           "strain_J",
                                           "input_J",
                                           "damping_J",
                                           "friction_J",
                                           "softening_J",
                                           "imbalance_J",
                                           "kinetic_over_strain",
                                           "interface_intact",
                                           "interface_yielded",
                                           "interface_broken"});
  for (const DcbSample& s : r.samples)
    csv.writeRow({s.time,
                  double(s.step),
                  s.opening,
                  s.force,
                  s.forceUpper,
                  s.forceLower,
                  s.forceNow,
                  s.crackTip,
                  s.crackLength,
                  s.kinetic,
                  s.strain,
                  s.input,
                  s.damping,
                  s.friction,
                  s.softening,
                  s.imbalance,
                  s.strain > 0 ? s.kinetic / s.strain : 0,
                  double(s.interface[0]),
                  double(s.interface[1]),
                  double(s.interface[2])});
  csv.close();
}

void writeInterface(const fs::path& path, const DcbResult& r) {
  CsvWriter csv =
      CsvWriter::create(path, {"opening_m", "force_N", "crack_tip_m", "x_m", "eta_m",
                               "eta_initial_m", "normal_force_N", "tension_N", "traction_Pa",
                               "shear_force_N", "plastic_disp_m", "status"});
  for (const DcbProfile& p : r.profiles)
    for (const InterfaceBondSample& b : p.bonds)
      csv.writeRow({p.opening, p.force, p.crackTip, b.x, b.x - p.crackTip,
                    b.x - r.geometry.initialTip, b.normalForce, -b.normalForce,
                    -b.normalForce / b.area, b.shearForce, b.plasticDisp,
                    double(static_cast<int>(b.status))});
  csv.close();
}

/// The analytic curve: the elastic line of the initial crack, then the
/// propagation branch parametrised by the crack length up to the far end.
void writeBeamTheory(const fs::path& path, const DcbBeamTheory& t, Real a0, Real aMax,
                     Real opening) {
  CsvWriter csv = CsvWriter::create(
      path, {"crack_length_m", "opening_m", "force_N", "opening_corrected_m", "force_corrected_N"});
  const int n = 400;
  for (int k = 0; k <= n / 4; ++k) {
    const Real p = t.criticalForce(a0) * k / (n / 4);
    const Real pc = t.correctedCriticalForce(a0) * k / (n / 4);
    csv.writeRow({a0, t.compliance(a0) * p, p, t.correctedCompliance(a0) * pc, pc});
  }
  for (int k = 1; k <= n; ++k) {
    const Real a = a0 + (aMax - a0) * k / n;
    const Real p = t.criticalForce(a), pc = t.correctedCriticalForce(a);
    if (t.compliance(a) * p > 1.05 * opening && t.correctedCompliance(a) * pc > 1.05 * opening)
      break;
    csv.writeRow({a, t.compliance(a) * p, p, t.correctedCompliance(a) * pc, pc});
  }
  csv.close();
}

nlohmann::json comparisonJson(const DcbComparison& c) {
  return {{"initial_crack_m", c.initialCrack},
          {"elastic_compliance_m_per_N", c.compliance},
          {"elastic_compliance_simple_m_per_N", c.complianceSimple},
          {"elastic_compliance_corrected_m_per_N", c.complianceCorrected},
          {"elastic_fit_intercept_N", c.fitIntercept},
          {"elastic_samples", c.elasticSamples},
          {"peak_force_N", c.peakForce},
          {"peak_opening_m", c.peakOpening},
          {"quasi_static_peak_force_N", c.quasiStaticPeakForce},
          {"quasi_static_peak_opening_m", c.quasiStaticPeakOpening},
          {"peak_force_simple_N", c.peakSimple},
          {"peak_force_corrected_N", c.peakCorrected},
          {"propagation_start_m", c.propagationStart},
          {"propagation_bin_m", c.propagationBin},
          {"propagation_from_m", c.propagationFrom},
          {"propagation_samples", c.propagationSamples},
          {"propagation_bins", c.propagationBins},
          {"propagation_mean_error", c.propagationMeanError},
          {"propagation_max_error", c.propagationMaxError},
          {"propagation_raw_max_error", c.propagationRawMaxError},
          {"final_crack_length_m", c.finalCrackLength},
          {"final_crack_length_theory_m", c.finalCrackLengthTheory},
          {"softening_dissipated_per_crack_area_J_per_m2", c.dissipatedPerArea},
          {"max_kinetic_over_strain", c.maxKineticOverStrain},
          {"quasi_static_from_m", c.quasiStaticFrom},
          {"end_imbalance_over_input", c.endImbalanceOverInput}};
}

/// One scenario: arm modulus, DCB run, comparison, files. Returns the row of
/// study.csv, or an empty vector on failure.
std::vector<double> runOne(const std::string& file, const StudyOptions& opt, const fs::path& study,
                           std::string& name) {
  const ParseResult parsed = parseScenario(file, opt.overrides);
  if (!parsed.scenario) {
    for (const auto& d : parsed.errors) fmt::print(stderr, "{}\n", formatDiagnostic(d));
    return {};
  }
  const ScenarioDef& def = *parsed.scenario;
  name = def.name;
  BuildResult built = buildWorld(def);
  for (const auto& e : built.errors) fmt::print(stderr, "{}: {}\n", file, e);
  if (!built.errors.empty()) return {};
  World& w = built.world;
  const DcbGeometry g = dcbGeometry(w, built.loading);
  for (const auto& e : g.errors) fmt::print(stderr, "{}: {}\n", file, e);
  if (!g.errors.empty()) return {};
  const std::string armGroup = w.groupNames[std::size_t(g.upperGroup)];
  fmt::print("{}: {} particles, R = {} mm, dt = {:.3e} s, opening rate {} m/s\n", def.name,
             w.particles.size(), def.specimen.radius * 1e3, w.dt, g.openingRate);

  // 1. The arm's modulus, measured in the same code.
  const ArmTensionResult arm = measureArmModulus(def, armGroup);
  for (const auto& e : arm.errors) fmt::print(stderr, "{}: {}\n", file, e);
  if (!arm.ok()) return {};
  fmt::print(
      "  arm tension test: E = {:.4g} GPa (grip strain: {:.4g} GPa), h = {:.4g} mm, "
      "{} steps, {:.1f} s\n",
      arm.modulus * 1e-9, arm.gripModulus * 1e-9, arm.armThickness * 1e3, arm.steps,
      arm.wallSeconds);

  // 2. The DCB.
  DcbOptions o;
  o.targetOpening = opt.opening > 0 ? opt.opening : 2 * def.stop.displacement;
  o.profileOpenings = opt.profiles;
  o.peakFrom = opt.quasiStaticFrom;
  o.rampTime = opt.rampTime;
  if (o.profileOpenings.empty())
    for (int k = 1; k <= 6; ++k) o.profileOpenings.push_back(o.targetOpening * k / 6);
  Progress progress("force [N]");
  o.onSample = [&](const DcbSample& s, double f) { progress.update(f, s.step, s.force); };
  const DcbResult r = runDcb(w, built.loading, o);
  progress.finish();
  for (const auto& e : r.errors) fmt::print(stderr, "{}: {}\n", file, e);

  // 3. Beam theory with the measured modulus; the interface's G from its rule.
  DcbBeamTheory t;
  t.modulus = arm.modulus;
  t.width = def.thickness;
  t.armThickness = g.armThickness;
  for (const BondDef& b : def.bonds)
    if (const auto* q = std::get_if<SofteningBond::Params>(&b.params); q && b.groupA != b.groupB) {
      t.fractureEnergy =
          q->fractureEnergy > 0 ? q->fractureEnergy : 0.5 * q->tensileStress * q->maxPlasticDisp;
      t.foundationModulus = q->modulus;
    }
  const Real spacing = 2 * def.specimen.radius;
  const DcbComparison c =
      compareWithBeamTheory(r, t, opt.quasiStaticFrom, std::max(1e-3, 2 * spacing));

  // One folder per run, never reused (two scenarios of the same name get -2).
  const fs::path dir = makeRunDirectory(study / def.name, ExistingRunDir::AddSuffix);
  name = dir.filename().string();
  writeFileAtomic(dir / "scenario.toml", formatScenario(def));
  writeHistory(dir / "history.csv", r);
  writeInterface(dir / "interface.csv", r);
  writeBeamTheory(dir / "beam_theory.csv", t, c.initialCrack, g.length - g.loadLine,
                  o.targetOpening);
  nlohmann::json s = makeSummary(def.name);
  s["scenario_file"] = file;
  s["particles"] = r.particleCount;
  s["radius_m"] = def.specimen.radius;
  s["steps"] = r.steps;
  s["time_step_s"] = r.timeStep;
  s["density_scale"] = def.densityScale;
  s["opening_rate_m_per_s"] = g.openingRate;
  s["target_opening_m"] = o.targetOpening;
  s["arm"] = {{"modulus_Pa", arm.modulus},
              {"grip_modulus_Pa", arm.gripModulus},
              {"thickness_m", arm.armThickness},
              {"gauge_length_m", arm.gaugeLength},
              {"kinetic_over_strain", arm.kineticOverStrain},
              {"steps", arm.steps},
              {"wall_time_s", arm.wallSeconds}};
  s["beam_theory"] = {{"modulus_Pa", t.modulus},
                      {"width_m", t.width},
                      {"arm_thickness_m", t.armThickness},
                      {"inertia_m4", t.inertia()},
                      {"fracture_energy_J_per_m2", t.fractureEnergy},
                      {"lambda_per_m", t.lambda()}};
  s["results"] = comparisonJson(c);
  s["performance"] = {
      {"wall_time_s", r.wallSeconds},
      {"particle_steps_per_s",
       r.wallSeconds > 0 ? double(r.particleCount) * double(r.steps) / r.wallSeconds : 0}};
  s["status"] = r.status;
  writeJsonFile(dir / "summary.json", s);

  fmt::print(
      "  peak {:.4g} N at {:.3g} mm, quasi-static peak {:.4g} N at {:.3g} mm (beam theory {:.4g} "
      "N, "
      "corrected {:.4g} N); elastic compliance {:.4g} um/N (simple {:.4g}, corrected {:.4g})\n",
      c.peakForce, c.peakOpening * 1e3, c.quasiStaticPeakForce, c.quasiStaticPeakOpening * 1e3,
      c.peakSimple, c.peakCorrected, c.compliance * 1e6, c.complianceSimple * 1e6,
      c.complianceCorrected * 1e6);
  fmt::print(
      "  crack {:.3g} -> {:.3g} mm (beam theory {:.3g} mm); propagation branch from {:.3g} mm: "
      "mean error {:+.2f} %, max {:.2f} % over {} bins of {:.2g} mm (one sample: {:.1f} %)\n",
      c.initialCrack * 1e3, c.finalCrackLength * 1e3, c.finalCrackLengthTheory * 1e3,
      c.propagationFrom * 1e3, 100 * c.propagationMeanError, 100 * c.propagationMaxError,
      c.propagationBins, c.propagationBin * 1e3, 100 * c.propagationRawMaxError);
  fmt::print(
      "  damping dissipated {:.3g} % of the input; softening {:.4g} J = {:.4g} J/m^2 of new "
      "crack\n",
      r.samples.empty() || r.samples.back().input <= 0
          ? 0.0
          : 100 * r.samples.back().damping / r.samples.back().input,
      r.samples.empty() ? 0.0 : r.samples.back().softening, c.dissipatedPerArea);
  fmt::print(
      "  max kinetic/strain from {:.2g} mm: {:.3g}; |imbalance|/input at the end: {:.2e}; "
      "wall time {:.1f} s\n",
      opt.quasiStaticFrom * 1e3, c.maxKineticOverStrain, c.endImbalanceOverInput, r.wallSeconds);
  if (!r.ok()) return {};
  return {def.specimen.radius,
          double(r.particleCount),
          r.timeStep,
          double(r.steps),
          r.wallSeconds,
          arm.modulus,
          c.initialCrack,
          c.peakForce,
          c.peakOpening,
          c.quasiStaticPeakForce,
          c.quasiStaticPeakOpening,
          c.peakSimple,
          c.peakCorrected,
          c.compliance,
          c.complianceSimple,
          c.complianceCorrected,
          double(c.propagationSamples),
          c.propagationMeanError,
          c.propagationMaxError,
          c.finalCrackLength,
          c.finalCrackLengthTheory,
          c.dissipatedPerArea,
          c.maxKineticOverStrain,
          c.endImbalanceOverInput};
}

int study(const StudyOptions& opt) {
  fs::path dir;
  try {
    dir = makeRunDirectory(opt.outDir, ExistingRunDir::AddSuffix);
  } catch (const std::exception& e) {
    fmt::print(stderr, "debond_dcb: {}\n", e.what());
    return 2;
  }
  fmt::print("debond_dcb {}: study in {}\n", DEBOND_VERSION, dir.string());
  CsvWriter table = CsvWriter::create(dir / "study.csv",
                                      {"radius_m",
                                       "particles",
                                       "time_step_s",
                                       "steps",
                                       "wall_time_s",
                                       "arm_modulus_Pa",
                                       "initial_crack_m",
                                       "peak_force_N",
                                       "peak_opening_m",
                                       "quasi_static_peak_force_N",
                                       "quasi_static_peak_opening_m",
                                       "peak_simple_N",
                                       "peak_corrected_N",
                                       "compliance_m_per_N",
                                       "compliance_simple_m_per_N",
                                       "compliance_corrected_m_per_N",
                                       "propagation_samples",
                                       "propagation_mean_error",
                                       "propagation_max_error",
                                       "final_crack_length_m",
                                       "final_crack_length_theory_m",
                                       "dissipated_per_area_J_per_m2",
                                       "max_kinetic_over_strain",
                                       "end_imbalance_over_input"},
                                      1);
  int failures = 0;
  std::vector<std::string> names;
  for (const auto& file : opt.scenarios) {
    std::string name;
    const std::vector<double> row = runOne(file, opt, dir, name);
    if (row.empty())
      ++failures;
    else
      table.writeRow(row), names.push_back(name);
  }
  table.close();
  if (opt.plot && !names.empty()) {
    std::string cmd = fmt::format("/usr/bin/python3 '{}/scripts/plot_dcb.py' '{}'",
                                  DEBOND_SOURCE_DIR, dir.string());
    for (const auto& n : names) cmd += " '" + n + "'";
    if (std::system(cmd.c_str()) != 0) fmt::print(stderr, "debond_dcb: the plot script failed\n");
  }
  fmt::print("wrote {}\n", dir.string());
  return failures ? 1 : 0;
}

}  // namespace
}  // namespace debond

int main(int argc, char** argv) {
  CLI::App app{
      "debond_dcb: the double cantilever beam study (paper Figs. 7-9) against beam theory"};
  debond::StudyOptions opt;
  int threads = 1;
  double openingMm = 0, fromMm = 0.5, rampMs = 0.5;
  std::vector<double> profilesMm;
  app.add_option("scenarios", opt.scenarios, "DCB scenario files, one per radius")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("-o,--output", opt.outDir, "study folder; the next free suffix if it exists")
      ->capture_default_str();
  app.add_option("--set", opt.overrides, "override a key of every scenario");
  app.add_option("--opening", openingMm, "target opening in mm (default: 2 x [stop] displacement)");
  app.add_option("--profiles", profilesMm,
                 "openings in mm for the interface forces (default: sixths of the target)");
  app.add_option("--quasi-static-from", fromMm,
                 "opening in mm from which kinetic/strain is checked")
      ->capture_default_str();
  app.add_option("--ramp", rampMs,
                 "smooth start: time in ms over which the pulled ends reach their velocity")
      ->capture_default_str();
  app.add_option("--threads", threads, "OpenMP threads")->capture_default_str();
  app.add_flag("!--no-plot", opt.plot, "do not draw the plots");
  CLI11_PARSE(app, argc, argv);
  if (threads > 0) omp_set_num_threads(threads);
  opt.opening = openingMm * 1e-3;
  opt.quasiStaticFrom = fromMm * 1e-3;
  opt.rampTime = rampMs * 1e-3;
  for (double p : profilesMm) opt.profiles.push_back(p * 1e-3);
  return debond::study(opt);
}
