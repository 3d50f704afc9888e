// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
#include "dcb/dcb_driver.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "io/atomic_file.h"
#include "io/csv_writer.h"
#include "io/json_summary.h"
#include "run/run_say.h"
#include "scenario/parse.h"
#include "setup/build_world.h"

namespace debond {

namespace fs = std::filesystem;

namespace {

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

}  // namespace

DcbOutcome runDcbScenario(const DcbRequest& opt, const RunHooks& hooks) {
  DcbOutcome outcome;
  Say say{hooks, outcome};
  const std::string& file = opt.scenario;
  const ParseResult parsed = parseScenario(file, opt.overrides);
  if (!parsed.scenario) {
    say.scenarioErrors(parsed);
    return outcome;
  }
  const ScenarioDef& def = *parsed.scenario;
  const fs::path base = opt.outDir.empty() ? fs::path("runs") / def.name : fs::path(opt.outDir);
  const bool suffix = opt.outDir.empty() || opt.force;
  // As runScenario: the folder is checked before the specimen is packed and
  // made only once the specimen and the arm's modulus are known to be good.
  if (const std::string why = outputFolderProblem(base, suffix); !why.empty()) {
    say.problem(fmt::format("debond: {}", why));
    outcome.fail(2);
    return outcome;
  }
  auto refuse = [&](const std::vector<std::string>& errors, bool named, int code) {
    for (const auto& e : errors) say.problem(named ? e : fmt::format("{}: {}", file, e));
    say.warn(code == 2 ? "debond: the scenario cannot be built; nothing was run or written."
                       : "debond: the arm tension test failed; nothing was written.");
    outcome.fail(code);
    return outcome;
  };
  say.out("debond {}: {} ({})\n", DEBOND_VERSION, def.name, file);
  BuildResult built = buildWorld(def);
  if (!built.errors.empty()) return refuse(built.errors, true, 2);  // each names its file
  World& w = built.world;
  const DcbGeometry g = dcbGeometry(w, built.loading);
  if (!g.errors.empty()) return refuse(g.errors, false, 2);
  const std::string armGroup = w.groupNames[std::size_t(g.upperGroup)];
  say.out("  {} particles, R = {} mm, dt = {:.3e} s, opening rate {} m/s\n", w.particles.size(),
          def.specimen.radius * 1e3, w.dt, g.openingRate);

  // 1. The arm's modulus, measured in the same code. A test that could not
  // start is bad input; one that ran and measured nothing, a failed run.
  const ArmTensionResult arm = measureArmModulus(def, armGroup);
  outcome.arm = arm;
  if (!arm.ok()) return refuse(arm.errors, false, arm.steps > 0 ? 1 : 2);
  say.out(
      "  arm tension test: E = {:.4g} GPa (grip strain: {:.4g} GPa), h = {:.4g} mm, "
      "{} steps, {:.1f} s\n",
      arm.modulus * 1e-9, arm.gripModulus * 1e-9, arm.armThickness * 1e3, arm.steps,
      arm.wallSeconds);

  // Fresh run folder; never overwrite (an existing -o folder only with --force,
  // which takes the next free suffix).
  std::string problem;
  const fs::path dir = makeFreshRunFolder(base, suffix, opt.force, problem);
  if (dir.empty()) {
    say.problem(fmt::format("debond: {}", problem));
    outcome.fail(2);
    return outcome;
  }
  outcome.dir = dir;
  writeFileAtomic(dir / "scenario.toml", formatScenario(def));

  // 2. The DCB.
  DcbOptions o;
  o.targetOpening = opt.opening > 0 ? opt.opening : 2 * def.stop.displacement;
  o.profileOpenings = opt.profiles;
  o.peakFrom = opt.quasiStaticFrom;
  o.rampTime = opt.rampTime;
  if (o.profileOpenings.empty())
    for (int k = 1; k <= 6; ++k) o.profileOpenings.push_back(o.targetOpening * k / 6);
  constexpr const char* kQuantity = "force [N]";
  o.onSample = [&](const DcbSample& s, double f) {
    if (hooks.progress) hooks.progress({f, s.step, s.force, s.opening, false, kQuantity});
  };
  const DcbResult r = runDcb(w, built.loading, o);
  if (hooks.progress) {
    const DcbSample last = r.samples.empty() ? DcbSample{} : r.samples.back();
    hooks.progress({std::min(1.0, double(last.opening / o.targetOpening)), r.steps, last.force,
                    last.opening, true, kQuantity});
  }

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
  outcome.comparison = c;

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

  say.out(
      "  peak {:.4g} N at {:.3g} mm, quasi-static peak {:.4g} N at {:.3g} mm (beam theory {:.4g} "
      "N, corrected {:.4g} N); elastic compliance {:.4g} um/N (simple {:.4g}, corrected {:.4g})\n",
      c.peakForce, c.peakOpening * 1e3, c.quasiStaticPeakForce, c.quasiStaticPeakOpening * 1e3,
      c.peakSimple, c.peakCorrected, c.compliance * 1e6, c.complianceSimple * 1e6,
      c.complianceCorrected * 1e6);
  say.out(
      "  crack {:.3g} -> {:.3g} mm (beam theory {:.3g} mm); propagation branch from {:.3g} mm: "
      "mean error {:+.2f} %, max {:.2f} % over {} bins of {:.2g} mm (one sample: {:.1f} %)\n",
      c.initialCrack * 1e3, c.finalCrackLength * 1e3, c.finalCrackLengthTheory * 1e3,
      c.propagationFrom * 1e3, 100 * c.propagationMeanError, 100 * c.propagationMaxError,
      c.propagationBins, c.propagationBin * 1e3, 100 * c.propagationRawMaxError);
  say.out(
      "  damping dissipated {:.3g} % of the input; softening {:.4g} J = {:.4g} J/m^2 of new "
      "crack\n",
      r.samples.empty() || r.samples.back().input <= 0
          ? 0.0
          : 100 * r.samples.back().damping / r.samples.back().input,
      r.samples.empty() ? 0.0 : r.samples.back().softening, c.dissipatedPerArea);
  say.out(
      "  max kinetic/strain from {:.2g} mm: {:.3g}; |imbalance|/input at the end: {:.2e}; "
      "wall time {:.1f} s\n",
      opt.quasiStaticFrom * 1e3, c.maxKineticOverStrain, c.endImbalanceOverInput, r.wallSeconds);

  // The run's plots, by the script the user can edit and re-run.
  bool plotted = false;
  if (opt.plot) {
    const std::string cmd =
        fmt::format("/usr/bin/python3 '{}/scripts/plot_dcb.py' '{}' '{}' > /dev/null 2>&1",
                    scriptsRoot(opt.sourceDir), dir.string(), dir.string());
    plotted = std::system(cmd.c_str()) == 0;
  }
  if (!r.ok()) {
    for (const auto& e : r.errors) say.problem(fmt::format("debond: {}: {}", file, e));
    say.out("  partial results in {}\n", dir.string());
    outcome.fail(1);
    return outcome;
  }
  say.out("wrote {}\n", dir.string());
  if (plotted)
    say.out("  plots:           {}\n",
            (dir / "force-opening.png").string() + ", crack-length.png, interface.png");
  say.out("  history:         {}\n  summary:         {}\n", (dir / "history.csv").string(),
          (dir / "summary.json").string());
  return outcome;
}

}  // namespace debond
