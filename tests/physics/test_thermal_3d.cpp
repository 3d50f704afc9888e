// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The thermal stage of the sphere world (world/thermal.h, docs/models.md
// "Thermal stage") against closed forms: a bonded pair of two spheres of
// different alpha heated with free ends relaxes to zero bond force with its
// centres dRi + dRj further apart; held at fixed centres its bond carries
// kn (dRi + dRj) (each bond model; the increment counted once); the radial
// pressure measure on a ring of bonds of known force; and the Lame check: a
// fibre in a coaxial matrix cylinder, both simple cubic lattices of contact
// bonds (E = kn / (2R), nu = 0 exactly, isotropic with ks = kn), cooled with
// free ends, whose interface pressure at mid-length is the generalised
// plane-strain solution.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "laws/contact_bond3.h"
#include "laws/parallel_bond3.h"
#include "laws/softening_bond3.h"
#include "world/thermal.h"
#include "world/world3.h"

namespace debond {
namespace {

constexpr Real kRho = 2500;
constexpr std::uint8_t kFixAll3 = kFixVx | kFixVy | kFixVz | kFixWx | kFixWy | kFixWz;

template <class M>
BondStore<M, BondState3>& bondsOf(World3& w) {
  return std::get<BondStore<M, BondState3>>(w.bonds);
}

LinearContactParams linearLaw(Real kn) {
  LinearContactParams law;
  law.normalStiffness = kn;
  law.friction = 0.5;
  return law;
}

// Unbreakable parameters of each model, stiffness about 1e6 N/m for R = 1 um.
template <class M>
typename M::Params strongParams();
template <>
ContactBond3::Params strongParams<ContactBond3>() {
  ContactBond3::Params p;
  p.normalStiffness = 1e6;
  p.stiffnessRatio = 2;
  p.tensileStrength = 1e12;
  p.shearStrength = 1e12;
  return p;
}
template <>
ParallelBond3::Params strongParams<ParallelBond3>() {
  ParallelBond3::Params p;
  p.modulus = 1e6 * 2e-6 / (kPi * 1e-12);  // kn_b A = 1e6 N/m for Rb = 1 um
  p.stiffnessRatio = 2;
  p.tensileStrength = 1e15;
  p.shearStrength = 1e15;
  p.radiusMultiplier = 1;
  p.momentFactor = 1;
  return p;
}
template <>
SofteningBond3::Params strongParams<SofteningBond3>() {
  SofteningBond3::Params p;
  p.normalStiffness = 1e6;
  p.stiffnessRatio = 2;
  p.tensileStrength = 1e15;
  p.shearStrength = 1e15;
  p.maxPlasticDisp = 1;
  return p;
}

constexpr Real kR1 = 1e-6, kR2 = 1.5e-6;
constexpr Real kAlpha1 = 5e-6, kAlpha2 = 60e-6;  // glass, epoxy (1/K)
constexpr Real kHeat = 80;                       // K

/// Two spheres along x, touching, of groups 0 and 1, joined by one bond of M.
template <class M>
World3 bondedPair() {
  World3 w;
  w.group("a");
  w.group("b");
  w.setContactLawAll(linearLaw(1e6));
  w.particles.add({0, 0, 0}, kR1, kRho, 1, 0);
  w.particles.add({kR1 + kR2, 0, 0}, kR2, kRho, 1, 1);
  w.addBond<M>(0, 1, strongParams<M>(), w.bondKind("pair"));
  w.settings.localDamping = 0.7;
  return w;
}

template <class M>
class ThermalPair : public ::testing::Test {};
using BondModels3ForThermal = ::testing::Types<ContactBond3, ParallelBond3, SofteningBond3>;
TYPED_TEST_SUITE(ThermalPair, BondModels3ForThermal);

TYPED_TEST(ThermalPair, HeldAtFixedCentresCarriesKnTimesTheRadiusChanges) {
  using M = TypeParam;
  World3 w = bondedPair<M>();
  for (std::uint32_t p = 0; p < 2; ++p) w.particles.fixity[p] = kFixAll3;
  ASSERT_TRUE(initialize(w).empty());
  const Real kn = bondsOf<M>(w).coeffs[0].kn;
  const Real mass0 = w.particles.mass[0];
  const std::vector<Real> alpha{kAlpha1, kAlpha2};
  const ThermalStageResult r =
      runThermalStage(w, {.deltaT = kHeat, .increments = 5, .relaxSteps = 200}, alpha);
  ASSERT_EQ(r.status & kStepFailure, 0u);
  EXPECT_EQ(r.increments, 5);
  EXPECT_EQ(r.steps, 1000);
  // dR = alpha R dT, applied as five increments of dT / 5 each on the
  // current radius (a compound growth, O(alpha dT)^2 away from the linear one).
  const Real r1 = kR1 * std::pow(1 + kAlpha1 * kHeat / 5, 5);
  const Real r2 = kR2 * std::pow(1 + kAlpha2 * kHeat / 5, 5);
  EXPECT_NEAR(w.particles.radius[0], r1, 1e-12 * kR1);
  EXPECT_NEAR(w.particles.radius[1], r2, 1e-12 * kR2);
  // Heating with the centres held: the bond is compressed (Fn > 0) by exactly
  // kn (dR1 + dR2), the centres' motion adding nothing.
  const Real expected = kn * ((r1 - kR1) + (r2 - kR2));
  EXPECT_NEAR(bondsOf<M>(w).state[0].normal, expected, 1e-9 * expected);
  EXPECT_EQ(w.particles.mass[0], mass0);
  EXPECT_EQ(w.time, 0);  // the stage's time is not the loading's
}

TYPED_TEST(ThermalPair, FreePairRelaxesToZeroForceWithCentresMovedApartByTheRadiusChanges) {
  using M = TypeParam;
  World3 w = bondedPair<M>();
  ASSERT_TRUE(initialize(w).empty());
  const std::vector<Real> alpha{kAlpha1, kAlpha2};
  const ThermalStageResult r =
      runThermalStage(w, {.deltaT = kHeat, .increments = 4, .relaxSteps = 20000}, alpha);
  ASSERT_EQ(r.status & kStepFailure, 0u);
  const Real grown = (w.particles.radius[0] - kR1) + (w.particles.radius[1] - kR2);
  const Real kn = bondsOf<M>(w).coeffs[0].kn;
  const Real distance = length(w.particles.pos[1] - w.particles.pos[0]);
  // Free ends: nothing holds the pair, so the force relaxes to zero and the
  // centres end dR1 + dR2 further apart (the spheres just touch again).
  EXPECT_NEAR(distance - (kR1 + kR2), grown, 1e-9 * grown);
  EXPECT_NEAR(bondsOf<M>(w).state[0].normal, 0, 1e-9 * kn * grown);
  // The centre of mass stays where it was (only internal forces acted).
  const Real m1 = w.particles.mass[0], m2 = w.particles.mass[1];
  const Real com = (m1 * w.particles.pos[0].x + m2 * w.particles.pos[1].x) / (m1 + m2);
  EXPECT_NEAR(com, m2 * (kR1 + kR2) / (m1 + m2), 1e-12 * kR1);
}

TEST(ThermalStage, BrokenBondsAndGroupsWithoutAlphaAreLeftAlone) {
  World3 w = bondedPair<ContactBond3>();
  ASSERT_TRUE(initialize(w).empty());
  bondsOf<ContactBond3>(w).state[0].status = BondStatus::Broken;
  const std::vector<Real> alpha{kAlpha1};  // group 1 has none given: alpha 0
  EXPECT_NEAR(applyThermalIncrement(w, alpha, 10), kAlpha1 * 10, 1e-18);
  EXPECT_EQ(bondsOf<ContactBond3>(w).state[0].normal, 0);
  EXPECT_EQ(w.particles.radius[1], kR2);
  EXPECT_NEAR(w.particles.radius[0], kR1 * (1 + 10 * kAlpha1), 1e-15 * kR1);
}

TEST(ThermalStage, WallsAndPrescribedVelocitiesRestAndAreRestored) {
  World3 w = bondedPair<ContactBond3>();
  w.particles.fixity[0] = kFixVx;
  w.particles.fixedVel[0] = {0.01, 0, 0};
  ASSERT_TRUE(initialize(w).empty());
  const Real x0 = w.particles.pos[0].x;
  const std::vector<Real> alpha{kAlpha1, kAlpha2};
  ASSERT_EQ(
      runThermalStage(w, {.deltaT = kHeat, .increments = 2, .relaxSteps = 500}, alpha).status &
          kStepFailure,
      0u);
  EXPECT_EQ(w.particles.pos[0].x, x0);  // held at rest in x during the stage
  EXPECT_EQ(w.particles.fixedVel[w.particles.indexOf(0)].x, 0.01);
}

TEST(ThermalStage, KineticRatioEndsEachRelaxationEarlyOnAHundredStepMark) {
  World3 w = bondedPair<ContactBond3>();
  ASSERT_TRUE(initialize(w).empty());
  const std::vector<Real> alpha{kAlpha1, kAlpha2};
  const ThermalStageResult r = runThermalStage(
      w, {.deltaT = kHeat, .increments = 3, .relaxSteps = 20000, .kineticRatio = 1e-3}, alpha);
  ASSERT_EQ(r.status & kStepFailure, 0u);
  EXPECT_EQ(r.increments, 3);
  EXPECT_LT(r.steps, 3 * 20000);
  EXPECT_EQ(r.steps % 100, 0);
  // Ended where the kinetic energy had fallen below 1e-3 x the strain energy.
  EXPECT_LE(r.kinetic, 1e-3 * r.strain);
}

// ---------------------------------------------------------------------------
// The radial pressure measure on a ring of bonds of known force.

TEST(RadialInterfacePressure, RingOfBondsOfKnownForceGivesNForceOverTwoPiAL) {
  // One inner sphere on the x axis at each of 3 stations, 6 outer spheres
  // around each at distance d in the y-z plane, each pair bonded; every bond
  // compressed by F (set in its state). Each bond pushes its inner sphere
  // towards the axis by F: p = 18 F / (2 pi a L) with a = the contact
  // points' radius and L the axial range.
  constexpr Real r = 1e-6, d = 2e-6, f = 3e-3;
  World3 w;
  w.group("fibre");
  w.group("matrix");
  w.group("other");
  w.setContactLawAll(linearLaw(1e6));
  const BondKindId kind = w.bondKind("interface");
  for (int s = 0; s < 3; ++s) {
    const Real x = 2 * r * s;
    const std::uint32_t c = w.particles.add({x, 0, 0}, r, kRho, 1, 0);
    for (int k = 0; k < 6; ++k) {
      const Real t = kPi / 3 * k;
      const std::uint32_t o = w.particles.add({x, d * std::cos(t), d * std::sin(t)}, r, kRho, 1, 1);
      w.addBond<ContactBond3>(c, o, strongParams<ContactBond3>(), kind);
    }
    // A bond to a third group: not counted.
    const std::uint32_t o = w.particles.add({x, 0, -d}, r, kRho, 1, 2);
    w.addBond<ContactBond3>(c, o, strongParams<ContactBond3>(), kind);
  }
  ASSERT_TRUE(initialize(w).empty());
  for (BondState3& s : bondsOf<ContactBond3>(w).state) s.normal = f;
  const Real lo = -r, hi = 5 * r;
  const RadialPressure p = radialInterfacePressure(w, 0, 1, {0, 0, 0}, {2, 0, 0}, lo, hi);
  EXPECT_EQ(p.bonds, 18u);
  EXPECT_EQ(p.contacts, 0u);
  const Real a = r;  // contact point: r from the inner centre (touching spheres, d = 2r)
  EXPECT_NEAR(p.meanContactRadius, a, 1e-15);
  EXPECT_NEAR(p.radialForce, 18 * f, 1e-12 * f);
  EXPECT_NEAR(p.pressure, 18 * f / (2 * kPi * a * (hi - lo)), 1e-9 * p.pressure);
  // Given a radius: the same force over that radius's area; a narrower axial
  // range counts one station; the groups swapped see tension as negative.
  EXPECT_NEAR(radialInterfacePressure(w, 0, 1, {}, {1, 0, 0}, lo, hi, 2 * a).pressure,
              0.5 * p.pressure, 1e-9 * p.pressure);
  EXPECT_EQ(radialInterfacePressure(w, 0, 1, {}, {1, 0, 0}, -r, r).bonds, 6u);
  EXPECT_NEAR(radialInterfacePressure(w, 1, 0, {}, {1, 0, 0}, lo, hi).radialForce, -18 * f,
              1e-12 * f);
}

// ---------------------------------------------------------------------------
// The Lame check.

/// The fibre-in-matrix cylinder of the Lame check, cooled: a simple cubic
/// lattice of spacing 2R along x (the axis), y and z; the spheres whose
/// centre is within kB cells of the axis, those within kA cells the fibre.
/// Contact bonds between neighbours: Kn = Ks = kf in the fibre, km in the
/// matrix, and at the interface the two half-springs in series,
/// 2 kf km / (kf + km). Each material is then isotropic with E = kn / (2R)
/// and nu = 0 (the lattice's C11 = kn / 2R, C12 = 0, C44 = ks / 4R =
/// (C11 - C12) / 2 for ks = kn), and an increment dR = alpha R dT of both
/// radii lengthens a bond's rest length by the free thermal strain. With
/// nu_f = nu_m = 0 the generalised plane-strain pressure is the plane-strain
/// one (the e0 term has the factor nu_m - nu_f):
///   p = (alpha_m - alpha_f) (-dT) / [1 / E_f + (b^2 + a^2) / (E_m (b^2 - a^2))]
/// with a and b the radii of the lattice's cross-sections (area-equivalent:
/// each sphere stands for a 2R x 2R cell). The matrix spheres' density is
/// scaled by km / kf so that both materials have one wave speed (a static
/// result does not depend on the masses; the relaxation is faster).
struct LameCase {
  int a = 4, b = 10, length = 32;  // fibre and outer radius in cells; length in cells
  bool heldEnds = false;           // end slices held along x: plane strain throughout
  std::int64_t steps = 3000;
};
struct LameResult {
  Real p = 0, pMean = 0, meanRadius = 0, pEnd = 0, expected = 0, a = 0, b = 0;
  std::size_t spheres = 0;
  double seconds = 0;
};

LameResult coolFibreInMatrix(const LameCase& c) {
  constexpr Real R = 1e-6;
  constexpr Real kf = 1e6, km = 2e5;  // N/m: E_f / E_m = 5
  constexpr Real alphaF = 5e-6, alphaM = 60e-6, dT = -100;
  const int kA = c.a, kB = c.b, kLength = c.length;
  World3 w;
  w.group("fibre");
  w.group("matrix");
  w.setContactLawAll(linearLaw(kf));
  std::vector<int> slot(std::size_t(kLength) * (2 * kB + 1) * (2 * kB + 1), -1);
  auto at = [&](int x, int y, int z) -> int& {
    return slot[(std::size_t(x) * (2 * kB + 1) + std::size_t(y + kB)) * (2 * kB + 1) +
                std::size_t(z + kB)];
  };
  int fibreCells = 0, allCells = 0;
  for (int x = 0; x < kLength; ++x)
    for (int y = -kB; y <= kB; ++y)
      for (int z = -kB; z <= kB; ++z) {
        const int r2 = y * y + z * z;
        if (r2 > kB * kB) continue;
        const bool fibre = r2 <= kA * kA;
        if (x == 0) {
          ++allCells;
          fibreCells += fibre;
        }
        at(x, y, z) = int(w.particles.add({2 * R * x, 2 * R * y, 2 * R * z}, R,
                                          fibre ? kRho : kRho * km / kf, 1, fibre ? 0 : 1));
        if (c.heldEnds && (x == 0 || x == kLength - 1))
          w.particles.fixity[std::size_t(at(x, y, z))] = kFixVx;
      }
  auto params = [](Real k) {
    ContactBond3::Params p;
    p.normalStiffness = k;
    p.shearStiffness = k;
    p.tensileStrength = 1e12;
    p.shearStrength = 1e12;
    return p;
  };
  const BondKindId kind = w.bondKind("bond");
  const Real kInterface = 2 * kf * km / (kf + km);
  for (int x = 0; x < kLength; ++x)
    for (int y = -kB; y <= kB; ++y)
      for (int z = -kB; z <= kB; ++z) {
        const int p = at(x, y, z);
        if (p < 0) continue;
        auto join = [&](int q) {
          if (q < 0) return;
          const int gp = w.particles.group[std::size_t(p)], gq = w.particles.group[std::size_t(q)];
          const Real k = gp != gq ? kInterface : gp == 0 ? kf : km;
          w.addBond<ContactBond3>(std::uint32_t(p), std::uint32_t(q), params(k), kind);
        };
        if (x + 1 < kLength) join(at(x + 1, y, z));
        if (y + 1 <= kB) join(at(x, y + 1, z));
        if (z + 1 <= kB) join(at(x, y, z + 1));
      }
  w.settings.localDamping = 0.7;
  LameResult out;
  EXPECT_TRUE(initialize(w).empty());
  const auto start = std::chrono::steady_clock::now();
  const std::vector<Real> alpha{alphaF, alphaM};
  const ThermalStageResult r =
      runThermalStage(w, {.deltaT = dT, .increments = 2, .relaxSteps = c.steps / 2}, alpha);
  EXPECT_EQ(r.status & kStepFailure, 0u);
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.spheres = w.particles.size();
  const Real cell = 2 * R;
  out.a = cell * std::sqrt(fibreCells / kPi);
  out.b = cell * std::sqrt(allCells / kPi);
  const Real a = out.a, b = out.b;
  const Real ef = kf / (2 * R), em = km / (2 * R);
  out.expected = (alphaM - alphaF) * (-dT) / (1 / ef + (b * b + a * a) / (em * (b * b - a * a)));
  // Mid-length: the 5 slices of cells about the middle.
  const int mid = kLength / 2;
  const Real lo = cell * (mid - 2) - R, hi = cell * (mid + 2) + R;
  out.p = radialInterfacePressure(w, 0, 1, {0, 0, 0}, {1, 0, 0}, lo, hi, a).pressure;
  const RadialPressure pMean = radialInterfacePressure(w, 0, 1, {0, 0, 0}, {1, 0, 0}, lo, hi);
  out.pMean = pMean.pressure;
  out.meanRadius = pMean.meanContactRadius;
  out.pEnd = radialInterfacePressure(w, 0, 1, {0, 0, 0}, {1, 0, 0}, -R, R, a).pressure;
  std::printf(
      "[ thermal lame ] %s, %zu spheres, a = %.3f um, b = %.3f um, L = %.0f um: p = %.5e Pa "
      "(a area-equivalent), %.5e Pa (a = mean contact radius %.3f um), closed form %.5e Pa: "
      "%+.2f %%; end slice %.4e Pa; %lld steps, %.1f s\n",
      c.heldEnds ? "ends held axially" : "free ends", out.spheres, a * 1e6, b * 1e6,
      kLength * cell * 1e6, out.p, out.pMean, out.meanRadius * 1e6, out.expected,
      100 * (out.p / out.expected - 1), out.pEnd, static_cast<long long>(r.steps), out.seconds);
  return out;
}

TEST(ThermalLame, FibreInMatrixHeldAxiallyGivesThePlaneStrainPressure) {
  // Ends held along x (free in y, z): every cross-section is in plane strain,
  // so a short cylinder suffices. (Measured: -6.8 %, the same after 3000 and
  // 12000 steps: the error of a fibre 4 cells in radius, its interface a
  // staircase.)
  const LameResult r = coolFibreInMatrix({.a = 4, .b = 10, .length = 6, .heldEnds = true});
  EXPECT_NEAR(r.p, r.expected, 0.10 * r.expected);
  // The same in the end slice: plane strain throughout.
  EXPECT_NEAR(r.pEnd, r.p, 1e-3 * r.p);
}

TEST(ThermalLame, FibreInMatrixWithFreeEndsGivesTheGeneralisedPlaneStrainPressureAtMidLength) {
  // Free ends: the generalised plane-strain state at mid-length (length 3.2 b),
  // and the pressure falling towards the free ends.
  const LameResult r = coolFibreInMatrix({.a = 4, .b = 10, .length = 32, .heldEnds = false});
  EXPECT_NEAR(r.p, r.expected, 0.10 * r.expected);
  EXPECT_LT(r.pEnd, r.p);
}

}  // namespace
}  // namespace debond
