// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Bonded assemblies through the whole engine (docs/models.md sections 2 and 4),
// each against a closed form written out here: a parallel-bonded cantilever
// against Euler-Bernoulli (plus the bonds' shear springs), an axial bar
// against springs in series, the brittle breakage of parallel and contact
// bonds at their strengths (tension, bending, shear), the fall-back of a
// broken pair to the linear contact (no tension, K^n U^n in compression,
// Coulomb-capped shear), the energy balance of a softening block pulled
// apart with G A dissipated per broken bond, and the elastic compression of
// a softening bond. Loads are applied forces (ParticleStore::appliedForce)
// or prescribed velocities (fixity).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <span>
#include <string>
#include <vector>

#include "scenes/scenes.h"
#include "world/install.h"
#include "world/world.h"

namespace debond {
namespace {

constexpr Real kR = 1e-5;    // disc radius (m)
constexpr Real kRho = 2500;  // density (kg/m^3)
constexpr Real kT = 1;       // thickness (m), the engine's default
constexpr std::uint8_t kFixAll = kFixVx | kFixVy | kFixSpin;

template <class M>
BondStore<M>& bondsOf(World& w) {
  return std::get<BondStore<M>>(w.bonds);
}

LinearContactParams linearLaw(Real kn, Real mu = 0.5, Real kratio = 1) {
  LinearContactParams law;
  law.normalStiffness = kn;
  law.stiffnessRatio = kratio;
  law.friction = mu;
  return law;
}

/// A row of `n` equal touching discs along x, the first at the origin.
World discRow(std::size_t n, const LinearContactParams& law) {
  World w;
  w.group("disc");
  w.setContactLawAll(law);
  for (std::size_t k = 0; k < n; ++k) w.particles.add({2 * kR * Real(k), 0}, kR, kRho, kT, 0);
  return w;
}

/// Bond every touching pair with `params`; returns the number of bonds made.
std::size_t bondTouching(World& w, const BondParams& params) {
  const BondRule rule{BondRule::kAnyGroup, BondRule::kAnyGroup, "bonded", params};
  return installBonds(w, std::span(&rule, 1), 1e-3 * kR).created;
}

/// Fix all three velocity components of disc p at the given values.
void prescribe(World& w, std::uint32_t p, Vec2 v = {}, Spin spin = 0) {
  w.particles.fixity[p] = kFixAll;
  w.particles.fixedVel[p] = v;
  w.particles.fixedSpin[p] = spin;
}

Real separation(const World& w) { return length(w.particles.pos[1] - w.particles.pos[0]); }
Vec2 normal01(const World& w) {
  const Vec2 d = w.particles.pos[1] - w.particles.pos[0];
  return (1 / length(d)) * d;
}

/// Cycle with damping until `probe` settles to a relative 1e-7 per chunk.
void relaxToStatic(World& w, const auto& probe, int chunk = 5000, int maxChunks = 400) {
  Real prev = probe(w);
  for (int k = 0; k < maxChunks; ++k) {
    const std::uint32_t s = run(w, chunk);
    ASSERT_EQ(s & (kStepNaN | kStepEnergyBlowUp), 0u) << describeStatus(w, s);
    const Real now = probe(w);
    if (k > 2 && std::abs(now - prev) <= 1e-7 * std::abs(now)) return;
    prev = now;
  }
  FAIL() << "no static equilibrium after " << chunk * maxChunks << " steps";
}

ParallelBond::Params glassBond(Real sigmaC = 1e12, Real tauC = 1e12) {
  ParallelBond::Params pb;
  pb.modulus = 60e9;  // kn_b = Eb / (2R)
  pb.stiffnessRatio = 2;
  pb.tensileStrength = sigmaC;
  pb.shearStrength = tauC;
  return pb;
}
constexpr Real kKnb = 60e9 / (2 * kR);                      // kn_b of glassBond (Pa/m)
constexpr Real kKsb = kKnb / 2;                             // ks_b of glassBond (Pa/m)
constexpr Real kArea = 2 * kR * kT;                         // A = 2 Rb t, Rb = R
constexpr Real kInertia = (2.0 / 3.0) * kR * kR * kR * kT;  // J = (2/3) Rb^3 t

// ---------------------------------------------------------------------------
// Applied loads (PFC's applied force and moment), the loading device below.

TEST(AppliedLoad, AcceleratesAFreeDiscByNewtonAndBooksItsWork) {
  World w = discRow(1, linearLaw(1e6));
  const Real force = 1e-3, moment = 1e-9;
  w.particles.appliedForce[0] = {force, -2 * force};
  w.particles.appliedMoment[0] = moment;
  w.settings.fixedTimeStep = 1e-6;
  ASSERT_TRUE(initialize(w).empty());
  const int n = 2000;
  run(w, n);
  const Real t = n * 1e-6, m = w.particles.mass[0], inertia = 0.5 * m * kR * kR;
  EXPECT_NEAR(w.particles.vel[0].x / (force / m * t), 1, 1e-9);
  EXPECT_NEAR(w.particles.vel[0].y / (-2 * force / m * t), 1, 1e-9);
  EXPECT_NEAR(w.particles.spin[0] / (moment / inertia * t), 1, 1e-9);
  // Leapfrog position after n steps from rest: a dt^2 n (n + 1) / 2 = a t^2 / 2 (1 + 1/n).
  EXPECT_NEAR(w.particles.pos[0].x / (0.5 * force / m * t * t), 1, 1.5 / n);
  // Work of the applied load = kinetic energy it produced.
  const Real kinetic = 0.5 * m * (5 * force * force / (m * m)) * t * t +
                       0.5 * inertia * (moment * t / inertia) * (moment * t / inertia);
  EXPECT_NEAR(w.energy.bodyWork / kinetic, 1, 1e-9);
  EXPECT_LT(std::abs(w.energy.imbalance()), 2.0 / n * w.energy.bodyWork);
}

// ---------------------------------------------------------------------------
// Elastic parallel-bonded assemblies.

TEST(ParallelBondBeam, CantileverDeflectsAsEulerBernoulliPlusShear) {
  // Discs 0..n along x, disc 0 clamped, transverse load P on disc n. Each
  // bond is a hinge at the contact point with moment stiffness kn_b J: a
  // segment of length 2R turns by M / (kn_b J), so EI = kn_b J 2R. The
  // bonds' shear springs add P / (ks_b A) per segment. The linear contacts
  // only touch (no overlap): their springs (1e-6 of the bond's) stay idle.
  // Hinges at the segment midpoints are the midpoint rule of the EB
  // integral: the chain is 1/(4 n^2) softer in deflection (-0.06 % for
  // n = 20) and exact in tip rotation, well inside the 2 % asked for.
  constexpr std::size_t kDiscs = 21;
  const Real n = kDiscs - 1;
  World w = discRow(kDiscs, linearLaw(1e-6 * kKnb * kArea));
  ASSERT_EQ(bondTouching(w, glassBond()), kDiscs - 1);
  prescribe(w, 0);
  const std::uint32_t tip = kDiscs - 1;
  const Real load = 0.05;  // N: tip deflection ~1e-4 of the length
  w.particles.appliedForce[tip] = {0, load};
  w.settings.localDamping = 0.7;
  ASSERT_TRUE(initialize(w).empty());
  relaxToStatic(w, [&](const World& x) { return x.particles.pos[tip].y; });

  const Real length = 2 * kR * n;  // clamped centre to loaded centre
  const Real ei = kKnb * kInertia * 2 * kR;
  const Real bending = load * length * length * length / (3 * ei);
  const Real shear = n * load / (kKsb * kArea);
  const Real deflection = w.particles.pos[tip].y;
  const Real rotation = w.particles.angle[tip];
  const Real rotationEB = load * length * length / (2 * ei);
  std::printf(
      "[ cantilever ] tip deflection %.6e m, Euler-Bernoulli + shear %.6e m (error %+.4f %%);"
      " tip rotation %.6e rad vs %.6e (error %+.4f %%)\n",
      deflection, bending + shear, 100 * (deflection / (bending + shear) - 1), rotation, rotationEB,
      100 * (rotation / rotationEB - 1));
  EXPECT_NEAR(deflection / (bending + shear), 1, 0.02);
  EXPECT_NEAR(rotation / rotationEB, 1, 0.02);
  EXPECT_LT(std::abs(w.particles.pos[tip].x - 2 * kR * n), 1e-3 * deflection) << "no axial stretch";

  // Energy: the constant load did P delta; a linear spring stores half of it.
  updateStrainEnergy(w);
  const EnergyLedger& e = w.energy;
  EXPECT_NEAR(e.bodyWork / (load * deflection), 1, 1e-6);
  EXPECT_NEAR(e.strain / (0.5 * load * deflection), 1, 0.01);
  EXPECT_LT(std::abs(e.imbalance()), 0.01 * e.bodyWork)
      << "body " << e.bodyWork << " strain " << e.strain << " damping " << e.damping << " kinetic "
      << e.kinetic << " fixity " << e.fixityWork;
}

/// Axial extension of an n-bond bar loaded at its free end by `load` (N, > 0 pulls).
Real barExtension(std::size_t discs, Real load, Real contactKn) {
  World w = discRow(discs, linearLaw(contactKn));
  EXPECT_EQ(bondTouching(w, glassBond()), discs - 1);
  prescribe(w, 0);
  const std::uint32_t end = static_cast<std::uint32_t>(discs - 1);
  w.particles.appliedForce[end] = {load, 0};
  w.settings.localDamping = 0.7;
  EXPECT_TRUE(initialize(w).empty());
  relaxToStatic(
      w, [&](const World& x) { return x.particles.pos[end].x; }, 1000);
  return w.particles.pos[end].x - 2 * kR * Real(discs - 1);
}

TEST(ParallelBondBar, AxialStiffnessIsTheBondSpringsInSeries) {
  // Tension: the linear contacts open, only the bonds carry the load:
  // k = kn_b A / (N - 1). The contact springs (Kn = Kn_b A / 2) must not count.
  constexpr std::size_t kDiscs = 11;
  const Real load = 100;  // N: strain ~1e-4
  const Real contactKn = 0.5 * kKnb * kArea;
  const Real stretch = barExtension(kDiscs, load, contactKn);
  const Real expected = load * (kDiscs - 1) / (kKnb * kArea);
  std::printf(
      "[ axial bar  ] tension: extension %.6e m, springs in series %.6e m (error %+.5f %%)\n",
      stretch, expected, 100 * (stretch / expected - 1));
  EXPECT_NEAR(stretch / expected, 1, 0.01);
}

TEST(ParallelBondBar, CompressionAddsTheContactSpringBesideEachBond) {
  // Compression closes the contacts, which act in parallel with each bond:
  // k = (kn_b A + Kn) / (N - 1).
  constexpr std::size_t kDiscs = 11;
  const Real load = -100;
  const Real contactKn = 0.5 * kKnb * kArea;
  const Real shortening = barExtension(kDiscs, load, contactKn);
  const Real expected = load * (kDiscs - 1) / (kKnb * kArea + contactKn);
  std::printf(
      "[ axial bar  ] compression: %.6e m, bond + contact in parallel %.6e m (error %+.5f %%)\n",
      shortening, expected, 100 * (shortening / expected - 1));
  EXPECT_NEAR(shortening / expected, 1, 0.01);
}

// ---------------------------------------------------------------------------
// Brittle breakage of one bond between two discs driven by prescribed motion.

/// Two touching discs joined by one bond, both fully fixed at rest.
World bondedPair(const BondParams& params, const LinearContactParams& law) {
  World w = discRow(2, law);
  EXPECT_EQ(bondTouching(w, params), 1u);
  prescribe(w, 0);
  prescribe(w, 1);
  return w;
}

/// The last intact state seen before the bond broke, with the kinematics
/// measured from the disc positions at the same instant.
struct BeforeBreak {
  BondState bond;
  Real opening = 0;   // centre distance - 2R (m)
  Real sliding = 0;   // relative transverse position y1 - y0 (m)
  Real rotation = 0;  // angle1 - angle0 (rad)
  Vec2 forceOnJ;      // total force the engine applied to disc 1 (N)
  bool broke = false;
  std::int64_t steps = 0;
};

template <class M>
BeforeBreak driveToBreak(World& w, std::int64_t maxSteps) {
  auto& B = bondsOf<M>(w);
  BeforeBreak last;
  for (std::int64_t k = 0; k < maxSteps; ++k) {
    const Real opening = separation(w) - 2 * kR;
    const Real sliding = w.particles.pos[1].y - w.particles.pos[0].y;
    const Real rotation = w.particles.angle[1] - w.particles.angle[0];
    step(w);
    if (B.state[0].status == BondStatus::Broken) {
      last.broke = true;
      last.steps = k;
      return last;
    }
    last.bond = B.state[0];
    last.opening = opening;
    last.sliding = sliding;
    last.rotation = rotation;
    last.forceOnJ = w.particles.force[1];
  }
  return last;
}

TEST(ParallelBondBreakage, BreaksInTensionWhenSigmaReachesSigmaC) {
  const Real sigmaC = 100e6;
  World w = bondedPair(glassBond(sigmaC), linearLaw(1e10));
  ASSERT_TRUE(initialize(w).empty());
  const Real openingAtBreak = sigmaC / kKnb;  // sigma = kn_b u
  const int steps = 2000;
  w.particles.fixedVel[1] = {openingAtBreak / (steps * w.dt), 0};
  const BeforeBreak b = driveToBreak<ParallelBond>(w, 2 * steps);
  ASSERT_TRUE(b.broke);
  const Real sigma = -b.bond.normal / kArea;
  std::printf(
      "[ pb tension ] sigma before break %.6e Pa vs sigma_c %.6e (error %+.4f %%), "
      "opening %.6e m vs %.6e m\n",
      sigma, sigmaC, 100 * (sigma / sigmaC - 1), b.opening, openingAtBreak);
  EXPECT_NEAR(sigma / sigmaC, 1, 0.01);
  EXPECT_NEAR(b.opening / openingAtBreak, 1, 0.01);
  // The engine hands the bond force to the disc: F_1 = -kn_b A u along x.
  EXPECT_NEAR(-b.forceOnJ.x / (kKnb * kArea * b.opening), 1, 1e-6);
  // Broken: no force at all while the discs keep separating.
  for (int k = 0; k < 50; ++k) {
    step(w);
    EXPECT_EQ(w.particles.force[1].x, 0);
    EXPECT_EQ(w.particles.force[1].y, 0);
  }
  countBonds(w);
  EXPECT_EQ(w.bondCounts.total(BondStatus::Broken), 1u);
}

TEST(ParallelBondBreakage, BreaksWhenTensionPlusMomentTermReachesSigmaC) {
  // Opposite prescribed spins bend the bond without shearing it:
  // M = kn_b J theta, and sigma = T / A + |M| Rb / J = kn_b (u + theta Rb).
  const Real sigmaC = 100e6;
  for (const Real tensionShare : {0.0, 0.4}) {
    World w = bondedPair(glassBond(sigmaC), linearLaw(1e10));
    ASSERT_TRUE(initialize(w).empty());
    const int steps = 2000;
    const Real openingRate = tensionShare * sigmaC / kKnb / (steps * w.dt);
    const Real rotationRate = (1 - tensionShare) * sigmaC / (kKnb * kR) / (steps * w.dt);
    w.particles.fixedSpin[0] = -0.5 * rotationRate;
    w.particles.fixedSpin[1] = 0.5 * rotationRate;
    w.particles.fixedVel[1] = {openingRate, 0};
    const BeforeBreak b = driveToBreak<ParallelBond>(w, 2 * steps);
    ASSERT_TRUE(b.broke) << "tension share " << tensionShare;
    const Real sigma = kKnb * (b.opening + b.rotation * kR);
    std::printf(
        "[ pb bending ] tension share %.1f: kn_b (u + theta R) before break %.6e Pa vs "
        "sigma_c (error %+.4f %%)\n",
        tensionShare, sigma, 100 * (sigma / sigmaC - 1));
    EXPECT_NEAR(sigma / sigmaC, 1, 0.01) << "tension share " << tensionShare;
    EXPECT_NEAR(std::abs(b.bond.moment) / (kKnb * kInertia * b.rotation), 1, 1e-6);
    if (tensionShare > 0) {
      EXPECT_NEAR(-b.bond.normal / (kKnb * kArea * b.opening), 1, 1e-6);
    }
    EXPECT_LT(std::abs(b.bond.shear), 1e-9 * kKnb * kArea * kR) << "pure bending: no shear";
  }
}

TEST(ParallelBondBreakage, BreaksInShearWhenTauReachesTauC) {
  const Real tauC = 50e6;
  World w = bondedPair(glassBond(1e12, tauC), linearLaw(1e10));
  ASSERT_TRUE(initialize(w).empty());
  const Real slideAtBreak = tauC / kKsb;  // tau = ks_b s
  const int steps = 2000;
  w.particles.fixedVel[1] = {0, slideAtBreak / (steps * w.dt)};  // spins stay fixed at 0
  const BeforeBreak b = driveToBreak<ParallelBond>(w, 2 * steps);
  ASSERT_TRUE(b.broke);
  const Real tau = std::abs(b.bond.shear) / kArea;
  std::printf(
      "[ pb shear   ] tau before break %.6e Pa vs tau_c %.6e (error %+.4f %%), "
      "slide %.6e m vs %.6e m\n",
      tau, tauC, 100 * (tau / tauC - 1), b.sliding, slideAtBreak);
  EXPECT_NEAR(tau / tauC, 1, 0.01);
  EXPECT_NEAR(b.sliding / slideAtBreak, 1, 0.01);
  EXPECT_NEAR(std::abs(b.forceOnJ.y) / (kKsb * kArea * b.sliding), 1, 1e-3);
}

ContactBond::Params pointBond() {
  ContactBond::Params cb;
  cb.normalStiffness = 1e10;  // N/m
  cb.stiffnessRatio = 2;      // Ks = 5e9 N/m
  cb.tensileStrength = 100;   // N
  cb.shearStrength = 80;      // N
  return cb;
}

TEST(ContactBondBreakage, HoldsTensionUpToFncAndBreaksThere) {
  const ContactBond::Params cb = pointBond();
  World w = bondedPair(cb, linearLaw(4e9));
  ASSERT_TRUE(initialize(w).empty());
  const Real openingAtBreak = cb.tensileStrength / cb.normalStiffness;
  const int steps = 2000;
  w.particles.fixedVel[1] = {openingAtBreak / (steps * w.dt), 0};
  const BeforeBreak b = driveToBreak<ContactBond>(w, 2 * steps);
  ASSERT_TRUE(b.broke);
  // The tension the engine applied to the disc just before breaking.
  const Real tension = -b.forceOnJ.x;
  std::printf("[ cb tension ] tension before break %.6f N vs F^n_c %.1f N (error %+.4f %%)\n",
              tension, cb.tensileStrength, 100 * (tension / cb.tensileStrength - 1));
  EXPECT_NEAR(tension / cb.tensileStrength, 1, 0.01);
  EXPECT_NEAR(tension / (cb.normalStiffness * b.opening), 1, 1e-6) << "linear spring in tension";
  EXPECT_NEAR(b.opening / openingAtBreak, 1, 0.01);
  step(w);
  EXPECT_EQ(w.particles.force[1].x, 0) << "a broken contact bond holds no tension";
}

TEST(ContactBondBreakage, BreaksInShearAtFsc) {
  const ContactBond::Params cb = pointBond();
  World w = bondedPair(cb, linearLaw(4e9));
  ASSERT_TRUE(initialize(w).empty());
  const Real ks = cb.normalStiffness / cb.stiffnessRatio;
  const Real slideAtBreak = cb.shearStrength / ks;
  const int steps = 2000;
  w.particles.fixedVel[1] = {0, slideAtBreak / (steps * w.dt)};
  const BeforeBreak b = driveToBreak<ContactBond>(w, 2 * steps);
  ASSERT_TRUE(b.broke);
  const Real shear = std::abs(dot(b.forceOnJ, perp({1, 0})));
  std::printf("[ cb shear   ] shear before break %.6f N vs F^s_c %.1f N (error %+.4f %%)\n", shear,
              cb.shearStrength, 100 * (shear / cb.shearStrength - 1));
  EXPECT_NEAR(shear / cb.shearStrength, 1, 0.01);
  EXPECT_NEAR(b.sliding / slideAtBreak, 1, 0.01);
}

// ---------------------------------------------------------------------------
// After breaking: the pair is an ordinary linear contact (docs/models.md section 4, 3).

/// Break the bond of a pair in tension, then check the linear contact's
/// three regimes through the engine's forces on disc 1.
template <class M>
void fallsBackToLinearContact(const BondParams& params, Real openingAtBreak) {
  const Real kn = 4e9, mu = 0.3;  // the pair's contact law, unlike any bond's stiffness
  World w = bondedPair(params, linearLaw(kn, mu));
  ASSERT_TRUE(initialize(w).empty());
  const Real speed = openingAtBreak / (1000 * w.dt);
  w.particles.fixedVel[1] = {speed, 0};
  ASSERT_TRUE(driveToBreak<M>(w, 3000).broke);

  // Tension: nothing, however far the pair opens.
  const std::int64_t rebuildsAtBreak = w.rebuildCount;
  for (int k = 0; k < 200; ++k) {
    step(w);
    ASSERT_EQ(w.particles.force[1].x, 0);
    ASSERT_EQ(w.particles.force[1].y, 0);
  }
  EXPECT_EQ(w.rebuildCount, rebuildsAtBreak) << "a break needs no neighbour rebuild";
  ASSERT_EQ(w.contacts.size(), 1u) << "the broken pair is a contact candidate again";

  // Compression: F^n = K^n U^n of the contact law.
  const Real overlapWanted = 2e-8;
  w.particles.fixedVel[1] = {-speed, 0};
  while (2 * kR - separation(w) < overlapWanted) step(w);
  w.particles.fixedVel[1] = {};
  step(w);  // forces at the held position
  const Real overlap = 2 * kR - separation(w);
  const Vec2 n = normal01(w);
  const Real normal = dot(w.particles.force[1], n);  // > 0 compressive: pushes disc 1 away
  std::printf("[ fall-back  ] %s: compression %.6f N vs K^n U^n %.6f N (error %+.2e)\n",
              std::string(M::kName).c_str(), normal, kn * overlap, normal / (kn * overlap) - 1);
  EXPECT_NEAR(normal / (kn * overlap), 1, 1e-6);
  EXPECT_NEAR(dot(w.particles.force[1], perp(n)), 0, 1e-9 * normal);
  EXPECT_EQ(w.rebuildCount, rebuildsAtBreak) << "the contact acted with no rebuild in between";

  // Shear: the tangential force grows elastically, then is capped at mu F^n.
  const Real ks = kn;  // kratio 1
  const Real slipAt = mu * kn * overlap / ks;
  w.particles.fixedVel[1] = {0, slipAt / (200 * w.dt)};
  Real sheared = 0;
  while (sheared < 5 * slipAt) {
    step(w);
    sheared += w.particles.fixedVel[1].y * w.dt;
  }
  const Vec2 n2 = normal01(w);
  const Real normal2 = dot(w.particles.force[1], n2);
  const Real shear2 = std::abs(dot(w.particles.force[1], perp(n2)));
  std::printf("[ fall-back  ] %s: sliding shear %.6f N vs mu F^n %.6f N (error %+.2e)\n",
              std::string(M::kName).c_str(), shear2, mu * normal2, shear2 / (mu * normal2) - 1);
  EXPECT_NEAR(shear2 / (mu * normal2), 1, 0.01);
  EXPECT_NEAR(normal2 / (kn * overlap), 1, 0.01);
  EXPECT_GT(w.energy.friction, 0);
}

TEST(BrokenBond, ContactBondPairFallsBackToTheLinearContact) {
  const ContactBond::Params cb = pointBond();
  fallsBackToLinearContact<ContactBond>(cb, cb.tensileStrength / cb.normalStiffness);
}

TEST(BrokenBond, SofteningBondPairFallsBackToTheLinearContact) {
  SofteningBond::Params sb;
  sb.normalStiffness = 1e10;
  sb.stiffnessRatio = 2;
  sb.tensileStrength = 100;
  sb.shearStrength = 100;
  sb.maxPlasticDisp = 5e-8;  // softens over 5x the elastic opening 1e-8 m
  fallsBackToLinearContact<SofteningBond>(sb, sb.maxPlasticDisp);
}

// ---------------------------------------------------------------------------
// Softening bonds: energy of fracture, and compression.

TEST(SofteningBondBlock, PulledApartBalancesEnergyAndDissipatesGAPerBrokenBond) {
  // A square-packed block, 3 rows x 8 columns, every touching pair joined by a
  // softening bond. The left column is held, the right one pulled along x:
  // the horizontal bonds are in pure tension, so every broken bond must have
  // dissipated G A (A = 2 Rm t), and the prescribed-velocity work must equal
  // strain + kinetic + damping + softening.
  constexpr int kRows = 3, kCols = 8;
  World w;
  w.group("matrix");
  w.setContactLawAll(linearLaw(1e10));
  for (int r = 0; r < kRows; ++r)
    for (int c = 0; c < kCols; ++c) w.particles.add({2 * kR * c, 2 * kR * r}, kR, kRho, kT, 0);
  SofteningBond::Params sb;
  sb.normalStiffness = 1e10;  // N/m
  sb.stiffnessRatio = 2;
  sb.tensileStress = 5e6;  // Pa: Fnc = sigma_c A = 100 N
  sb.shearStress = 5e6;
  sb.fractureEnergy = 0.5;  // J/m^2: Up_max = 2 G / sigma_c = 2e-7 m
  const Real area = 2 * kR * kT;
  const Real gA = sb.fractureEnergy * area;
  ASSERT_EQ(bondTouching(w, sb), std::size_t(kRows * (kCols - 1) + (kRows - 1) * kCols));
  ASSERT_TRUE(SofteningBond::softensStably(bondsOf<SofteningBond>(w).coeffs[0]));
  const Real pull = 4e-7;  // beyond the opening at which a bond's strength is spent
  std::vector<std::uint32_t> right;
  for (std::uint32_t p = 0; p < w.particles.size(); ++p) {
    const Real x = w.particles.pos[p].x;
    if (x < 0.5 * kR) prescribe(w, p);
    if (x > 2 * kR * (kCols - 1) - 0.5 * kR) {
      right.push_back(p);
      prescribe(w, p);
    }
  }
  w.settings.localDamping = 0.7;
  ASSERT_TRUE(initialize(w).empty());
  const std::int64_t steps = 200000;
  for (std::uint32_t p : right) w.particles.fixedVel[p] = {pull / (Real(steps) * w.dt), 0};
  // The balance must close all along, while the bonds are loaded and soften
  // (strain energy stored), not only at the end.
  Real worstImbalance = 0, mostStrain = 0;
  for (std::int64_t done = 0; done < steps; done += steps / 40) {
    const std::uint32_t s = run(w, steps / 40);
    ASSERT_EQ(s & (kStepNaN | kStepEnergyBlowUp), 0u) << describeStatus(w, s);
    updateStrainEnergy(w);
    worstImbalance = std::max(worstImbalance, std::abs(w.energy.imbalance()) / w.energy.fixityWork);
    mostStrain = std::max(mostStrain, w.energy.strain / w.energy.fixityWork);
  }
  EXPECT_LT(worstImbalance, 0.01);
  EXPECT_GT(mostStrain, 0.1) << "the checks must have seen the block loaded";
  for (std::uint32_t p : right) w.particles.fixedVel[p] = {};
  run(w, 20000);  // let the pieces settle

  updateStrainEnergy(w);
  const EnergyLedger& e = w.energy;
  const auto& B = bondsOf<SofteningBond>(w);
  std::size_t broken = 0;
  Real brokenDissipated = 0;
  for (std::size_t b = 0; b < B.size(); ++b) {
    if (B.state[b].status != BondStatus::Broken) continue;
    ++broken;
    brokenDissipated += B.state[b].dissipated;
    const Vec2 d = w.particles.pos[B.j[b]] - w.particles.pos[B.i[b]];
    EXPECT_GT(std::abs(d.x), 100 * std::abs(d.y)) << "only horizontal bonds break";
    EXPECT_NEAR(B.state[b].dissipated / gA, 1, 0.02) << "bond " << b;
  }
  std::printf(
      "[ softening  ] %zu bonds broken; softening %.6e J vs %zu G A = %.6e J (error %+.3f %%);"
      " final imbalance %.3e of the boundary work %.6e J (strain %.3e, kinetic %.3e, "
      "damping %.3e); worst imbalance while pulled %.3e, largest strain share %.3f\n",
      broken, e.softening, broken, broken * gA, 100 * (e.softening / (broken * gA) - 1),
      e.imbalance() / e.fixityWork, e.fixityWork, e.strain, e.kinetic, e.damping, worstImbalance,
      mostStrain);
  ASSERT_GE(broken, std::size_t(kRows)) << "the block must be cut through";
  EXPECT_NEAR(e.softening / (Real(broken) * gA), 1, 0.03);
  EXPECT_GT(e.fixityWork, 0);
  EXPECT_LT(std::abs(e.imbalance()), 0.01 * e.fixityWork)
      << "fixity " << e.fixityWork << " strain " << e.strain << " kinetic " << e.kinetic
      << " damping " << e.damping << " softening " << e.softening << " friction " << e.friction;
}

TEST(SofteningBond, CompressionStaysElasticFarBeyondTheTensileStrength) {
  // docs/models.md section 4.3 decision: compression never yields. While intact the bond
  // replaces the contact, so the pair's linear law (3e9 N/m) must not add.
  SofteningBond::Params sb;
  sb.normalStiffness = 1e10;
  sb.stiffnessRatio = 2;
  sb.tensileStrength = 100;  // elastic limit in tension at 1e-8 m
  sb.shearStrength = 100;
  sb.maxPlasticDisp = 5e-8;
  World w = bondedPair(sb, linearLaw(3e9));
  ASSERT_TRUE(initialize(w).empty());
  const Real overlapMax = 20 * sb.tensileStrength / sb.normalStiffness;
  const Real speed = overlapMax / (2000 * w.dt);
  auto& B = bondsOf<SofteningBond>(w);
  Real worst = 0;
  auto check = [&] {
    const Real overlap = 2 * kR - separation(w);
    step(w);  // the force of this step is that of the positions before it
    const Real normal = dot(w.particles.force[1], {1, 0});
    if (overlap > 1e-3 * overlapMax)
      worst = std::max(worst, std::abs(normal / (sb.normalStiffness * overlap) - 1));
    return overlap;
  };
  w.particles.fixedVel[1] = {-speed, 0};
  while (check() < overlapMax) {
  }
  const Real peak = dot(w.particles.force[1], {1, 0});
  w.particles.fixedVel[1] = {speed, 0};
  while (check() > 0) {
  }
  std::printf("[ softening  ] compression to %.1f x F^n_c: worst deviation from Kn U^n %.2e\n",
              peak / sb.tensileStrength, worst);
  EXPECT_GT(peak, 19 * sb.tensileStrength);
  EXPECT_LT(worst, 1e-6) << "elastic with the bond's own stiffness, loading and unloading";
  EXPECT_EQ(B.state[0].status, BondStatus::Intact);
  EXPECT_EQ(B.state[0].plasticDisp, 0);
  EXPECT_EQ(w.energy.softening, 0);
  // Back at (just past) zero overlap: at most one step's increment of force.
  EXPECT_LT(std::abs(B.state[0].normal), 1.01 * sb.normalStiffness * speed * w.dt);
}

}  // namespace
}  // namespace debond
