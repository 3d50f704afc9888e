// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The mass of a packed assembly: a material's `density` is its discs', so an
// assembly of porosity n weighs density (1 - n) per unit volume, and
// `bulk_density` sets the discs' density so that the assembly has it. Checked
// by the one measurement that sees mass and stiffness together: the speed of
// a longitudinal wave along a thin bonded bar, which in the long-wave limit
// of a thin bar with free sides (plane stress) is the bar speed
//   c = sqrt(E / rho_bulk),
// E the bar's static Young's modulus (measured here by a small tension test
// of the same bar) and rho_bulk its bulk density. A velocity step at one end
// launches the wave; its speed is the distance between two stations over the
// time between the passages of the half-step there (which cancels the
// start-up; the dispersion of the lattice and the lateral inertia of the bar
// shift the half-step point by about 1 um over 400 um here).
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "calibrate/tension.h"
#include "setup/build_world.h"

namespace debond {
namespace {

constexpr Real kR = 1e-6;     // lattice disc radius (m)
constexpr Real kBulk = 1200;  // requested bulk density (kg/m^3)

const bool kOneThread = [] {
  omp_set_num_threads(1);
  return true;
}();

/// A hexagonal lattice strip of `rows` rows and `columns` discs per row,
/// every touching pair contact-bonded (springs kn and kn / 2), no damping.
ScenarioDef latticeBar(int rows, int columns, const MaterialDef& material) {
  ScenarioDef s;
  s.name = "bar";
  s.type = "tension";
  s.localDamping = 0;
  s.materials.push_back(material);
  s.groups.push_back({"bar", material.name, std::nullopt});
  s.specimen.kind = SpecimenDef::Kind::Hexagonal;
  s.specimen.radius = kR;
  s.specimen.region.shape = RegionDef::Shape::Rectangle;
  s.specimen.region.min = {0, 0};
  s.specimen.region.max = {2 * kR * columns + kR, 2 * kR + (rows - 1) * std::sqrt(3.0) * kR};
  s.bondGapTolerance = 1e-3 * kR;
  BondDef b;
  b.groupA = b.groupB = "bar";
  b.kind = "bar";
  b.model = "contact_bond";
  ContactBond::Params q;
  q.normalStiffness = material.contactStiffness;
  q.shearStiffness = 0.5 * material.contactStiffness;
  q.tensileStrength = q.shearStrength = 1e12;  // never breaks
  b.params = q;
  s.bonds.push_back(b);
  s.stop.displacement = 1;
  return s;
}

MaterialDef barMaterial(bool bulk) {
  MaterialDef m;
  m.name = "bar";
  if (bulk)
    m.bulkDensity = kBulk;
  else
    m.density = kBulk;
  m.contactStiffness = 1e9;
  m.stiffnessRatio = 2;
  return m;
}

/// Grips (vx fixed) of `grip` at each end: pulled apart at +-v, or (v = 0
/// on the right) the left end alone driven at v.
void addGrips(ScenarioDef& s, Real grip, Real vLeft, bool right, Real vRight) {
  for (int side = 0; side < (right ? 2 : 1); ++side) {
    BoundaryDef g;
    g.name = side ? "right" : "left";
    RegionDef box;
    box.shape = RegionDef::Shape::Rectangle;
    const Real xMax = s.specimen.region.max.x;
    box.min = {side ? xMax - grip : -kR, -kR};
    box.max = {side ? xMax + kR : grip, s.specimen.region.max.y + kR};
    g.select.region = box;
    g.fixVx = true;
    g.velocity = {side ? vRight : vLeft, 0};
    s.boundaries.push_back(g);
  }
}

/// Static Young's modulus of the bar: a small symmetric pull, damped.
Real staticModulus(ScenarioDef s) {
  s.localDamping = 0.7;
  addGrips(s, 5.5 * kR, -0.05, true, 0.05);
  TensionOptions opt;
  opt.targetStrain = 1e-3;
  opt.rampStrain = 5e-4;
  opt.samples = 100;
  opt.stopAtFailure = false;
  const TensionResult r = runTension(s, opt);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.errors.front());
  EXPECT_GT(r.linearity, 0.999);
  return r.modulus;
}

struct Wave {
  Real speed = 0;        ///< (unit: m/s)
  Real bulkDensity = 0;  ///< total mass / (region area t) (unit: kg/m^3)
};

/// Velocity step v0 at the left end of the undamped bar; the time at which
/// the mean vx of the discs within 2 R of a station first reaches v0 / 2,
/// interpolated between steps, at stations 1/4 and 3/4 along.
Wave stepWave(ScenarioDef s) {
  const Real v0 = 0.01;
  addGrips(s, 1.5 * kR, v0, false, 0);
  BuildResult built = buildWorld(s);
  EXPECT_TRUE(built.errors.empty()) << built.errors.front();
  World& w = built.world;
  EXPECT_TRUE(initialize(w).empty());
  const ParticleStore& P = w.particles;
  const Real length = s.specimen.region.max.x;
  const Real height = s.specimen.region.max.y;
  Wave out;
  Real mass = 0;
  for (Real m : P.mass) mass += m;
  out.bulkDensity = mass / (length * height * w.settings.thickness);
  const Real station[2] = {0.25 * length, 0.75 * length};
  std::vector<std::uint32_t> at[2];
  for (std::uint32_t p = 0; p < P.size(); ++p)
    for (int k = 0; k < 2; ++k)
      if (std::abs(P.pos[p].x - station[k]) < 2 * kR) at[k].push_back(P.tag[p]);
  auto meanVx = [&](int k) {
    Real sum = 0;
    for (std::uint32_t tag : at[k]) sum += P.vel[P.tagToIndex[tag]].x;
    return sum / Real(at[k].size());
  };
  Real passed[2] = {-1, -1};
  Real before[2] = {0, 0};
  for (std::int64_t step = 1; passed[1] < 0 && step < 200000; ++step) {
    const std::uint32_t status = run(w, 1);
    EXPECT_EQ(status & (kStepNaN | kStepEnergyBlowUp), 0u) << describeStatus(w, status);
    for (int k = 0; k < 2; ++k) {
      const Real now = meanVx(k);
      if (passed[k] < 0 && now >= 0.5 * v0) {
        const Real frac = (0.5 * v0 - before[k]) / (now - before[k]);
        passed[k] = (Real(step) - 1 + frac) * w.dt;
      }
      before[k] = now;
    }
  }
  EXPECT_GT(passed[1], passed[0]);
  out.speed = (station[1] - station[0]) / (passed[1] - passed[0]);
  return out;
}

TEST(WaveSpeed, BarWaveTravelsAtSqrtOfModulusOverTheGivenBulkDensity) {
  // 6 rows of 400 discs: 800 x 10.7 um. The hexagonal lattice fills
  // pi / (2 sqrt(3)) = 0.907 of the plane (less at the free sides), so discs
  // of the given density would make the bar 5-10 % lighter and its wave
  // 3-5 % faster; bulk_density makes the assembly itself weigh 1200 kg/m^3.
  const ScenarioDef bar = latticeBar(6, 400, barMaterial(true));
  const Real modulus = staticModulus(bar);
  const Wave wave = stepWave(bar);
  const Real expected = std::sqrt(modulus / kBulk);
  std::printf(
      "E %.5g GPa, bulk density %.6g kg/m^3, wave %.5g m/s, sqrt(E / rho_bulk) %.5g m/s "
      "(%+.2f %%)\n",
      modulus * 1e-9, wave.bulkDensity, wave.speed, expected, 100 * (wave.speed / expected - 1));
  EXPECT_NEAR(wave.bulkDensity / kBulk, 1, 1e-12);
  EXPECT_NEAR(wave.speed / expected, 1, 0.03);
}

TEST(WaveSpeed, DiscDensityMakesTheBarLighterByItsPorosityAndTheWaveFaster) {
  // `density` is the discs': the bar's bulk density is density x solid
  // fraction, as reported per group, and the wave follows that one.
  const ScenarioDef bar = latticeBar(6, 400, barMaterial(false));
  const BuildResult built = buildWorld(bar);
  ASSERT_TRUE(built.errors.empty()) << built.errors.front();
  ASSERT_EQ(built.groups.size(), 1u);
  const GroupDensity& g = built.groups[0];
  EXPECT_FALSE(g.fromBulk);
  EXPECT_EQ(g.discDensity, kBulk);
  // Below the infinite lattice's pi / (2 sqrt(3)) (the free sides are looser).
  EXPECT_LT(g.solidFraction, kPi / (2 * std::sqrt(3.0)));
  EXPECT_GT(g.solidFraction, 0.8);
  const Real modulus = staticModulus(bar);
  const Wave wave = stepWave(bar);
  std::printf(
      "solid fraction %.4f, bulk density %.6g kg/m^3, wave %.5g m/s: %+.2f %% against "
      "sqrt(E / rho_bulk), %+.2f %% against sqrt(E / density)\n",
      g.solidFraction, g.bulkDensity, wave.speed,
      100 * (wave.speed / std::sqrt(modulus / g.bulkDensity) - 1),
      100 * (wave.speed / std::sqrt(modulus / kBulk) - 1));
  EXPECT_NEAR(wave.bulkDensity / g.bulkDensity, 1, 1e-12);
  EXPECT_NEAR(wave.speed / std::sqrt(modulus / g.bulkDensity), 1, 0.03);
  EXPECT_GT(wave.speed / std::sqrt(modulus / kBulk), 1.03);
}

TEST(WaveSpeed, BulkDensityOfARandomPackingIsTheRequestedOne) {
  // A random packing of porosity about 0.16: the discs' density is
  // bulk_density / (1 - porosity); mass over region area gives it back.
  ScenarioDef s;
  s.name = "block";
  MaterialDef m;
  m.name = "block";
  m.bulkDensity = kBulk;
  m.contactModulus = 1e9;
  s.materials.push_back(m);
  s.groups.push_back({"block", "block", std::nullopt});
  s.specimen.kind = SpecimenDef::Kind::Random;
  s.specimen.region.shape = RegionDef::Shape::Rectangle;
  s.specimen.region.min = {0, 0};
  s.specimen.region.max = {40e-6, 30e-6};
  s.stop.steps = 1;
  const BuildResult built = buildWorld(s);
  ASSERT_TRUE(built.errors.empty()) << built.errors.front();
  Real mass = 0;
  for (Real x : built.world.particles.mass) mass += x;
  const Real bulk = mass / (40e-6 * 30e-6 * built.world.settings.thickness);
  EXPECT_NEAR(bulk / kBulk, 1, 1e-12);
  ASSERT_EQ(built.groups.size(), 1u);
  EXPECT_NEAR(built.groups[0].solidFraction, 1 - built.packing.porosity, 1e-12);
  EXPECT_NEAR(built.groups[0].discDensity / (kBulk / (1 - built.packing.porosity)), 1, 1e-12);
}

}  // namespace
}  // namespace debond
