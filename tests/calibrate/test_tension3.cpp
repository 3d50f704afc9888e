// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The 3D virtual tension test (calibrate/tension3.h) against closed forms,
// on bars of equal spheres joined by contact bonds (normal spring kn and
// shear spring ks at each contact, no moment), the grips fixing vx only:
//   * simple cubic, spacing 2R, pulled along a lattice axis: each row along x
//     is a chain of springs kn carrying the stress over a (2R)^2 cell, and
//     the lateral bonds see no stretch: E = kn / (2R), nu = 0 exactly;
//   * face-centred cubic (cube side a = 2 sqrt(2) R, 12 neighbours), central
//     springs only (ks -> 0), pulled along a cube axis: a Bravais lattice
//     deforms affinely, C_ijkl = (kn (2R)^2 / V_atom) sum over the 6 bond
//     directions of n_i n_j n_k n_l with V_atom = a^3 / 4 = 4 sqrt(2) R^3,
//     so C11 = kn / (sqrt(2) R), C12 = C44 = C11 / 2, and along [100]
//     E = (C11 - C12)(C11 + 2 C12) / (C11 + C12) = sqrt(2) kn / (3 R),
//     nu = C12 / (C11 + C12) = 1/3;
//   * a random packing beside its affine (Voigt) estimate with bond
//     coordination z and porosity phi:
//     E = z (1 - phi) kn (2 kn + 3 ks) / (2 pi R (4 kn + ks)),
//     nu = (kn - ks) / (4 kn + ks).
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>

#include "calibrate/tension3.h"
#include "setup/build_world3.h"

