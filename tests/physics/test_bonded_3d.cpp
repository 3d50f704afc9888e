// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Bonded sphere assemblies through the 3D engine (World3, docs/models.md
// section 7), each against a closed form written out here: a parallel-bonded
// sphere chain as a cantilever (the discrete Euler-Bernoulli sum plus the
// bonds' shear springs, loaded along y and along z), in torsion and in
// tension; a preloaded bonded pair turned through a full turn about an
// oblique axis by its own dynamics; a simple cubic lattice of contact bonds
// pulled along z (E = kn / (2R), nu = 0); and one softening bond pulled apart
// in tension and in shear (peak = strength, work to break = G A, the energy
// ledger closed). Loads are applied forces and moments or prescribed
// velocities (fixity).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <utility>
#include <vector>

#include "laws/contact_bond3.h"
#include "laws/parallel_bond3.h"
#include "laws/softening_bond3.h"
#include "world/world3.h"

namespace debond {
namespace {

constexpr Real kR = 1e-4;    // sphere radius (m)
constexpr Real kRho = 2500;  // density (kg/m^3)
constexpr std::uint8_t kFixAll3 = kFixVx | kFixVy | kFixVz | kFixWx | kFixWy | kFixWz;

template <class M>
BondStore<M, BondState3>& bondsOf(World3& w) {
  return std::get<BondStore<M, BondState3>>(w.bonds);
}

LinearContactParams linearLaw(Real kn, Real mu = 0.5) {
  LinearContactParams law;
  law.normalStiffness = kn;
  law.friction = mu;
  return law;
}

/// Fix all six velocity components of sphere p at the given values.
void prescribe(World3& w, std::uint32_t p, Vec3 v = {}, Vec3 spin = {}) {
  w.particles.fixity[p] = kFixAll3;
  w.particles.fixedVel[p] = v;
  w.particles.fixedSpin[p] = spin;
}

/// Cycle with damping until `probe` changes by at most `tol` (relative) over
/// a chunk, three chunks running.
void relaxToStatic(World3& w, const auto& probe, Real tol = 1e-9, int chunk = 2000,
                   int maxChunks = 500) {
  Real prev = probe(w);
  int quiet = 0;
  for (int k = 0; k < maxChunks; ++k) {
    const std::uint32_t s = run(w, chunk);
    ASSERT_EQ(s & kStepFailure, 0u) << "step status " << s;
    const Real now = probe(w);
    quiet = std::abs(now - prev) <= tol * std::abs(now) ? quiet + 1 : 0;
    if (quiet >= 3) return;
    prev = now;
  }
  FAIL() << "no static equilibrium after " << chunk * maxChunks << " steps";
}

// ---------------------------------------------------------------------------
// A parallel-bonded chain: cantilever, torsion, tension.

ParallelBond3::Params glassBond() {
  ParallelBond3::Params pb;
  pb.modulus = 60e9;  // kn_b = Eb / (Ri + Rj)
  pb.stiffnessRatio = 2;
  pb.tensileStrength = 1e15;  // unbreakable here
  pb.shearStrength = 1e15;
  pb.radiusMultiplier = 1;  // lambda
  pb.momentFactor = 1;      // beta
  return pb;
}
constexpr Real kKnb = 60e9 / (2 * kR);                     // kn_b (Pa/m)
constexpr Real kKsb = kKnb / 2;                            // ks_b (Pa/m)
constexpr Real kArea = kPi * kR * kR;                      // A = pi Rb^2, Rb = R
constexpr Real kBending = 0.25 * kPi * kR * kR * kR * kR;  // I = pi Rb^4 / 4
constexpr Real kPolar = 0.5 * kPi * kR * kR * kR * kR;     // J = pi Rb^4 / 2

// Neighbouring centres 2R + gap apart: the gap (1e-6 R) keeps the linear
// contacts open, so that only the bonds carry load (the contact springs,
// as stiff as a bond's normal spring, would otherwise add in compression).
constexpr Real kGap = 1e-6 * kR;
constexpr Real kSpacing = 2 * kR + kGap;

/// `n` spheres along x, the first at the origin, each neighbour pair joined
/// by a parallel bond; sphere 0 fully fixed.
World3 bondedChain(std::size_t n) {
  World3 w;
  w.group("sphere");
  w.setContactLawAll(linearLaw(kKnb * kArea));
  for (std::size_t k = 0; k < n; ++k) w.particles.add({kSpacing * Real(k), 0, 0}, kR, kRho, 1, 0);
  const BondKindId kind = w.bondKind("bonded");
  for (std::uint32_t k = 0; k + 1 < n; ++k) w.addBond<ParallelBond3>(k, k + 1, glassBond(), kind);
  prescribe(w, 0);
  w.settings.localDamping = 0.7;
  return w;
}

constexpr std::size_t kChain = 11;  // spheres: 10 bonds

struct CantileverResult {
  Vec3 tip;       // tip displacement (m)
  Vec3 rotation;  // tip rotation, the sum of spin dt (rad)
  Real bodyWork = 0, strain = 0, imbalance = 0;
  std::size_t contacts = 0;
};

CantileverResult cantilever(Vec3 load) {
  World3 w = bondedChain(kChain);
  const std::uint32_t tip = kChain - 1;
  const Vec3 x0 = w.particles.pos[tip];
  w.particles.appliedForce[tip] = load;
  EXPECT_TRUE(initialize(w).empty());
  const Vec3 dir = (1 / length(load)) * load;
  relaxToStatic(w, [&](const World3& x) { return dot(x.particles.pos[tip] - x0, dir); });
  updateStrainEnergy(w);
  CantileverResult r;
  r.tip = w.particles.pos[tip] - x0;
  r.rotation = w.particles.angle[tip];
  r.bodyWork = w.energy.bodyWork;
  r.strain = w.energy.strain;
  r.imbalance = w.energy.imbalance();
  for (std::size_t c = 0; c < w.contacts.size(); ++c) {
    const auto [i, j] = w.contacts.pair[c];
    if (length(w.particles.pos[j] - w.particles.pos[i]) < 2 * kR) ++r.contacts;
  }
  return r;
}

TEST(ParallelBond3Chain, CantileverDeflectsAsTheDiscreteEulerBernoulliSumPlusShear) {
  // Sphere 0 clamped, spheres 1..n free, a transverse load P on sphere n.
  // Bond m (between spheres m-1 and m) acts at its contact point x_m =
  // (m - 1/2) s (s = 2R + gap, a = s / 2 from each centre) and carries the
  // moment M_m = P (L - x_m), L = n s, about it: its bending spring turns
  // sphere m against sphere m-1 by phi_m = M_m / (kn_b I). Its shear spring
  // takes the relative displacement of the two material points at x_m,
  //   (y_m - a theta_m) - (y_{m-1} + a theta_{m-1}) = P / (ks_b A),
  // so y_n = a sum_m (theta_{m-1} + theta_m) + n P / (ks_b A). Sphere
  // rotation theta_k = sum_{m <= k} phi_m; collecting each phi_m:
  //   y_n = P sum_m (L - x_m)^2 / (kn_b I) + n P / (ks_b A)   (exact, discrete)
  //   theta_n = P sum_m (L - x_m) / (kn_b I).
  // With s = 2R the sum is R^2 n (4 n^2 - 1) / 3: Euler-Bernoulli P L^3 / (3 EI)
  // with EI = kn_b I 2R, less 1 / (4 n^2) (the midpoint rule).
  const Real n = kChain - 1, span = kSpacing * n;
  Real sumSq = 0, sum = 0;
  for (int m = 1; m <= int(n); ++m) {
    const Real arm = span - (m - 0.5) * kSpacing;
    sumSq += arm * arm;
    sum += arm;
  }
  const Real perLoad = sumSq / (kKnb * kBending) + n / (kKsb * kArea);
  const Real load = 1e-4 * span / perLoad;  // tip deflection 1e-4 of the length
  const Real ei = kKnb * kBending * 2 * kR;
  const Real eulerBernoulli = load * std::pow(2 * kR * n, 3) / (3 * ei) + n * load / (kKsb * kArea);
  const Real expected = load * perLoad;
  const Real rotationExpected = load * sum / (kKnb * kBending);
  for (const int axis : {1, 2}) {
    Vec3 force{};
    (axis == 1 ? force.y : force.z) = load;
    const CantileverResult r = cantilever(force);
    const Real deflection = axis == 1 ? r.tip.y : r.tip.z;
    const Real other = axis == 1 ? r.tip.z : r.tip.y;
    // A load along +y turns the tip about +z, one along +z about -y.
    const Real rotation = axis == 1 ? r.rotation.z : -r.rotation.y;
    std::printf(
        "[ pb3 cantilever ] load along %c: tip deflection %.6e m, discrete closed form %.6e m "
        "(error %+.2e), Euler-Bernoulli + shear %.6e m (%+.4f %%); tip rotation %.6e rad vs "
        "%.6e (error %+.2e); off-axis %.1e m, axial %.1e m; closed contacts %zu\n",
        axis == 1 ? 'y' : 'z', deflection, expected, deflection / expected - 1, eulerBernoulli,
        100 * (deflection / eulerBernoulli - 1), rotation, rotationExpected,
        rotation / rotationExpected - 1, other, r.tip.x, r.contacts);
    // The discrete form is exact for small rotations: 1e-4 (asked: 1 %);
    // the continuum beam within 1 %.
    EXPECT_NEAR(deflection / expected, 1, 1e-4);
    EXPECT_NEAR(rotation / rotationExpected, 1, 1e-4);
    EXPECT_NEAR(deflection / eulerBernoulli, 1, 0.01);
    EXPECT_LT(std::abs(other), 1e-6 * deflection) << "no deflection across the load";
    EXPECT_LT(std::abs(r.tip.x), 1e-3 * deflection) << "no axial stretch";
    EXPECT_EQ(r.contacts, 0u) << "the gap keeps the contacts open";
    // Energy: the constant load did P delta; the linear springs store half of it.
    EXPECT_NEAR(r.bodyWork / (load * deflection), 1, 1e-6);
    EXPECT_NEAR(r.strain / (0.5 * load * deflection), 1, 0.01);
    EXPECT_LT(std::abs(r.imbalance), 0.01 * r.bodyWork);
  }
}

TEST(ParallelBond3Chain, TorsionTwistsAsTheTwistSpringsInSeries) {
  // A moment T about the axis at the tip: every bond carries the twist T,
  // turning by T / (ks_b J); n bonds in series: theta = T n / (ks_b J), the
  // discrete T L / (G J) with G J = ks_b J s. Nothing bends or shears.
  World3 w = bondedChain(kChain);
  const std::uint32_t tip = kChain - 1;
  const Real n = kChain - 1;
  const Real torque = 1e-3 * kKsb * kPolar / n;  // twist 1e-3 rad
  w.particles.appliedMoment[tip] = {torque, 0, 0};
  ASSERT_TRUE(initialize(w).empty());
  const Vec3 x0 = w.particles.pos[tip];
  relaxToStatic(w, [&](const World3& x) { return x.particles.angle[tip].x; });
  const Real twist = w.particles.angle[tip].x;
  const Real expected = torque * n / (kKsb * kPolar);
  const Vec3 moved = w.particles.pos[tip] - x0;
  std::printf(
      "[ pb3 torsion    ] tip twist %.6e rad, T n / (ks_b J) %.6e rad (error %+.2e); tip "
      "moved %.1e m, turned about y, z %.1e %.1e rad\n",
      twist, expected, twist / expected - 1, length(moved), w.particles.angle[tip].y,
      w.particles.angle[tip].z);
  EXPECT_NEAR(twist / expected, 1, 1e-4);  // asked: 1 %
  EXPECT_LT(length(moved), 1e-9 * kR);
  EXPECT_LT(std::abs(w.particles.angle[tip].y) + std::abs(w.particles.angle[tip].z), 1e-9 * twist);
}

TEST(ParallelBond3Chain, AxialExtensionIsTheNormalSpringsInSeries) {
  // A tip force F along the axis: every bond carries F, stretching by
  // F / (kn_b A); in series: F n / (kn_b A). The contacts stay open.
  World3 w = bondedChain(kChain);
  const std::uint32_t tip = kChain - 1;
  const Real n = kChain - 1;
  const Real load = 1e-4 * 2 * kR * kKnb * kArea;  // strain 1e-4
  w.particles.appliedForce[tip] = {load, 0, 0};
  ASSERT_TRUE(initialize(w).empty());
  const Vec3 x0 = w.particles.pos[tip];
  relaxToStatic(w, [&](const World3& x) { return x.particles.pos[tip].x - x0.x; });
  const Real stretch = w.particles.pos[tip].x - x0.x;
  const Real expected = load * n / (kKnb * kArea);
  std::printf(
      "[ pb3 axial      ] tip extension %.6e m, F n / (kn_b A) %.6e m (error %+.2e); "
      "transverse %.1e %.1e m\n",
      stretch, expected, stretch / expected - 1, w.particles.pos[tip].y, w.particles.pos[tip].z);
  EXPECT_NEAR(stretch / expected, 1, 1e-4);  // asked: 1 %
  EXPECT_EQ(w.particles.pos[tip].y, 0);
  EXPECT_EQ(w.particles.pos[tip].z, 0);
}

// ---------------------------------------------------------------------------
// A preloaded bonded pair turned as a rigid body by the engine.

/// Magnitudes of one bond's loads.
struct BondLoads {
  Real normal = 0, shear = 0, twist = 0, bend = 0;
};
BondLoads loadsOf(const BondState3& s) {
  return {std::abs(s.normal), length(s.shear), std::abs(s.twist), length(s.bend)};
}

/// What a preloaded pair's turn measured.
struct PairTurn {
  BondLoads a0, b0, a1, b1;  // bonds A and B before and after the turn
  Real worst = 0;            // largest relative change of A's loads during the turn
  Real residual = 0;         // net force on sphere 1 at the start, of A's |Fn|
  Real omega = 0;            // |W| (rad/s)
  Real turns = 0;            // |W| t / (2 pi)
  Real centrifugal = 0;      // m |W|^2 r sin^2(b), the centrifugal force along the bond (N)
  Real distanceChange = 0;   // centre distance after - before (m)
  Real distanceDrift = 0;    // -2 pi^2 L sin^2(b) / N (m), see below
};

/// A free pair cannot hold a load in one bond, so the pair has two parallel
/// bonds installed in different configurations: bond A at the start, bond B
/// after sphere 1 was moved (stretched, sheared both ways, twisted and bent
/// both ways) by prescribed velocities; released and relaxed with damping,
/// the pair comes to rest with A and B carrying equal and opposite normal
/// and shear forces, twisting and bending moments. Then, with no damping and
/// no gravity, both spheres get the rigid-body motion v = W x (x - x_com),
/// spin W about an oblique axis, and the engine runs one turn of
/// `turnSteps` steps, t = 2 pi / |W|.
PairTurn turnPreloadedPair(int turnSteps) {
  PairTurn out;
  World3 w;
  w.group("sphere");
  w.setContactLawAll(linearLaw(1e-3 * kKnb * kArea));  // never closes: gap
  w.particles.add({-0.5 * kSpacing, 0, 0}, kR, kRho, 1, 0);
  w.particles.add({0.5 * kSpacing, 0, 0}, kR, kRho, 1, 0);
  const BondKindId kind = w.bondKind("bonded");
  w.addBond<ParallelBond3>(0, 1, glassBond(), kind);
  prescribe(w, 0);
  prescribe(w, 1);
  EXPECT_TRUE(initialize(w).empty());
  // Deform by (2e-2 R stretch, 2e-2 R shear along y and -1.4e-2 R along z;
  // 2e-2 rad twist, 1.6e-2 and -2.4e-2 rad bending) over 2000 steps; each
  // bond keeps about half of it.
  const int deformSteps = 2000;
  const Real t = deformSteps * w.dt;
  w.particles.fixedVel[1] = (kR / t) * Vec3{2e-2, 2e-2, -1.4e-2};
  w.particles.fixedSpin[1] = (1 / t) * Vec3{2e-2, 1.6e-2, -2.4e-2};
  EXPECT_EQ(run(w, deformSteps) & kStepFailure, 0u);
  w.addBond<ParallelBond3>(0, 1, glassBond(), kind);
  for (std::uint32_t p : {0u, 1u}) {
    w.particles.fixity[p] = 0;
    w.particles.vel[p] = {};
    w.particles.spin[p] = {};
  }
  w.settings.localDamping = 0.7;
  const auto& B = bondsOf<ParallelBond3>(w);
  EXPECT_EQ(B.size(), 2u);
  relaxToStatic(
      w, [&](const World3&) { return B.state[0].normal; }, 1e-13, 500);
  // Forces of a step come from the positions before it: two quiet steps.
  EXPECT_EQ(run(w, 2) & kStepFailure, 0u);
  out.a0 = loadsOf(B.state[0]);
  out.b0 = loadsOf(B.state[1]);
  out.residual = length(w.particles.force[1]) / out.a0.normal;

  // Rigid-body motion about an oblique axis through the centre of mass.
  w.settings.localDamping = 0;
  w.settings.fixedTimeStep = w.dt;
  const Real start = w.time;
  const Vec3 axis = (1 / std::sqrt(14.0)) * Vec3{1, 2, 3};
  out.omega = 2 * kPi / (turnSteps * w.dt);
  const Vec3 spin = out.omega * axis;
  const Vec3 com = 0.5 * (w.particles.pos[0] + w.particles.pos[1]);
  for (std::uint32_t p : {0u, 1u}) {
    w.particles.vel[p] = cross(spin, w.particles.pos[p] - com);
    w.particles.spin[p] = spin;
  }
  const Vec3 d0 = w.particles.pos[1] - w.particles.pos[0];
  const int chunk = std::max(turnSteps / 100, 1);
  for (int k = 0; k < turnSteps; k += chunk) {
    EXPECT_EQ(run(w, std::min(chunk, turnSteps - k)) & kStepFailure, 0u);
    const BondLoads a = loadsOf(B.state[0]);
    out.worst = std::max(
        {out.worst, std::abs(a.normal / out.a0.normal - 1), std::abs(a.shear / out.a0.shear - 1),
         std::abs(a.twist / out.a0.twist - 1), std::abs(a.bend / out.a0.bend - 1)});
  }
  out.a1 = loadsOf(B.state[0]);
  out.b1 = loadsOf(B.state[1]);
  out.turns = out.omega * (w.time - start) / (2 * kPi);
  const Vec3 d1 = w.particles.pos[1] - w.particles.pos[0];
  const Vec3 n0 = (1 / length(d0)) * d0;
  const Real sin2 = 1 - dot(n0, axis) * dot(n0, axis);
  out.centrifugal = w.particles.mass[0] * out.omega * out.omega * 0.5 * length(d0) * sin2;
  out.distanceChange = length(d1) - length(d0);
  out.distanceDrift = -2 * kPi * kPi * length(d0) * sin2 / turnSteps;
  return out;
}

TEST(ParallelBond3Pair, PreloadedPairTurnsAFullTurnAboutAnObliqueAxisKeepingItsLoads) {
  // Objectivity: the loads of a rigidly moving pair keep their magnitudes.
  // The dynamics adds inertial loads of order m |W|^2 R (the centrifugal
  // stretch m |W|^2 r sin^2(b) / (2 kn_b A), b the angle between axis and
  // bond, and the wobble of a turn about an axis that is not principal):
  // (|W| / omega)^2 R / u of the preload, omega^2 = kn_b A / m, u = 1e-2 R
  // the preload's displacement; with omega dt = 0.16 and 1e6 steps a turn,
  // |W| / omega = 4e-5: 2e-7 (checked against the closed-form centrifugal
  // force).
  const int turnSteps = 1000000;
  const PairTurn r = turnPreloadedPair(turnSteps);
  std::printf(
      "[ pb3 full turn  ] %d steps, |W| %.4e rad/s, turned %.6f turns; bond A |Fn| %.6e N, "
      "|Fs| %.6e N, |Mt| %.6e N m, |Mb| %.6e N m; relative change after the turn: %+.2e %+.2e "
      "%+.2e %+.2e (worst during it %.2e); bond B: %+.2e %+.2e %+.2e %+.2e; centrifugal "
      "force %.2e N = %.1e of |Fn|; residual force at the start %.1e of |Fn|; centre distance "
      "change %.4e m, -2 pi^2 L sin^2(b) / N %.4e m\n",
      turnSteps, r.omega, r.turns, r.a0.normal, r.a0.shear, r.a0.twist, r.a0.bend,
      r.a1.normal / r.a0.normal - 1, r.a1.shear / r.a0.shear - 1, r.a1.twist / r.a0.twist - 1,
      r.a1.bend / r.a0.bend - 1, r.worst, r.b1.normal / r.b0.normal - 1,
      r.b1.shear / r.b0.shear - 1, r.b1.twist / r.b0.twist - 1, r.b1.bend / r.b0.bend - 1,
      r.centrifugal, r.centrifugal / r.a0.normal, r.residual, r.distanceChange, r.distanceDrift);
  // The preload is real in every component, and A and B balance.
  EXPECT_GT(r.a0.normal, 1e-3 * kKnb * kArea * kR);
  EXPECT_GT(r.a0.shear, 1e-3 * kKsb * kArea * kR);
  EXPECT_GT(r.a0.twist, 1e-3 * kKsb * kPolar);
  EXPECT_GT(r.a0.bend, 1e-3 * kKnb * kBending);
  EXPECT_LT(r.residual, 1e-9);
  EXPECT_NEAR(r.turns, 1, 1e-9);  // the sum of 1e6 steps
  EXPECT_LT(r.centrifugal / r.a0.normal, 1e-6) << "the dynamics must stay negligible";
  for (const auto& [before, after] : {std::pair{r.a0, r.a1}, std::pair{r.b0, r.b1}}) {
    EXPECT_NEAR(after.normal / before.normal, 1, 1e-6);
    EXPECT_NEAR(after.shear / before.shear, 1, 1e-6);
    EXPECT_NEAR(after.twist / before.twist, 1, 1e-6);
    EXPECT_NEAR(after.bend / before.bend, 1, 1e-6);
  }
  EXPECT_LT(r.worst, 1e-6);
  // The centre distance: at most the first-order drift of the normal
  // increment (docs/models.md section 7), 3.7e-5 R at N = 1e6.
  EXPECT_LE(std::abs(r.distanceChange), 1.02 * std::abs(r.distanceDrift));
}

TEST(ContactBond3Lattice, SimpleCubicLatticeHasEEqualKnOver2RAndNoLateralStrain) {
  // n x n x m touching spheres at spacing 2R, every neighbour pair (along x,
  // y and z) joined by a contact bond (Kn, Ks = Kn / 2). The bottom layer is
  // held in z only (free to slide in x and y, spins free), so that nothing
  // at the support enforces the lateral strain: what is measured is the
  // lattice's own. A force f along +z on every top sphere. Each column is
  // m - 1 normal springs in series carrying f (the lateral bonds carry
  // nothing: by symmetry every sphere of a layer moves alike), so the top
  // layer rises by delta = f (m - 1) / Kn over the height H = 2R (m - 1)
  // between the bottom and top layer centres:
  //   sigma = n^2 f / (n 2R)^2 = f / (4 R^2),  eps = delta / H = f / (2R Kn)
  //   E = sigma / eps = Kn / (2R),  nu = 0 exactly (no spring couples z to x, y).
  constexpr int kSide = 3, kLayers = 6;
  ContactBond3::Params cb;
  cb.normalStiffness = 1e6;  // N/m
  cb.stiffnessRatio = 2;
  cb.tensileStrength = 1e12;  // N: unbreakable here
  cb.shearStrength = 1e12;
  World3 w;
  w.group("sphere");
  w.setContactLawAll(linearLaw(cb.normalStiffness));
  auto index = [](int x, int y, int z) {
    return static_cast<std::uint32_t>((z * kSide + y) * kSide + x);
  };
  for (int z = 0; z < kLayers; ++z)
    for (int y = 0; y < kSide; ++y)
      for (int x = 0; x < kSide; ++x)
        w.particles.add({2 * kR * x, 2 * kR * y, 2 * kR * z}, kR, kRho, 1, 0);
  const BondKindId kind = w.bondKind("bonded");
  std::size_t bonds = 0;
  for (int z = 0; z < kLayers; ++z)
    for (int y = 0; y < kSide; ++y)
      for (int x = 0; x < kSide; ++x) {
        const std::uint32_t p = index(x, y, z);
        if (x + 1 < kSide) w.addBond<ContactBond3>(p, index(x + 1, y, z), cb, kind), ++bonds;
        if (y + 1 < kSide) w.addBond<ContactBond3>(p, index(x, y + 1, z), cb, kind), ++bonds;
        if (z + 1 < kLayers) w.addBond<ContactBond3>(p, index(x, y, z + 1), cb, kind), ++bonds;
      }
  ASSERT_EQ(bonds, std::size_t(3 * kSide * kSide * kLayers - 2 * kSide * kLayers - kSide * kSide));
  const Real f = 1e-4 * 2 * kR * cb.normalStiffness;  // strain 1e-4
  for (int y = 0; y < kSide; ++y)
    for (int x = 0; x < kSide; ++x) {
      w.particles.fixity[index(x, y, 0)] = kFixVz;
      w.particles.appliedForce[index(x, y, kLayers - 1)] = {0, 0, f};
    }
  w.settings.localDamping = 0.7;
  ASSERT_TRUE(initialize(w).empty());
  const std::vector<Vec3> x0 = w.particles.pos;
  const std::uint32_t corner = index(kSide - 1, kSide - 1, kLayers - 1);
  relaxToStatic(
      w, [&](const World3& x) { return x.particles.pos[corner].z - x0[corner].z; }, 1e-10);

  // Top displacement (mean of the top layer) and the lateral strain: the
  // change of the width between the outer columns, over the width.
  Real top = 0, spread = 0, lateral = 0;
  const Real width = 2 * kR * (kSide - 1);
  for (int y = 0; y < kSide; ++y)
    for (int x = 0; x < kSide; ++x) top += w.particles.pos[index(x, y, kLayers - 1)].z;
  top = top / (kSide * kSide) - 2 * kR * (kLayers - 1);
  for (int z = 0; z < kLayers; ++z)
    for (int k = 0; k < kSide; ++k) {
      const Vec3 u0 = w.particles.pos[index(0, k, z)] - x0[index(0, k, z)];
      const Vec3 u1 = w.particles.pos[index(kSide - 1, k, z)] - x0[index(kSide - 1, k, z)];
      const Vec3 v0 = w.particles.pos[index(k, 0, z)] - x0[index(k, 0, z)];
      const Vec3 v1 = w.particles.pos[index(k, kSide - 1, z)] - x0[index(k, kSide - 1, z)];
      lateral = std::max({lateral, std::abs(u1.x - u0.x) / width, std::abs(v1.y - v0.y) / width});
    }
  for (int y = 0; y < kSide; ++y)
    for (int x = 0; x < kSide; ++x) {
      const Real z = w.particles.pos[index(x, y, kLayers - 1)].z - 2 * kR * (kLayers - 1);
      spread = std::max(spread, std::abs(z - top));
    }
  const Real height = 2 * kR * (kLayers - 1);
  const Real sigma = kSide * kSide * f / std::pow(kSide * 2 * kR, 2);
  const Real eps = top / height;
  const Real modulus = sigma / eps;
  const Real expected = cb.normalStiffness / (2 * kR);
  const Real nu = lateral / eps;
  std::printf(
      "[ cb3 lattice    ] %dx%dx%d spheres, %zu bonds: E = sigma / eps = %.6e Pa, Kn / (2R) = "
      "%.6e Pa (error %+.2e); |nu| %.1e; top layer spread %.1e of its rise\n",
      kSide, kSide, kLayers, bonds, modulus, expected, modulus / expected - 1, nu, spread / top);
  EXPECT_NEAR(modulus / expected, 1, 1e-3);
  EXPECT_LT(std::abs(nu), 1e-9);
  EXPECT_LT(spread, 1e-9 * top);
}

// ---------------------------------------------------------------------------
// A broken contact bond's pair is an ordinary contact again at once.

TEST(BrokenBond3, ContactBondPairRepelsWhenPushedBackWithNoNeighbourRebuild) {
  const Real kn = 4e6, strength = 10;  // the contact law's Kn differs from the bond's
  ContactBond3::Params cb;
  cb.normalStiffness = 1e6;  // N/m
  cb.tensileStrength = strength;
  cb.shearStrength = 1e12;
  World3 w;
  w.group("sphere");
  w.setContactLawAll(linearLaw(kn));
  w.particles.add({0, 0, 0}, kR, kRho, 1, 0);
  w.particles.add({2 * kR, 0, 0}, kR, kRho, 1, 0);
  w.addBond<ContactBond3>(0, 1, cb, w.bondKind("bonded"));
  prescribe(w, 0);
  prescribe(w, 1);
  ASSERT_TRUE(initialize(w).empty());
  ASSERT_EQ(w.contacts.size(), 0u) << "the intact bond replaces the contact";
  const std::int64_t rebuilds = w.rebuildCount;
  auto& B = bondsOf<ContactBond3>(w);
  // Open by twice the elastic limit Fnc / Kn over 2000 steps: it breaks.
  const Real opening = strength / cb.normalStiffness;
  const Real speed = opening / (1000 * w.dt);
  w.particles.fixedVel[1] = {speed, 0, 0};
  for (int k = 0; k < 2000 && B.state[0].status != BondStatus::Broken; ++k) step(w);
  ASSERT_EQ(B.state[0].status, BondStatus::Broken);
  ASSERT_EQ(w.contacts.size(), 1u) << "the broken pair is a contact at once";
  EXPECT_EQ(w.rebuildCount, rebuilds) << "a break needs no neighbour rebuild";
  // Push back into an overlap of about the opening: F^n = K^n U^n.
  w.particles.fixedVel[1] = {-speed, 0, 0};
  const auto overlapNow = [&] { return 2 * kR - length(w.particles.pos[1] - w.particles.pos[0]); };
  while (overlapNow() < opening) step(w);
  w.particles.fixedVel[1] = {};
  step(w);  // forces at the held position
  const Real overlap = overlapNow();
  const Real push = w.particles.force[1].x;  // > 0: pushes sphere 1 away from sphere 0
  std::printf("[ fall-back3 ] contact bond: compression %.6f N vs K^n U^n %.6f N\n", push,
              kn * overlap);
  EXPECT_NEAR(push / (kn * overlap), 1, 1e-6);
  EXPECT_EQ(w.rebuildCount, rebuilds) << "the contact acted with no rebuild in between";
}

// ---------------------------------------------------------------------------
// One 3D softening bond pulled apart through the engine.

/// What a softening pull measured.
struct SofteningPull {
  Real peak = 0;            // largest force the bond put on the moving sphere (N)
  Real dissipated = 0;      // the bond's own dissipated work when broken (J)
  Real ledger = 0;          // w.energy.softening (J)
  Real travel = 0;          // displacement of the moving sphere at breaking (m)
  Real otherForce = 0;      // largest force component off the loading mode (N)
  Real worstImbalance = 0;  // over the checkpoints, of the input so far
  EnergyLedger energy;      // at the end
  SofteningBond::Coeffs coeffs;
  bool broke = false;
  std::int64_t steps = 0;
};

/// Sphere 0 held, sphere 1 (all six components prescribed, no spin) moved
/// away along the normal (shear = false) or around sphere 0 on the circle
/// of the centre distance (shear = true: the normal displacement stays zero,
/// the contact point slides). The elastic peak is reached in about 1000
/// steps.
SofteningPull pullSoftening(const SofteningBond3::Params& sb, bool shear) {
  constexpr Real r = 1e-3;  // m: larger spheres than the chain's
  const Real distance = 2 * r * (1 + 1e-6);
  World3 w;
  w.group("sphere");
  w.setContactLawAll(linearLaw(sb.normalStiffness));
  w.particles.add({0, 0, 0}, r, kRho, 1, 0);
  w.particles.add({distance, 0, 0}, r, kRho, 1, 0);
  w.addBond<SofteningBond3>(0, 1, sb, w.bondKind("bonded"));
  prescribe(w, 0);
  prescribe(w, 1);
  SofteningPull out;
  EXPECT_TRUE(initialize(w).empty());
  auto& B = bondsOf<SofteningBond3>(w);
  const SofteningBond::Coeffs& c = B.coeffs[0];
  out.coeffs = c;
  const Real elastic = shear ? c.fsc / c.ks : c.fnc / c.kn;
  const Real perStep = elastic / 1000;
  const std::int64_t maxSteps = std::int64_t(2 * (elastic + c.upMax) / perStep);
  Real phi = 0;
  for (std::int64_t k = 0; k < maxSteps; ++k) {
    if (shear) {
      phi += perStep / distance;
      const Vec3 target{distance * std::cos(phi), distance * std::sin(phi), 0};
      w.particles.fixedVel[1] = (1 / w.dt) * (target - w.particles.pos[1]);
    } else {
      w.particles.fixedVel[1] = {perStep / w.dt, 0, 0};
    }
    const std::uint32_t s = step(w);
    EXPECT_EQ(s & kStepFailure, 0u);
    const Vec3 f = w.particles.force[1];
    const Vec3 d = w.particles.pos[1] - w.particles.pos[0];
    const Vec3 n = (1 / length(d)) * d;
    const Real along = dot(f, n);
    out.peak = std::max(out.peak, shear ? length(f - along * n) : -along);
    out.otherForce = std::max(out.otherForce, shear ? std::abs(along) : length(f - along * n));
    if (k % 1000 == 999) {
      updateStrainEnergy(w);
      if (w.energy.fixityWork > 0)
        out.worstImbalance =
            std::max(out.worstImbalance, std::abs(w.energy.imbalance()) / w.energy.fixityWork);
    }
    if (B.state[0].status == BondStatus::Broken) {
      out.broke = true;
      out.steps = k + 1;
      out.travel = shear ? distance * phi : length(d) - distance;
      break;
    }
  }
  // Carry on a little: the pair is apart (or, in shear, just touching) and
  // nothing is stored.
  w.particles.fixedVel[1] = {};
  run(w, 100);
  updateStrainEnergy(w);
  out.dissipated = B.state[0].dissipated;
  out.ledger = w.energy.softening;
  out.energy = w.energy;
  return out;
}

SofteningBond3::Params softBond() {
  SofteningBond3::Params sb;
  sb.normalStiffness = 1e8;  // N/m
  sb.stiffnessRatio = 2;     // Ks = 5e7 N/m
  sb.tensileStress = 1e6;    // Pa: Fnc = sigma_c pi Rm^2 = 3.14 N (Rm = 1 mm)
  sb.shearStress = 0.8e6;    // Pa: Fsc = 2.51 N
  sb.fractureEnergy = 0.5;   // J/m^2: Up_max = 2 G / sigma_c = 1e-6 m
  return sb;
}

void reportSoftening(const char* mode, const SofteningPull& p, Real strength, Real work) {
  const EnergyLedger& e = p.energy;
  std::printf(
      "[ sb3 %-8s    ] %lld steps: peak %.6f N vs strength x A %.6f N (error %+.2e); "
      "dissipated %.6e J (ledger %.6e J) vs %.6e J (error %+.2e); travel at break %.4e m "
      "vs Up_max %.4e m; off-mode force %.1e N; ledger: fixity %.6e J, wall %.1e, kinetic "
      "%.3e, strain %.1e, softening %.6e, damping %.1e, friction %.1e: imbalance %.2e of the "
      "input (worst while pulled %.2e)\n",
      mode, static_cast<long long>(p.steps), p.peak, strength, p.peak / strength - 1, p.dissipated,
      p.ledger, work, p.dissipated / work - 1, p.travel, p.coeffs.upMax, p.otherForce, e.fixityWork,
      e.wallWork, e.kinetic, e.strain, e.softening, e.damping, e.friction,
      e.imbalance() / e.fixityWork, p.worstImbalance);
}

/// The ledger of a pull: input = kinetic + strain + dissipated within 1 %,
/// at every checkpoint and at the end; the only input the prescribed motion.
void expectLedgerCloses(const SofteningPull& p) {
  const EnergyLedger& e = p.energy;
  EXPECT_EQ(e.wallWork, 0);
  EXPECT_EQ(e.bodyWork, 0);
  EXPECT_GT(e.fixityWork, 0);
  EXPECT_LT(std::abs(e.imbalance()), 0.01 * e.fixityWork)
      << "fixity " << e.fixityWork << " kinetic " << e.kinetic << " strain " << e.strain
      << " softening " << e.softening;
  EXPECT_LT(p.worstImbalance, 0.01);
  EXPECT_LT(e.strain, 1e-9 * e.fixityWork) << "a broken bond stores nothing";
}

TEST(SofteningBond3Pull, TensionPeaksAtSigmaCAAndDissipatesGA) {
  // Pure tension: elastic to T = Fnc = sigma_c A (A = pi Rm^2), then the
  // strength falls linearly with Up to zero at Up_max = 2 G / sigma_c: the
  // work of the softening branch is Fnc Up_max / 2 = G A.
  const SofteningBond3::Params sb = softBond();
  const SofteningPull p = pullSoftening(sb, false);
  ASSERT_TRUE(p.broke);
  const Real area = kPi * 1e-3 * 1e-3;
  ASSERT_NEAR(p.coeffs.area / area, 1, 1e-12);
  ASSERT_TRUE(SofteningBond::softensStably(p.coeffs));
  const Real strength = sb.tensileStress * area;
  const Real work = sb.fractureEnergy * area;
  reportSoftening("tension", p, strength, work);
  EXPECT_NEAR(p.peak / strength, 1, 0.01);
  EXPECT_NEAR(p.dissipated / work, 1, 0.01);
  EXPECT_NEAR(p.ledger / work, 1, 0.01);
  // Broken when the opening reaches Up_max (the elastic part is spent).
  EXPECT_NEAR(p.travel / p.coeffs.upMax, 1, 0.01);
  EXPECT_LT(p.otherForce, 1e-9 * strength) << "pure tension";
  expectLedgerCloses(p);
}

TEST(SofteningBond3Pull, ShearPeaksAtTauCAAndDissipatesFscUpMaxOverTwo) {
  // Pure shear (sphere 1 moved around sphere 0 at constant distance, no
  // spin): elastic to |Fs| = Fsc = tau_c A, then softening over the same
  // Up_max: the work is Fsc Up_max / 2 = (tau_c / sigma_c) G A (docs/models.md
  // section 4.3: one Up_max for both modes; G_II = G only when tau_c = sigma_c).
  const SofteningBond3::Params sb = softBond();
  const SofteningPull p = pullSoftening(sb, true);
  ASSERT_TRUE(p.broke);
  const Real area = kPi * 1e-3 * 1e-3;
  const Real strength = sb.shearStress * area;
  const Real work = 0.5 * strength * p.coeffs.upMax;
  ASSERT_NEAR(work / (sb.shearStress / sb.tensileStress * sb.fractureEnergy * area), 1, 1e-12);
  reportSoftening("shear", p, strength, work);
  EXPECT_NEAR(p.peak / strength, 1, 0.01);
  EXPECT_NEAR(p.dissipated / work, 1, 0.01);
  EXPECT_NEAR(p.ledger / work, 1, 0.01);
  EXPECT_NEAR(p.travel / p.coeffs.upMax, 1, 0.01);
  EXPECT_LT(p.otherForce, 1e-6 * strength) << "pure shear";
  expectLedgerCloses(p);
}

}  // namespace
}  // namespace debond
