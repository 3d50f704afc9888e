// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// CalibrationOutcome -> material file text (material_file.h). Values are
// written as quantity strings with 7 significant digits, so the file reads
// like the hand-written ones and the rounding moves no result measurably.
#include "calibrate/material_file.h"

#include <fmt/format.h>

#include <cmath>

namespace debond {

namespace {

/// A quantity string: "25.12345 GPa".
std::string quantity(Real v, Real unitInSi, const char* unit) {
  return fmt::format("\"{:.7g} {}\"", v / unitInSi, unit);
}

/// A stress in MPa, or in GPa from 1 GPa up.
std::string stress(Real v) { return v >= 1e9 ? quantity(v, 1e9, "GPa") : quantity(v, 1e6, "MPa"); }

std::string valueText(const TargetCheck& c) {
  if (!std::isfinite(c.achieved)) return "not reached";
  if (c.name == "modulus") return fmt::format("{:.4g} GPa", c.achieved * 1e-9);
  if (c.name == "yield_stress") return fmt::format("{:.4g} MPa", c.achieved * 1e-6);
  if (c.name == "plateau_strain") return fmt::format("{:.4g} %", c.achieved * 100);
  return fmt::format("{:.4f}", c.achieved);
}

std::string targetText(const TargetCheck& c) {
  if (c.name == "modulus") return fmt::format("{:.4g} GPa", c.target * 1e-9);
  if (c.name == "yield_stress") return fmt::format("{:.4g} MPa", c.target * 1e-6);
  if (c.name == "plateau_strain") return fmt::format("{:.4g} %", c.target * 100);
  return fmt::format("{:.4f}", c.target);
}

std::string errorText(const TargetCheck& c) {
  if (!std::isfinite(c.error)) return "-";
  return c.relative ? fmt::format("{:+.2f} %", 100 * c.error) : fmt::format("{:+.4f}", c.error);
}

std::string toleranceText(const TargetCheck& c) {
  return c.relative ? fmt::format("{:g} %", 100 * c.tolerance) : fmt::format("{:g}", c.tolerance);
}

}  // namespace

std::string describeTest(const CalibrationTest& test) {
  const MicroParams& p = test.params;
  const TensionResult& r = test.result;
  std::string line = fmt::format("test {:2d} {:<8} Eb {:.5g} GPa, kn/ks {:.5g}", test.index,
                                 test.phase, p.bondModulus * 1e-9, p.stiffnessRatio);
  if (test.phase == "strength")
    line += fmt::format(", sigma_c {:.5g} MPa, Up_max {:.4g} um", p.tensile * 1e-6,
                        p.maxPlasticDisp * 1e6);
  line += fmt::format(" -> E {:.4g} GPa, nu {:.4f}", r.modulus * 1e-9, r.poisson);
  if (test.phase == "strength")
    line += fmt::format(", yield {}, plateau end {}",
                        r.hasYield ? fmt::format("{:.4g} MPa", r.yieldStress * 1e-6) : "none",
                        r.hasPlateauEnd ? fmt::format("{:.4g} %", 100 * r.plateauStrain) : "none");
  return line;
}

std::string describeCheck(const TargetCheck& c) {
  const std::string verdict = c.met ? "met" : !c.reachable ? "OUT OF REACH" : "NOT MET";
  std::string line =
      fmt::format("{:<15} target {:<11} achieved {:<12} error {:<10} (tolerance {}) {}", c.name,
                  targetText(c), valueText(c), errorText(c), toleranceText(c), verdict);
  if (!c.note.empty()) line += ": " + c.note;
  return line;
}

std::string materialFileText(const CalibrationTargets& t, const CalibrationOutcome& out,
                             const std::string& commandLine) {
  const MicroParams& p = out.params;
  const CalibrationSpecimen& sp = t.specimen;
  const TensionResult& r = out.final;
  const bool soft = t.softening();
  std::string s;
  auto line = [&s](const std::string& text) { s += text.empty() ? "#\n" : "# " + text + "\n"; };

  line(fmt::format("Material '{}' ({} bonds between {} particles), written by `debond calibrate`",
                   t.name, t.model, t.group));
  line("from the targets in " + t.file + " (docs/models.md section 6, paper Table 1).");
  line("Command: " + commandLine);
  line("");
  line(
      fmt::format("Targets and what the virtual tension test with these parameters (test {} of {}) "
                  "reached:",
                  out.finalTest, out.tests.size()));
  for (const TargetCheck& c : out.checks) line("  " + describeCheck(c));
  line(out.allMet() ? "All reachable targets met." : "NOT every target was met: see above.");
  for (const auto& e : out.errors) line("Error: " + e);
  line("");
  if (sp.dimension == 3) {
    line("3D: stress is the grip force / the bar's y-z cross-section; nu is the mean of the");
    line("lateral ratios in y and z.");
  } else {
    line("2D is read as plane stress: the disc assembly is a sheet of thickness t, stress is the");
    line("grip force / (width x t), and E and nu are the in-plane values, compared directly with");
    line("the 3D targets (a plane-strain reading would compare E/(1 - nu^2) and nu/(1 - nu)).");
  }
  line(fmt::format(
      "E and nu are least-squares slopes in the elastic window ({:g}-{:g} % of the peak",
      100 * t.window.lo, 100 * t.window.hi));
  line("stress) against the affine strain of the middle third of the gauge (the slope");
  line(
      fmt::format("against the grip strain, in the same test: {:.4g} GPa).", r.gripModulus * 1e-9));
  if (soft)
    line(
        fmt::format("Yield: 0.2 % offset on the stress-grip strain curve; plateau end: stress "
                    "below {:g} x its peak.",
                    t.criteria.plateauFraction));
  line("");
  if (sp.dimension == 3 && sp.kind != "random")
    line(
        fmt::format("Specimen: {:g} x {:g} x {:g} um box, {} lattice of spheres of radius {:g} um,",
                    sp.length * 1e6, sp.width * 1e6, sp.height * 1e6, sp.kind, sp.radius * 1e6));
  else if (sp.dimension == 3)
    line(
        fmt::format("Specimen: {:g} x {:g} x {:g} um box of spheres, radii uniform in [{:g}, {:g}] "
                    "um, porosity target {:g} (reached {:.3f}),",
                    sp.length * 1e6, sp.width * 1e6, sp.height * 1e6, sp.radiusMin * 1e6,
                    sp.radiusMax * 1e6, sp.porosity, r.porosity));
  else
    line(fmt::format(
        "Specimen: {:g} x {:g} um rectangle, radii uniform in [{:g}, {:g}] um, porosity "
        "target {:g} (reached {:.3f}),",
        sp.length * 1e6, sp.width * 1e6, sp.radiusMin * 1e6, sp.radiusMax * 1e6, sp.porosity,
        r.porosity));
  line(
      fmt::format("seed {}, {} particles, bond gap tolerance {:g} um; grips of {:g} um at each end "
                  "pulled apart at",
                  sp.seed, r.particleCount, sp.gapTolerance * 1e6, sp.gripLength * 1e6));
  if (sp.dimension == 3)
    line(fmt::format("+-{:g} m/s (speed ramped up over {:g} % strain), local damping {:g}.",
                     sp.velocity, 100 * t.rampStrain, sp.localDamping));
  else
    line(fmt::format(
        "+-{:g} m/s (speed ramped up over {:g} % strain), local damping {:g}, t = {:g} m.",
        sp.velocity, 100 * t.rampStrain, sp.localDamping, sp.thickness));
  int elastic = 0, strength = 0;
  for (const auto& test : out.tests) (test.phase == "elastic" ? elastic : strength) += 1;
  line(fmt::format("Virtual tests: {} ({} elastic to {:g} % strain{}), wall time {:.0f} s.",
                   out.tests.size(), elastic, 100 * t.elasticStrain,
                   soft ? fmt::format(", {} to failure", strength) : std::string(),
                   out.wallSeconds));
  for (const CalibrationTest& test : out.tests) line("  " + describeTest(test));
  if (!soft)
    line("Strengths are not calibrated (no target): the start values of the targets file.");
  if (soft)
    line(fmt::format("Equivalent mode I fracture energy G = sigma_c Up_max / 2 = {:.4g} J/m^2.",
                     0.5 * p.tensile * p.maxPlasticDisp));

  s += "\n[[material]]\n";
  s += fmt::format("name = \"{}\"\n", t.name);
  // The calibration's specimen had discs of this density: the file says so,
  // and what the assembly then weighs.
  const char* particles = sp.dimension == 3 ? "spheres'" : "discs'";
  s += fmt::format(
      "# the {} density; packed at porosity {:.3f} (the calibration specimen) it gives "
      "a bulk density of {:.5g} kg/m^3.\n# For an assembly of {:g} kg/m^3 write "
      "bulk_density = {} instead (the {} density then follows from the packing).\n",
      particles, r.porosity, t.density * (1 - r.porosity), t.density,
      quantity(t.density, 1, "kg/m^3"), particles);
  s += fmt::format("density = {}\n", quantity(t.density, 1, "kg/m^3"));
  s += fmt::format("contact_modulus = {}\n", quantity(p.contactRatio * p.bondModulus, 1e9, "GPa"));
  s += fmt::format("stiffness_ratio = {:.7g}\n", p.stiffnessRatio);
  s += fmt::format("friction = {:g}\n", t.friction);
  if (t.thermalExpansion != 0) s += fmt::format("thermal_expansion = {:g}\n", t.thermalExpansion);
  s += "\n[[bonds.rule]]\n";
  s += fmt::format("groups = [\"{}\", \"{}\"]\n", t.group, t.group);
  s += fmt::format("kind = \"{}\"\n", t.kind);
  s += fmt::format("model = \"{}\"\n", t.model);
  s += fmt::format("modulus = {}\n", quantity(p.bondModulus, 1e9, "GPa"));
  s += fmt::format("stiffness_ratio = {:.7g}\n", p.stiffnessRatio);
  if (soft) {
    s += fmt::format("tensile_stress = {}\n", quantity(p.tensile, 1e6, "MPa"));
    s += fmt::format("shear_stress = {}\n", quantity(p.shear, 1e6, "MPa"));
    s += fmt::format("max_plastic_disp = {}\n", quantity(p.maxPlasticDisp, 1e-6, "um"));
  } else {
    s += fmt::format("tensile_strength = {}\n", stress(p.tensile));
    s += fmt::format("shear_strength = {}\n", stress(p.shear));
    if (p.radiusMultiplier != 1)
      s += fmt::format("radius_multiplier = {:.7g}\n", p.radiusMultiplier);
    if (p.momentFactor != 1) s += fmt::format("moment_factor = {:.7g}\n", p.momentFactor);
  }
  return s;
}

}  // namespace debond