namespace debond {
namespace {

constexpr Real kR = 1e-6;  // lattice sphere radius (m)

// Small specimens: one thread runs them fastest (results are the same bits
// on any thread count).
const bool kOneThread = [] {
  omp_set_num_threads(1);
  return true;
}();

/// A bar [0, length] x [0, side] x [0, side] of spheres, contact-bonded with
/// springs kn, ks where they touch, and grips of `grip` at each end whose vx
/// is prescribed (+-v); vy, vz and the spins are free.
ScenarioDef bar3(SpecimenDef::Kind kind, Real length, Real side, Real kn, Real ks, Real grip,
                 Real v) {
  ScenarioDef s;
  s.name = "bar3";
  s.type = "tension";
  s.dimension = 3;
  s.localDamping = 0.7;
  MaterialDef m;
  m.name = "sphere";
  m.density = 2500;
  m.contactStiffness = kn;
  m.stiffnessRatio = kn / ks;
  s.materials.push_back(m);
  s.groups.push_back({"sphere", "sphere", std::nullopt, {}, {}});
  s.specimen.kind = kind;
  s.specimen.radius = kR;
  s.specimen.region3.shape = Region3Def::Shape::Box;
  s.specimen.region3.min = {0, 0, 0};
  s.specimen.region3.max = {length, side, side};
  s.bondGapTolerance = 1e-3 * kR;
  BondDef b;
  b.groupA = b.groupB = "sphere";
  b.kind = "sphere";
  b.model = "contact_bond";
  ContactBond::Params q;
  q.normalStiffness = kn;
  q.shearStiffness = ks;
  q.tensileStrength = q.shearStrength = 1e12;  // never breaks
  b.params = q;
  s.bonds.push_back(b);
  for (int side3 = 0; side3 < 2; ++side3) {
    BoundaryDef g;
    g.name = side3 ? "right" : "left";
    Region3Def box;
    box.shape = Region3Def::Shape::Box;
    box.min = {side3 ? length - grip : -kR, -kR, -kR};
    box.max = {side3 ? length + kR : grip, side + kR, side + kR};
    g.select.region3 = box;
    g.fixVx = true;
    g.velocity3 = {side3 ? v : -v, 0, 0};
    s.boundaries.push_back(g);
  }
  s.stop.displacement = 1;  // unused: the options give the target strain
  return s;
}

TensionOptions elasticOptions() {
  TensionOptions opt;
  opt.targetStrain = 1e-3;
  opt.rampStrain = 3e-4;
  opt.samples = 100;
  opt.stopAtFailure = false;
  return opt;
}

TEST(Tension3Test, SimpleCubicContactBondBarGivesKnOver2RAndNoContraction) {
  const Real kn = 1e4, ks = 5e3;  // N/m
  // 16 x 4 x 4 spheres; grips: the two end layers (centres R and 3R, and
  // 29R and 31R): gauge 26 R.
  const ScenarioDef def =
      bar3(SpecimenDef::Kind::SimpleCubic, 32 * kR, 8 * kR, kn, ks, 4 * kR, 0.01);
  BuildResult3 built;
  const TensionResult3 r = runTension3(def, elasticOptions(), built);
  ASSERT_TRUE(r.ok()) << r.errors.front();
  EXPECT_EQ(r.particleCount, 256u);
  EXPECT_NEAR(r.gaugeLength, 26 * kR, 1e-9 * kR);
  EXPECT_NEAR(r.area, 64 * kR * kR, 1e-9 * kR * kR);
  const Real modulus = kn / (2 * kR);
  Real maxKinetic = 0;
  for (const auto& s : r.samples) maxKinetic = std::max(maxKinetic, s.kineticOverStrain);
  std::printf(
      "simple cubic: E %.6g GPa (closed form %.6g, error %+.4f %%), grip E %.6g GPa, nu_y %.3g, "
      "nu_z %.3g, R^2 %.6f, kinetic / strain energy at most %.3g, %lld steps\n",
      r.modulus * 1e-9, modulus * 1e-9, 100 * (r.modulus / modulus - 1), r.gripModulus * 1e-9,
      r.poissonY, r.poissonZ, r.linearity, maxKinetic, static_cast<long long>(r.steps));
  EXPECT_NEAR(r.modulus / modulus, 1, 0.01);
  EXPECT_NEAR(r.gripModulus / modulus, 1, 0.01);
  EXPECT_NEAR(r.poissonY, 0, 1e-6);
  EXPECT_NEAR(r.poissonZ, 0, 1e-6);
  EXPECT_NEAR(r.poisson, 0, 1e-6);
  EXPECT_GT(r.linearity, 0.9999);
}

TEST(Tension3Test, SimpleCubicModulusDoesNotDependOnThePullingRate) {
  // Quasi-static: halving the grip speed moves E by far less than 1 %.
  const Real kn = 1e4, ks = 5e3;
  Real e[2];
  for (int k = 0; k < 2; ++k) {
    const Real v = k ? 0.005 : 0.02;
    const TensionResult3 r = runTension3(
        bar3(SpecimenDef::Kind::SimpleCubic, 32 * kR, 8 * kR, kn, ks, 4 * kR, v), elasticOptions());
    ASSERT_TRUE(r.ok()) << r.errors.front();
    e[k] = r.modulus;
  }
  std::printf("simple cubic: E %.6g GPa at 0.02 m/s, %.6g GPa at 0.005 m/s (%+.4f %%)\n",
              e[0] * 1e-9, e[1] * 1e-9, 100 * (e[0] / e[1] - 1));
  EXPECT_NEAR(e[0] / e[1], 1, 0.003);
}

TEST(Tension3Test, FccCentralSpringBarApproachesTheCubicLatticeModulus) {
  // Free surfaces carry fewer bonds: a bar of side W carries
  // F = E (W - d)^2 eps for some offset d, so the difference of the square
  // roots of two bars' stiffnesses S = F / eps cancels d:
  //   E = ((sqrt S2 - sqrt S1) / (W2 - W1))^2.
  // Planes of spheres lie sqrt(2) R apart across the bar.
  const Real kn = 1e4, ks = 1e-6 * kn;  // central springs
  const Real pitch = std::sqrt(2.0) * kR;
  Real stiffness[2], width[2], nu[2];
  for (int k = 0; k < 2; ++k) {
    const int layers = k ? 8 : 4;
    width[k] = 2 * kR + (layers - 1) * pitch;
    const TensionResult3 r = runTension3(
        bar3(SpecimenDef::Kind::Fcc, 30 * kR, width[k], kn, ks, 3 * kR, 0.01), elasticOptions());
    ASSERT_TRUE(r.ok()) << r.errors.front();
    stiffness[k] = r.modulus * r.area;
    nu[k] = r.poisson;
    std::printf(
        "fcc %d x %d layers: %zu spheres, E over the box face %.5g GPa, nu_y %.4f, nu_z "
        "%.4f\n",
        layers, layers, r.particleCount, r.modulus * 1e-9, r.poissonY, r.poissonZ);
  }
  const Real slope = (std::sqrt(stiffness[1]) - std::sqrt(stiffness[0])) / (width[1] - width[0]);
  const Real measured = slope * slope;
  const Real modulus = std::sqrt(2.0) * kn / (3 * kR);
  // The free surfaces contract more than the bulk: nu = nu_bulk + b / W,
  // the bulk value from the two widths.
  const Real nuBulk = (width[1] * nu[1] - width[0] * nu[0]) / (width[1] - width[0]);
  std::printf(
      "fcc: bulk E %.5g GPa (closed form %.5g, error %+.3f %%), nu %.4f and %.4f, bulk "
      "%.4f (closed form 1/3)\n",
      measured * 1e-9, modulus * 1e-9, 100 * (measured / modulus - 1), nu[0], nu[1], nuBulk);
  EXPECT_NEAR(measured / modulus, 1, 0.02);
  EXPECT_NEAR(nuBulk, 1.0 / 3.0, 0.015);
  EXPECT_GT(nu[0], nu[1]);
}

TEST(Tension3Test, RandomPackingBesideTheAffineEstimate) {
  const Real kn = 1e4, ks = 2.5e3;
  ScenarioDef def = bar3(SpecimenDef::Kind::Random, 24 * kR, 10 * kR, kn, ks, 3 * kR, 0.01);
  def.specimen.radiusMin = 1 * kR;
  def.specimen.radiusMax = 1.2 * kR;
  def.specimen.porosity = 0.38;
  def.specimen.seed = 3;
  def.bondGapTolerance = 0.05 * kR;
  BuildResult3 built;
  const TensionResult3 r = runTension3(def, elasticOptions(), built);
  ASSERT_TRUE(r.ok()) << r.errors.front();
  const Real z = built.packing.bondCoordination, phi = built.packing.stats.porosity;
  Real meanR = 0;
  for (Real x : built.world.particles.radius) meanR += x;
  meanR /= Real(built.world.particles.size());
  const Real voigtE = z * (1 - phi) * kn * (2 * kn + 3 * ks) / (2 * kPi * meanR * (4 * kn + ks));
  const Real voigtNu = (kn - ks) / (4 * kn + ks);
  std::printf(
      "random packing: %zu spheres, porosity %.4f, bond coordination %.3f; E %.5g GPa "
      "(affine %.5g, ratio %.3f), nu_y %.4f nu_z %.4f mean %.4f (affine %.4f), R^2 %.5f\n",
      r.particleCount, phi, z, r.modulus * 1e-9, voigtE * 1e-9, r.modulus / voigtE, r.poissonY,
      r.poissonZ, r.poisson, voigtNu, r.linearity);
  ASSERT_TRUE(std::isfinite(r.modulus));
  ASSERT_TRUE(std::isfinite(r.poisson));
  EXPECT_GT(r.modulus, 0.5 * voigtE);
  EXPECT_LT(r.modulus, 2 * voigtE);
  EXPECT_LT(r.poisson, 0.5);
}

TEST(Tension3Test, AnalysisReportsBothLateralRatiosAndTheirMean) {
  std::vector<TensionSample3> rec;
  for (int k = 0; k <= 100; ++k) {
    TensionSample3 s;
    s.strain = s.axialStrainMiddle = 1e-5 * k;
    s.stress = 5e9 * s.strain;
    s.lateralStrain = -0.2 * s.strain;
    s.lateralStrainZ = -0.3 * s.strain;
    rec.push_back(s);
  }
  const TensionResult3 r = analyseTension3(rec, {TensionWindow::Basis::Strain, 1e-4, 8e-4});
  ASSERT_TRUE(r.ok()) << r.errors.front();
  EXPECT_NEAR(r.modulus / 5e9, 1, 1e-9);
  EXPECT_NEAR(r.poissonY, 0.2, 1e-9);
  EXPECT_NEAR(r.poissonZ, 0.3, 1e-9);
  EXPECT_NEAR(r.poisson, 0.25, 1e-9);
}

TEST(Tension3Test, AGripAtOneEndOnlyIsRefused) {
  ScenarioDef def = bar3(SpecimenDef::Kind::SimpleCubic, 32 * kR, 8 * kR, 1e4, 5e3, 4 * kR, 0.01);
  def.boundaries.pop_back();
  const TensionResult3 r = runTension3(def, elasticOptions());
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.errors.front().find("grip at each end"), std::string::npos) << r.errors.front();
}

}  // namespace
}  // namespace debond
