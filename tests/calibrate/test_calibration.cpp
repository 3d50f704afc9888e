// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The calibration and the rate and strength behaviour of the virtual
// tension test, on small specimens so that each runs in seconds:
//   * the glass targets (60 GPa, 0.23) are reached by the search on a short
//     strip within its tolerances, in a few tests, and the material file it
//     writes is a valid include that gives back the same micro-parameters;
//   * a softening-bonded specimen's yield point, first yield and peak move
//     in proportion to the bond strengths (strengths and Up_max doubled);
//   * the loading-rate study (Fig. 5): the moduli at 0.02 and 0.1 m/s agree
//     within 2 %, as the paper found for v <= 0.1 m/s;
//   * mistakes in a targets file come back as file:line diagnostics.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "calibrate/material_file.h"
#include "calibrate/search.h"
#include "calibrate/targets.h"
#include "calibrate/tension.h"
#include "scenario/parse.h"

#ifndef DEBOND_SOURCE_DIR
#define DEBOND_SOURCE_DIR "."
#endif

namespace debond {
namespace {

namespace fs = std::filesystem;

const std::string kSource = DEBOND_SOURCE_DIR;

CalibrationTargets loadTargets(const std::string& name) {
  const TargetsParse p = parseTargets(kSource + "/scenarios/calibration/" + name);
  for (const auto& d : p.errors) ADD_FAILURE() << formatDiagnostic(d);
  return p.targets.value_or(CalibrationTargets{});
}

TEST(Calibration, GlassOnAShortStripReachesItsModulusAndPoissonRatio) {
  CalibrationTargets t = loadTargets("glass-targets.toml");
  t.specimen.length = 200e-6;  // the shipped file calibrates on the 1 mm strip
  const auto t0 = std::chrono::steady_clock::now();
  const CalibrationOutcome out = calibrate(t);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  ASSERT_TRUE(out.errors.empty()) << out.errors.front();
  EXPECT_TRUE(out.allMet());
  EXPECT_NEAR(out.final.modulus / 60e9, 1, 0.02);
  EXPECT_NEAR(out.final.poisson, 0.23, 0.02);
  EXPECT_LE(out.tests.size(), 20u);
  std::printf("glass on a %g um strip: %zu tests, %.1f s, E %.4g GPa, nu %.4f\n",
              t.specimen.length * 1e6, out.tests.size(), seconds, out.final.modulus * 1e-9,
              out.final.poisson);
  // The achieved values are those of a test run with the written parameters.
  const CalibrationTest& last = out.tests.back();
  EXPECT_EQ(last.params.bondModulus, out.params.bondModulus);
  EXPECT_EQ(last.result.modulus, out.final.modulus);

  // The material file is a valid include: a scenario that uses it gets back
  // the calibrated micro-parameters (7 significant digits).
  const fs::path dir = fs::temp_directory_path() / "debond-calibration-test";
  fs::create_directories(dir / "materials");
  fs::create_directories(dir / "paper");
  {
    std::ofstream(dir / "materials" / "glass.toml") << materialFileText(t, out, "debond test");
    fs::copy_file(kSource + "/scenarios/paper/fibre-tension.toml",
                  dir / "paper" / "fibre-tension.toml", fs::copy_options::overwrite_existing);
  }
  const ParseResult parsed = parseScenario((dir / "paper" / "fibre-tension.toml").string(), {});
  ASSERT_TRUE(parsed.scenario) << formatDiagnostic(parsed.errors.front());
  const ScenarioDef& s = *parsed.scenario;
  ASSERT_EQ(s.materials.size(), 1u);
  ASSERT_EQ(s.bonds.size(), 1u);
  EXPECT_EQ(s.materials[0].name, "glass");
  EXPECT_EQ(s.bonds[0].model, "parallel_bond");
  EXPECT_EQ(s.bonds[0].groupA, "fibre");
  EXPECT_EQ(s.bonds[0].kind, "fibre");
  const auto& pb = std::get<ParallelBond::Params>(s.bonds[0].params);
  EXPECT_NEAR(pb.modulus / out.params.bondModulus, 1, 1e-6);
  EXPECT_NEAR(pb.stiffnessRatio / out.params.stiffnessRatio, 1, 1e-6);
  EXPECT_NEAR(s.materials[0].contactModulus / out.params.bondModulus, 1, 1e-6);
  EXPECT_EQ(s.materials[0].density, 2540);
  fs::remove_all(dir);
}

TEST(Calibration, MaterialFileSaysWhichDensityItWrites) {
  // The calibration runs its specimen with discs of the targets' density:
  // the file writes that as `density` and says it is the discs', with the
  // bulk density it gives at the specimen's porosity, 2540 x (1 - 0.16).
  CalibrationTargets t;
  t.name = "glass";
  t.model = "parallel_bond";
  t.group = t.kind = "fibre";
  t.density = 2540;
  CalibrationOutcome out;
  out.final.porosity = 0.16;
  const std::string text = materialFileText(t, out, "debond test");
  EXPECT_NE(text.find("# the discs' density; packed at porosity 0.160 (the calibration specimen) "
                      "it gives a bulk density of 2133.6 kg/m^3.\n"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("bulk_density = \"2540 kg/m^3\" instead"), std::string::npos) << text;
  EXPECT_NE(text.find("\ndensity = \"2540 kg/m^3\"\n"), std::string::npos) << text;
}

TEST(Calibration, TargetsFileMistakesAreReportedWithFileLineAndSuggestion) {
  const fs::path file = fs::temp_directory_path() / "debond-bad-targets.toml";
  std::ofstream(file) << "[material]\nname = \"glass\"\nmodel = \"parallel_bond\"\n"
                         "density = \"2540 kg/m^3\"\n[targets]\nmodulus = \"60 GPa\"\n"
                         "poison = 0.23\n[specimen]\nlength = \"3 GPa\"\nwidth = \"28 um\"\n"
                         "[start]\nmodulus = \"25 GPa\"\nstiffness_ratio = 2.5\n"
                         "tensile_strength = \"2 GPa\"\nshear_strength = \"2 GPa\"\n"
                         "max_plastic_disp = \"1 um\"\n";
  const TargetsParse p = parseTargets(file.string());
  fs::remove(file);
  EXPECT_FALSE(p.targets);
  std::string all;
  for (const auto& d : p.errors) all += formatDiagnostic(d) + "\n";
  EXPECT_NE(
      all.find(":7:1: targets.poison: unknown key 'poison' in [targets]; did you mean 'poisson'?"),
      std::string::npos)
      << all;
  EXPECT_NE(all.find("targets.poisson: missing required key"), std::string::npos) << all;
  EXPECT_NE(all.find("specimen.length"), std::string::npos) << all;  // a pressure for a length
  EXPECT_NE(all.find("start.max_plastic_disp: key 'max_plastic_disp' does not apply to model "
                     "'parallel_bond'"),
            std::string::npos)
      << all;
}

/// Stress at the first sample where a bond has yielded (unit: Pa), 0 if none.
Real firstYieldStress(const TensionResult& r) {
  for (const auto& q : r.samples)
    if (q.yielded > 0) return q.stress;
  return 0;
}

TEST(Calibration, SofteningYieldScalesWithTheBondStrengths) {
  // Strengths and Up_max doubled: every bond's law becomes F(u) -> 2 F(u / 2)
  // (stiffness unchanged), so a quasi-static curve becomes sigma(eps) ->
  // 2 sigma(eps / 2): the first bond yields at twice the stress, the peak is
  // doubled, and the 0.2 % offset yield of the first curve is the 0.4 %
  // offset yield of the second (a fixed 0.2 % offset is not scale-free: on
  // this small specimen's gradual knee it moves by 1.91, see
  // docs/calibration-results.md).
  CalibrationTargets t = loadTargets("epoxy-targets.toml");
  t.specimen.length = 60e-6;
  t.specimen.width = 30e-6;
  MicroParams p = t.start;
  const TensionResult a = runTension(tensionScenario(t, p), tensionOptions(t, true));
  p.tensile *= 2;
  p.shear *= 2;
  p.maxPlasticDisp *= 2;
  const TensionResult b = runTension(tensionScenario(t, p), tensionOptions(t, true));
  ASSERT_TRUE(a.ok()) << a.errors.front();
  ASSERT_TRUE(b.ok()) << b.errors.front();
  TensionCriteria doubledOffset;
  doubledOffset.yieldOffset = 2 * TensionCriteria{}.yieldOffset;
  const TensionResult b2 = analyseTension(b.samples, {}, doubledOffset);
  ASSERT_TRUE(a.hasYield && b.hasYield && b2.hasYield);
  std::printf(
      "yield %.4g -> %.4g MPa (x %.4f; fixed 0.2 %% offset: x %.4f), peak x %.4f, first "
      "yield x %.4f\n",
      a.yieldStress * 1e-6, b2.yieldStress * 1e-6, b2.yieldStress / a.yieldStress,
      b.yieldStress / a.yieldStress, b.peakStress / a.peakStress,
      firstYieldStress(b) / firstYieldStress(a));
  EXPECT_NEAR(b2.yieldStress / a.yieldStress, 2, 0.06);
  EXPECT_NEAR(b2.yieldStrain / a.yieldStrain, 2, 0.06);
  EXPECT_NEAR(b.peakStress / a.peakStress, 2, 0.06);
  EXPECT_NEAR(firstYieldStress(b) / firstYieldStress(a), 2, 0.06);
  // Yield is a plastic event: beyond the elastic window, with bonds yielded.
  EXPECT_GT(a.yieldStrain, a.windowHi);
  EXPECT_GT(firstYieldStress(a), 0);
}

TEST(Calibration, ModulusConvergesForLoadingRatesUpToATenthOfAMetrePerSecond) {
  // The shipped loading-rate scenario, cut to a 100 um strip.
  const std::vector<std::string> small = {
      R"(specimen.region={shape="rectangle",min=[0,0],max=[100e-6,28.4e-6]})",
      R"(boundary[1].select.region={shape="rectangle",min=[92.5e-6,-2e-6],max=[102e-6,30.4e-6]})",
      "stop.displacement=0.11e-6"};
  Real modulus[2] = {0, 0};
  const Real speed[2] = {0.02, 0.1};
  for (int k = 0; k < 2; ++k) {
    std::vector<std::string> o = small;
    o.push_back(fmt::format("boundary[0].velocity=[{}, 0]", -speed[k]));
    o.push_back(fmt::format("boundary[1].velocity=[{}, 0]", speed[k]));
    const ParseResult parsed = parseScenario(kSource + "/scenarios/paper/loading-rate.toml", o);
    ASSERT_TRUE(parsed.scenario) << formatDiagnostic(parsed.errors.front());
    const TensionResult r = runTension(*parsed.scenario, TensionOptions{});
    ASSERT_TRUE(r.ok()) << r.errors.front();
    EXPECT_NEAR(r.samples.back().strain, 0.0025, 2e-4);
    modulus[k] = r.modulus;
  }
  std::printf("100 um strip: E %.4g GPa at 0.02 m/s, %.4g GPa at 0.1 m/s (%+.2f %%)\n",
              modulus[0] * 1e-9, modulus[1] * 1e-9, 100 * (modulus[1] / modulus[0] - 1));
  EXPECT_NEAR(modulus[1] / modulus[0], 1, 0.02);
}

}  // namespace
}  // namespace debond
