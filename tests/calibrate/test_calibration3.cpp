// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The calibration search on a 3D specimen (targets with [specimen]
// dimension = 3): a simple cubic bar of parallel-bonded spheres has
// E = (pi / 4) Eb and nu = 0 for every kn/ks, so the search reaches a target
// modulus in a couple of tests, and reports a Poisson's ratio of 0.35 as out
// of reach instead of claiming it. Mistakes in the 3D specimen keys come
// back at their file and line.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include "calibrate/material_file.h"
#include "calibrate/search.h"
#include "calibrate/targets.h"
#include "scenario/parse.h"

#ifndef DEBOND_SOURCE_DIR
#define DEBOND_SOURCE_DIR "."
#endif

namespace debond {
namespace {

namespace fs = std::filesystem;

const bool kOneThread = [] {
  omp_set_num_threads(1);
  return true;
}();

CalibrationTargets latticeTargets() {
  const TargetsParse p =
      parseTargets(std::string(DEBOND_SOURCE_DIR) + "/scenarios/3d/lattice-targets.toml");
  for (const auto& d : p.errors) ADD_FAILURE() << formatDiagnostic(d);
  return p.targets.value_or(CalibrationTargets{});
}

TEST(Calibration3, SimpleCubicBarReachesItsTargetModulus) {
  const CalibrationTargets t = latticeTargets();
  ASSERT_EQ(t.specimen.dimension, 3);
  const CalibrationOutcome out = calibrate(t);
  ASSERT_TRUE(out.errors.empty()) << out.errors.front();
  for (const auto& test : out.tests) std::printf("  %s\n", describeTest(test).c_str());
  for (const auto& c : out.checks) std::printf("  %s\n", describeCheck(c).c_str());
  EXPECT_TRUE(out.allMet());
  EXPECT_NEAR(out.final.modulus / t.modulus, 1, t.modulusTolerance);
  EXPECT_NEAR(out.final.poisson, 0, 1e-6);
  // E = (pi / 4) Eb on this lattice: the bond modulus found is 4 E / pi.
  EXPECT_NEAR(out.params.bondModulus / (4 * t.modulus / kPi), 1, 0.01);
  EXPECT_LE(out.tests.size(), 3u);
  const std::string text = materialFileText(t, out, "debond calibrate lattice-targets.toml");
  EXPECT_NE(text.find("y-z cross-section"), std::string::npos);
  EXPECT_NE(text.find("simple_cubic lattice"), std::string::npos);
  EXPECT_NE(text.find("the spheres' density"), std::string::npos);
  EXPECT_EQ(text.find("thermal_expansion"), std::string::npos);  // none given, none written
  // The expansion coefficient is not calibrated: it goes into the material as given.
  CalibrationTargets hot = t;
  hot.thermalExpansion = 5e-6;
  const std::string withAlpha = materialFileText(hot, out, "debond calibrate lattice-targets.toml");
  EXPECT_NE(withAlpha.find("\nthermal_expansion = 5e-06\n"), std::string::npos) << withAlpha;
}

TEST(Calibration3, APoissonRatioBeyondTheLatticeIsReportedOutOfReach) {
  CalibrationTargets t = latticeTargets();
  t.poisson = 0.35;
  const CalibrationOutcome out = calibrate(t);
  ASSERT_TRUE(out.errors.empty()) << out.errors.front();
  for (const auto& test : out.tests) std::printf("  %s\n", describeTest(test).c_str());
  for (const auto& c : out.checks) std::printf("  %s\n", describeCheck(c).c_str());
  ASSERT_EQ(out.checks.size(), 2u);
  const TargetCheck& e = out.checks[0];
  const TargetCheck& nu = out.checks[1];
  EXPECT_TRUE(e.met);
  EXPECT_FALSE(nu.met);
  EXPECT_FALSE(nu.reachable);
  EXPECT_NE(nu.note.find("out of reach"), std::string::npos) << nu.note;
  EXPECT_NE(nu.note.find("3D sphere packings"), std::string::npos) << nu.note;
  EXPECT_FALSE(out.allMet());
  // The search went to the upper end of the kn/ks range before saying so.
  EXPECT_NEAR(out.tests.back().params.stiffnessRatio, t.stiffnessRatioMax, 1e-9);
}

TEST(Calibration3, ThreeDimensionalSpecimenKeysAreChecked) {
  const fs::path file = fs::temp_directory_path() / "debond-targets3-bad.toml";
  {
    std::ofstream out(file);
    out << "[material]\nname = \"x\"\nmodel = \"parallel_bond\"\ndensity = 2500\n"
           "[targets]\nmodulus = \"1 GPa\"\npoisson = 0\n"
           "[specimen]\ndimension = 3\nkind = \"simple_cubic\"\nradius = \"1 um\"\n"
           "length = \"32 um\"\nwidth = \"8 um\"\nporosity = 0.4\nthickness = 1\n"
           "[start]\nmodulus = \"1 GPa\"\nstiffness_ratio = 2\ntensile_strength = 1e9\n"
           "shear_strength = 1e9\n";
  }
  const TargetsParse p = parseTargets(file.string());
  fs::remove(file);
  ASSERT_FALSE(p.targets);
  std::string all;
  for (const auto& d : p.errors) all += formatDiagnostic(d) + "\n";
  std::printf("%s", all.c_str());
  EXPECT_NE(all.find(":14:"), std::string::npos) << all;  // porosity
  EXPECT_NE(all.find("porosity"), std::string::npos) << all;
  EXPECT_NE(all.find("lattice"), std::string::npos) << all;
  EXPECT_NE(all.find("thickness"), std::string::npos) << all;
  EXPECT_NE(all.find("spheres have no thickness"), std::string::npos) << all;
}

}  // namespace
}  // namespace debond
