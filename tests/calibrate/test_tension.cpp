// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The virtual tension test against closed forms: a regular hexagonal
// lattice of equal discs joined by contact bonds (central spring kn and
// shear spring ks at each contact, no moment) has, in plane stress for
// thickness t (docs/models.md section 6),
//   E  = 2 sqrt(3) kn (kn + ks) / (t (3 kn + ks)),
//   nu = (kn - ks) / (3 kn + ks),
// with the stress carried by a row pitch of sqrt(3) R per lattice row. The
// test pins the whole measurement (grips, gauge, middle-third strains,
// stress, fits). The reduction of a record (analyseTension) is checked on
// synthetic curves whose yield, plateau end and failure are known exactly.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>

#include "calibrate/tension.h"
#include "setup/build_world.h"

namespace debond {
namespace {

constexpr Real kR = 1e-6;  // lattice disc radius (m)

// The specimens of this executable are small (hundreds to a few thousand
// discs): one thread runs them fastest, and on a shared machine several
// threads spinning at barriers can be many times slower. The results are the
// same bits on any thread count (tests/unit/test_determinism.cpp).
const bool kOneThread = [] {
  omp_set_num_threads(1);
  return true;
}();

/// A hexagonal lattice strip of `rows` rows and `columns` discs per row,
/// every touching pair contact-bonded with springs kn, ks, and grips of
/// three columns at each end pulled apart at +-v.
ScenarioDef latticeStrip(int rows, int columns, Real kn, Real ks, Real v) {
  ScenarioDef s;
  s.name = "lattice";
  s.type = "tension";
  s.localDamping = 0.7;
  MaterialDef m;
  m.name = "disc";
  m.density = 2500;
  m.contactStiffness = kn;
  m.stiffnessRatio = kn / ks;
  s.materials.push_back(m);
  s.groups.push_back({"disc", "disc", std::nullopt, {}, {}});
  s.specimen.kind = SpecimenDef::Kind::Hexagonal;
  s.specimen.radius = kR;
  s.specimen.region.shape = RegionDef::Shape::Rectangle;
  s.specimen.region.min = {0, 0};
  // Rows sqrt(3) R apart; the last half-disc of the odd rows sticks out by R.
  s.specimen.region.max = {2 * kR * columns + kR, 2 * kR + (rows - 1) * std::sqrt(3.0) * kR};
  s.bondGapTolerance = 1e-3 * kR;
  BondDef b;
  b.groupA = b.groupB = "disc";
  b.kind = "disc";
  b.model = "contact_bond";
  ContactBond::Params q;
  q.normalStiffness = kn;
  q.shearStiffness = ks;
  q.tensileStrength = q.shearStrength = 1e12;  // never breaks
  b.params = q;
  s.bonds.push_back(b);
  const Real grip = 5.5 * kR;  // three discs of the even rows, two of the odd ones
  for (int side = 0; side < 2; ++side) {
    BoundaryDef g;
    g.name = side ? "right" : "left";
    RegionDef box;
    box.shape = RegionDef::Shape::Rectangle;
    const Real xMax = s.specimen.region.max.x;
    box.min = {side ? xMax - grip : -kR, -kR};
    box.max = {side ? xMax + kR : grip, s.specimen.region.max.y + kR};
    g.select.region = box;
    g.fixVx = true;
    g.velocity = {side ? v : -v, 0};
    s.boundaries.push_back(g);
  }
  s.stop.displacement = 1;  // unused: the options give the target strain
  return s;
}

/// Force per unit grip strain and thickness of a lattice strip (unit: N/m),
/// and its Poisson's ratio.
struct StripResponse {
  Real stiffness = 0, poisson = 0;
};

StripResponse pullStrip(int rows, Real kn, Real ks) {
  TensionOptions opt;
  opt.targetStrain = 2e-3;
  opt.rampStrain = 5e-4;
  opt.samples = 100;
  opt.width = 1;  // stress = force / t: the stiffness is the modulus times the width
  opt.stopAtFailure = false;
  const TensionResult r = runTension(latticeStrip(rows, 50, kn, ks, 0.05), opt);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.errors.front());
  EXPECT_GT(r.linearity, 0.999);
  EXPECT_EQ(r.particleCount, std::size_t(rows * 50));
  return {r.modulus, r.poisson};
}

TEST(TensionTest, HexagonalContactBondLatticeGivesTheLatticeModulusAndPoissonRatio) {
  // A strip of N rows carries N row pitches of the bulk less one layer of
  // inter-row bonds (the free edges have no bonds beyond them): an edge
  // effect of order 1/N (3 % for 10 rows at kn = ks). The difference of two
  // strips of the same length cancels it and leaves the bulk modulus:
  //   E = (S_12 - S_6) / (6 sqrt(3) R t).
  for (const Real ratio : {1.0, 2.0, 4.0}) {  // kn / ks
    const Real kn = 1e9, ks = kn / ratio, t = 1;
    const StripResponse narrow = pullStrip(6, kn, ks), wide = pullStrip(12, kn, ks);
    const Real modulus = 2 * std::sqrt(3.0) * kn * (kn + ks) / (t * (3 * kn + ks));
    const Real poisson = (kn - ks) / (3 * kn + ks);
    const Real measured = (wide.stiffness - narrow.stiffness) / (6 * std::sqrt(3.0) * kR * t);
    std::printf(
        "kn/ks = %g: E %.5g GPa (closed form %.5g, error %+.3f %%), nu %.5f and %.5f "
        "(closed form %.5f)\n",
        ratio, measured * 1e-9, modulus * 1e-9, 100 * (measured / modulus - 1), narrow.poisson,
        wide.poisson, poisson);
    EXPECT_NEAR(measured / modulus, 1, 0.01) << "kn/ks = " << ratio;
    EXPECT_NEAR(wide.poisson, poisson, 0.01 * std::max(poisson, Real(0.1))) << "kn/ks = " << ratio;
    EXPECT_NEAR(narrow.poisson, poisson, 0.01 * std::max(poisson, Real(0.1)))
        << "kn/ks = " << ratio;
  }
}

// Each sample carries the energy ledger, and it closes: the grips' work is
// the strain energy held plus the kinetic energy and what damping took.
TEST(TensionTest, SamplesCarryAnEnergyLedgerThatCloses) {
  TensionOptions opt;
  opt.targetStrain = 2e-3;
  opt.rampStrain = 5e-4;
  opt.samples = 20;
  opt.stopAtFailure = false;
  const TensionResult r = runTension(latticeStrip(6, 30, 1e9, 5e8, 0.05), opt);
  ASSERT_TRUE(r.ok()) << r.errors.front();
  ASSERT_FALSE(r.samples.empty());
  const EnergyLedger& e = r.samples.back().energy;
  ASSERT_GT(e.fixityWork, 0);
  ASSERT_GT(e.strain, 0.5 * e.fixityWork);
  EXPECT_LT(std::abs(e.imbalance()), 0.01 * e.fixityWork)
      << "grips " << e.fixityWork << " strain " << e.strain << " kinetic " << e.kinetic
      << " damping " << e.damping;
  EXPECT_GE(r.samples.back().energy.fixityWork, r.samples.front().energy.fixityWork);
}

TEST(TensionTest, GripsAreFoundOnBothSidesOfASymmetricPull) {
  const ScenarioDef def = latticeStrip(4, 30, 1e9, 5e8, 0.1);
  const BuildResult built = buildWorld(def);
  ASSERT_TRUE(built.errors.empty()) << built.errors.front();
  // Both grips move, so both are "driven": the geometry splits them by x.
  EXPECT_TRUE(built.loading.held.empty());
  const TensionGeometry g = tensionGeometry(built.world, built.loading, 0);
  ASSERT_TRUE(g.errors.empty()) << g.errors.front();
  EXPECT_EQ(g.leftGrip.size(), g.rightGrip.size());
  EXPECT_NEAR(g.separationRate, 0.2, 1e-12);
  // Inner edges: the innermost grip centres, at 5 R and L - 5 R.
  const Real xMax = def.specimen.region.max.x;
  EXPECT_NEAR(g.gaugeLength, (xMax - 5 * kR) - 5 * kR, 1e-9 * kR);
  EXPECT_FALSE(g.middle.empty());
}

/// A record of an elastic-perfectly-plastic curve with a final drop.
std::vector<TensionSample> bilinearRecord(Real modulus, Real yield, Real plateauEnd, Real failEnd) {
  std::vector<TensionSample> s;
  for (int k = 0; k <= 4000; ++k) {
    TensionSample q;
    q.strain = 1e-5 * k;
    const Real eps = q.strain;
    const Real ey = yield / modulus;
    if (eps <= ey)
      q.stress = modulus * eps;
    else if (eps <= plateauEnd)
      q.stress = yield * (1 + 0.01 * (eps - ey) / (plateauEnd - ey));
    else
      q.stress =
          std::max(Real(0), 1.01 * yield * (1 - (eps - plateauEnd) / (failEnd - plateauEnd)));
    q.axialStrainMiddle = eps;
    q.lateralStrain = -0.3 * eps;
    s.push_back(q);
    if (eps > failEnd) break;
  }
  return s;
}

TEST(TensionTest, AnalysisFindsOffsetYieldPlateauEndAndFailure) {
  const Real E = 2.8e9, Y = 62e6;
  const std::vector<TensionSample> rec = bilinearRecord(E, Y, 0.03, 0.035);
  const TensionResult r = analyseTension(rec);
  ASSERT_TRUE(r.ok()) << r.errors.front();
  EXPECT_NEAR(r.modulus / E, 1, 1e-9);
  EXPECT_NEAR(r.gripModulus / E, 1, 1e-9);
  EXPECT_NEAR(r.poisson, 0.3, 1e-9);
  // The offset line E (eps - 0.002) meets the plateau, which hardens by
  // 1 % over its length (slope h), at eps* = (0.002 E + Y - h eps_y) / (E - h).
  ASSERT_TRUE(r.hasYield);
  const Real ey = Y / E, h = 0.01 * Y / (0.03 - ey);
  const Real eps = (0.002 * E + Y - h * ey) / (E - h);
  EXPECT_NEAR(r.yieldStrain, eps, 1e-9);
  EXPECT_NEAR(r.yieldStress / (E * (eps - 0.002)), 1, 1e-7);
  EXPECT_NEAR(r.peakStress / (1.01 * Y), 1, 1e-6);
  EXPECT_NEAR(r.peakStrain, 0.03, 1e-5);
  // 0.9 x peak after the peak: 10 % of the way down the drop; 0.1 x: 90 %.
  ASSERT_TRUE(r.hasPlateauEnd);
  EXPECT_NEAR(r.plateauStrain, 0.03 + 0.1 * 0.005, 1e-6);
  ASSERT_TRUE(r.failed);
  EXPECT_NEAR(r.failureStrain, 0.03 + 0.9 * 0.005, 1e-6);
}

TEST(TensionTest, BrittleCurveHasNoYieldBeforeItsPeak) {
  // Linear to the peak, then a sudden drop: the offset line is only met in
  // the drop, after the peak.
  std::vector<TensionSample> rec;
  for (int k = 0; k <= 100; ++k) rec.push_back({.strain = 1e-5 * k, .stress = 60e9 * 1e-5 * k});
  rec.push_back({.strain = 1.01e-3, .stress = 0});
  const TensionResult r = analyseTension(rec);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(r.failed);
  EXPECT_NEAR(r.peakStrain, 1e-3, 1e-12);
  // The offset line lies below the whole curve: no yield point at all.
  EXPECT_FALSE(r.hasYield);
  EXPECT_FALSE(std::isfinite(r.yieldStress));
}

}  // namespace
}  // namespace debond
