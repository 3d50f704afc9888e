// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The sphere engine (World3) against closed forms: contact duration of a
// linear spring, conservation in a head-on collision, the spin an oblique
// sliding impact gives, a sphere rolling down an incline (a = 5/7 g sin) and
// sliding on a steep one, the history of a pair that separates, the energy
// ledger of a damped compression, the cell grid against the brute-force
// search, and bitwise thread-count independence (one thread adds the forces
// straight onto the particles, several gather them from per-interaction
// records), with and without bonds.
#include <gtest/gtest.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

#include "laws/contact_bond3.h"
#include "laws/parallel_bond3.h"
#include "world/world3.h"

namespace debond {
namespace {

constexpr Real kG = 9.81;

LinearContactParams springs(Real kn, Real mu, Real kratio = 1) {
  LinearContactParams law;
  law.normalStiffness = kn;
  law.stiffnessRatio = kratio;
  law.friction = mu;
  return law;
}

/// Two spheres of radius r approaching along x with velocities v1, v2.
World3 collision(Real r, Real v1, Real v2, Real kn, Real mu, Vec3 tangential = {}) {
  World3 w;
  w.group("sphere");
  w.setContactLawAll(springs(kn, mu));
  w.particles.add({-r * 1.001, 0, 0}, r, 2500, 1, 0);
  w.particles.add({r * 1.001, 0, 0}, r, 2500, 1, 0);
  w.particles.vel[0] = Vec3{v1, 0, 0} + tangential;
  w.particles.vel[1] = Vec3{v2, 0, 0} - tangential;
  w.settings.fixedTimeStep = 1e-7;
  return w;
}

TEST(Engine3Collision, ContactLastsHalfAPeriodAndConservesMomentumAndEnergy) {
  const Real r = 1e-3, kn = 1e5;
  World3 w = collision(r, 0.1, -0.1, kn, 0.5);
  ASSERT_TRUE(initialize(w).empty());
  const Real m = w.particles.mass[0];
  const Real expected = kPi * std::sqrt(0.5 * m / kn);
  const Vec3 p0 = m * w.particles.vel[0] + m * w.particles.vel[1];
  const Real e0 = w.energy.kinetic;
  Real start = -1, end = -1;
  for (int s = 0; s < 200000 && end < 0; ++s) {
    ASSERT_EQ(step(w) & kStepFailure, 0u);
    const Real gap = length(w.particles.pos[1] - w.particles.pos[0]) - 2 * r;
    if (gap < 0 && start < 0) start = w.time;
    if (gap >= 0 && start >= 0) end = w.time;
  }
  ASSERT_GT(end, 0);
  const Vec3 p1 = m * w.particles.vel[0] + m * w.particles.vel[1];
  updateStrainEnergy(w);
  const Real e1 = w.energy.kinetic + w.energy.strain;
  std::printf(
      "[ collision ] contact %.6e s, pi sqrt(m_eff/kn) %.6e s (%+.3f %%); |dp| %.2e; "
      "energy after / before %.9f; v after %.6f m/s\n",
      end - start, expected, 100 * (end - start - expected) / expected, length(p1 - p0), e1 / e0,
      w.particles.vel[0].x);
  EXPECT_NEAR(end - start, expected, 2 * w.dt);
  EXPECT_LT(length(p1 - p0), 1e-18);
  // The leapfrog's phase error over the ~230 steps of the contact.
  EXPECT_NEAR(e1 / e0, 1, 1e-4);
  EXPECT_NEAR(w.particles.vel[0].x, -0.1, 1e-5);
}

// A candidate pair that separates keeps no history: once apart its shear
// force and last normal are exactly +0 (bit for bit) for as long as it stays
// listed, so a later contact starts fresh.
TEST(Engine3Collision, PairThatSeparatesKeepsNoHistoryWhileListed) {
  const Real r = 1e-3, kn = 1e5;
  World3 w = collision(r, 0.1, -0.1, kn, 0.5, {0, 0.05, 0});
  ASSERT_TRUE(initialize(w).empty());
  ASSERT_EQ(w.contacts.size(), 1u);
  auto clearBits = [](Vec3 v) {
    return std::signbit(v.x) == false && std::signbit(v.y) == false && std::signbit(v.z) == false &&
           v == Vec3{};
  };
  bool touched = false, sheared = false;
  int apartSteps = 0;
  for (int s = 0; s < 200000 && apartSteps < 100; ++s) {
    ASSERT_EQ(step(w) & kStepFailure, 0u);
    ASSERT_EQ(w.contacts.size(), 1u);  // no rebuild drops the pair meanwhile
    const Real gap = length(w.particles.pos[1] - w.particles.pos[0]) - 2 * r;
    if (gap < 0) {
      touched = true;
      sheared = sheared || length(w.contacts.shear[0]) > 0;
    } else if (touched && ++apartSteps > 1) {
      // (The first step apart evaluated the contact at the positions before
      // it, still touching.)
      ASSERT_TRUE(clearBits(w.contacts.shear[0])) << "step " << s;
      ASSERT_TRUE(clearBits(w.contacts.normal[0])) << "step " << s;
    }
  }
  EXPECT_TRUE(sheared);
  EXPECT_EQ(apartSteps, 100);
}

TEST(Engine3Collision, ObliqueSlidingImpactOnAWallSpinsAsTheImpulseSays) {
  // A sphere hits the plane z = 0 with (vt, 0, -vn). While it slides (vt
  // above 7 mu vn, the change of its contact-point speed) the shear impulse
  // is mu times the normal impulse 2 m vn: vt falls by 2 mu vn and the spin
  // about y grows to R mu 2 m vn / I = 5 mu vn / R.
  const Real r = 1e-3, kn = 1e5, mu = 0.1, vn = 0.1, vt = 1.0;
  World3 w;
  w.group("sphere");
  w.setContactLawAll(springs(kn, mu));
  Wall3 floor;
  floor.name = "floor";
  addPlane3(floor, {0, 0, 0}, {0, 0, 1});
  floor.contact = springs(kn, mu);
  w.walls.push_back(floor);
  w.particles.add({0, 0, 1.001 * r}, r, 2500, 1, 0);
  w.particles.vel[0] = {vt, 0, -vn};
  w.settings.fixedTimeStep = 1e-8;
  ASSERT_TRUE(initialize(w).empty());
  for (int s = 0; s < 100000 && !(w.particles.pos[0].z > 1.001 * r && w.particles.vel[0].z > 0);
       ++s)
    ASSERT_EQ(step(w) & kStepFailure, 0u);
  const Vec3 v = w.particles.vel[0], spin = w.particles.spin[0];
  const Real spinExpected = 5 * mu * vn / r;
  std::printf(
      "[ oblique ] rebound vz %.6f m/s (elastic %.6f); vt %.6f m/s, closed form %.6f; "
      "spin about y %.4f rad/s, closed form %.4f (%+.3f %%); spin x, z %.1e %.1e\n",
      v.z, vn, v.x, vt - 2 * mu * vn, spin.y, spinExpected,
      100 * (spin.y - spinExpected) / spinExpected, spin.x, spin.z);
  EXPECT_NEAR(v.z, vn, 1e-4 * vn);
  EXPECT_NEAR(v.x, vt - 2 * mu * vn, 1e-3 * 2 * mu * vn);
  // The lever arm is the distance to the contact point, R less up to 0.1 %
  // of the overlap: within 2e-3.
  EXPECT_NEAR(spin.y, spinExpected, 2e-3 * spinExpected);
  EXPECT_EQ(spin.x, 0);
  EXPECT_EQ(spin.z, 0);
}

/// A sphere on a plane through the origin inclined by theta about the z axis
/// (downhill +x'), gravity -y; returns the acceleration along the slope.
Real inclineAcceleration(Real theta, Real mu, Real& slipSpeed) {
  const Real r = 1e-3, kn = 1e5;
  World3 w;
  w.group("sphere");
  w.setContactLawAll(springs(kn, mu));
  w.settings.gravity = {0, -kG, 0};
  Wall3 plane;
  plane.name = "incline";
  const Vec3 n{std::sin(theta), std::cos(theta), 0};
  addPlane3(plane, {0, 0, 0}, n);
  plane.contact = springs(kn, mu);
  w.walls.push_back(plane);
  w.particles.add({0, 0, 0}, r, 2500, 1, 0);
  const Real m = w.particles.mass[0];
  // At the normal equilibrium overlap, at rest.
  w.particles.pos[0] = (r - m * kG * std::cos(theta) / kn) * n;
  w.settings.fixedTimeStep = 2e-6;
  EXPECT_TRUE(initialize(w).empty());
  const Vec3 down{std::cos(theta), -std::sin(theta), 0};
  const Vec3 x0 = w.particles.pos[0];
  const int steps = 50000;
  for (int s = 0; s < steps; ++s) EXPECT_EQ(step(w) & kStepFailure, 0u);
  const Real t = w.time;
  const Real s = dot(w.particles.pos[0] - x0, down);
  // Contact point speed: v + w x (-r n).
  slipSpeed = dot(w.particles.vel[0] + cross(w.particles.spin[0], -r * n), down);
  return 2 * s / (t * t);
}

TEST(Engine3Rolling, SphereRollsDownAnInclineAtFiveSeventhsGSine) {
  const Real theta = 20 * kPi / 180, mu = 0.5;  // tan(20 deg) = 0.36 < 3.5 mu
  Real slip = 0;
  const Real a = inclineAcceleration(theta, mu, slip);
  const Real expected = 5.0 / 7.0 * kG * std::sin(theta);
  std::printf(
      "[ rolling ] a = %.6f m/s^2, 5/7 g sin(theta) = %.6f (%+.4f %%); slip speed %.2e "
      "m/s\n",
      a, expected, 100 * (a - expected) / expected, slip);
  EXPECT_NEAR(a / expected, 1, 1e-3);
}

TEST(Engine3Rolling, SphereSlidesOnceTheInclineNeedsMoreFrictionThanItHas) {
  const Real theta = 30 * kPi / 180, mu = 0.1;  // tan(30 deg) = 0.58 > 3.5 mu = 0.35
  Real slip = 0;
  const Real a = inclineAcceleration(theta, mu, slip);
  const Real expected = kG * (std::sin(theta) - mu * std::cos(theta));
  std::printf(
      "[ sliding ] a = %.6f m/s^2, g (sin - mu cos) = %.6f (%+.4f %%); rolling would "
      "give %.6f; slip speed %.3e m/s\n",
      a, expected, 100 * (a - expected) / expected, 5.0 / 7.0 * kG * std::sin(theta), slip);
  EXPECT_NEAR(a / expected, 1, 1e-3);
  EXPECT_GT(slip, 1e-2);
}

/// A box of jittered spheres on a floor, pressed by a lid moving down.
World3 compression(std::uint64_t seed, int n) {
  World3 w;
  w.group("grain");
  const Real r = 1e-4, kn = 1e4;
  w.setContactLawAll(springs(kn, 0.4, 2));
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<Real> jitter(-0.004 * r, 0.004 * r);
  const Real h = 2.02 * r;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        w.particles.add({r + x * h + jitter(rng), r + y * h + jitter(rng), r + z * h + jitter(rng)},
                        r * (0.9 + 0.1 * ((x + 2 * y + 3 * z) % 3) / 2.0), 2500, 1, 0);
  const Real side = n * h + 0.5 * r;
  auto plane = [&](Vec3 p, Vec3 nrm, Vec3 v) {
    Wall3 wall;
    wall.name = "wall";
    addPlane3(wall, p, nrm);
    wall.contact = springs(kn, 0.4, 2);
    wall.velocity = v;
    w.walls.push_back(wall);
  };
  plane({0, 0, 0}, {0, 0, 1}, {});
  plane({0, 0, 0}, {1, 0, 0}, {});
  plane({0, 0, 0}, {0, 1, 0}, {});
  plane({side, 0, 0}, {-1, 0, 0}, {});
  plane({0, side, 0}, {0, -1, 0}, {});
  plane({0, 0, side}, {0, 0, -1}, {0, 0, -0.2});
  w.settings.localDamping = 0.1;
  w.settings.gravity = {0, 0, -kG};
  return w;
}

TEST(Engine3Energy, DampedCompressionClosesTheLedgerWithinOnePercent) {
  World3 w = compression(7, 6);
  ASSERT_TRUE(initialize(w).empty());
  for (int s = 0; s < 6000; ++s) ASSERT_EQ(step(w) & kStepFailure, 0u);
  std::printf("[ ledger ] dt %.3e s, lid moved %.3e m\n", w.dt,
              length(w.walls.back().displacement));
  updateStrainEnergy(w);
  const EnergyLedger& E = w.energy;
  const Real scale = std::abs(E.wallWork) + std::abs(E.bodyWork) + std::abs(E.initial);
  std::printf(
      "[ ledger ] wall work %.4e J, body %.4e J, kinetic %.4e, strain %.4e, damping "
      "%.4e, friction %.4e; imbalance %.3e J = %.4f %% of the input; %zu contacts, %zu "
      "wall contacts\n",
      E.wallWork, E.bodyWork, E.kinetic, E.strain, E.damping, E.friction, E.imbalance(),
      100 * E.imbalance() / scale, w.contacts.size(), w.wallContacts.size());
  EXPECT_GT(E.wallWork, 0);
  // The lid did work that damping and friction took, both booked.
  EXPECT_GT(E.damping + E.friction, 0.5 * E.wallWork);
  EXPECT_GT(E.friction, 0);
  EXPECT_GT(E.strain, 0);
  EXPECT_LT(std::abs(E.imbalance()), 0.01 * scale);
}

TEST(Engine3Threads, OneAndTwoThreadsGiveTheSameBits) {
  auto runWith = [](int threads) {
    omp_set_num_threads(threads);
    World3 w = compression(11, 12);
    EXPECT_TRUE(initialize(w).empty());
    for (int s = 0; s < 1500; ++s) EXPECT_EQ(step(w) & kStepFailure, 0u);
    return w;
  };
  const int before = omp_get_max_threads();
  const World3 a = runWith(1), b = runWith(2);
  omp_set_num_threads(before);
  std::printf("[ threads ] %zu spheres, %zu contacts, %zu wall contacts after %lld steps\n",
              a.particles.size(), a.contacts.size(), a.wallContacts.size(),
              static_cast<long long>(a.stepCount));
  ASSERT_EQ(a.particles.size(), b.particles.size());
  EXPECT_GT(a.contacts.size(), a.particles.size());
  for (std::size_t p = 0; p < a.particles.size(); ++p) {
    ASSERT_EQ(a.particles.pos[p], b.particles.pos[p]) << p;
    ASSERT_EQ(a.particles.spin[p], b.particles.spin[p]) << p;
  }
  EXPECT_EQ(a.energy.kinetic, b.energy.kinetic);
  EXPECT_EQ(a.walls.back().load.force, b.walls.back().load.force);
}

/// The compression box with its lattice neighbours bonded: parallel bonds
/// along x, contact bonds along y (two bond stores, over 1024 bonds each:
/// several blocks), weak enough that some break under the moving lid.
World3 bondedCompression(std::uint64_t seed, int n) {
  World3 w = compression(seed, n);
  ParallelBond3::Params pb;
  pb.modulus = 6.4e7;  // kn_b A = 1e4 N/m at R = 1e-4 m
  pb.stiffnessRatio = 2;
  pb.tensileStrength = 1e4;
  pb.shearStrength = 1e4;
  ContactBond3::Params cb;
  cb.normalStiffness = 1e4;
  cb.stiffnessRatio = 2;
  cb.tensileStrength = 2e-4;
  cb.shearStrength = 2e-4;
  const BondKindId kind = w.bondKind("bonded");
  auto at = [n](int x, int y, int z) { return std::uint32_t((z * n + y) * n + x); };
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        if (x + 1 < n) w.addBond<ParallelBond3>(at(x, y, z), at(x + 1, y, z), pb, kind);
        if (y + 1 < n) w.addBond<ContactBond3>(at(x, y, z), at(x, y + 1, z), cb, kind);
      }
  return w;
}

TEST(Engine3Threads, BondedBoxOneAndTwoThreadsGiveTheSameBits) {
  auto runWith = [](int threads) {
    omp_set_num_threads(threads);
    World3 w = bondedCompression(5, 12);
    EXPECT_TRUE(initialize(w).empty());
    for (int s = 0; s < 800; ++s) EXPECT_EQ(step(w) & kStepFailure, 0u);
    return w;
  };
  const int before = omp_get_max_threads();
  const World3 a = runWith(1), b = runWith(2);
  omp_set_num_threads(before);
  std::size_t broken = 0;
  for (const auto& k : a.bondCounts.byKind) broken += k[static_cast<int>(BondStatus::Broken)];
  std::printf("[ threads ] %zu spheres, %zu contacts, %zu bonds broken after %lld steps\n",
              a.particles.size(), a.contacts.size(), broken, static_cast<long long>(a.stepCount));
  EXPECT_GT(broken, 0u);
  ASSERT_EQ(a.particles.size(), b.particles.size());
  for (std::size_t p = 0; p < a.particles.size(); ++p) {
    ASSERT_EQ(a.particles.pos[p], b.particles.pos[p]) << p;
    ASSERT_EQ(a.particles.spin[p], b.particles.spin[p]) << p;
  }
  EXPECT_EQ(a.energy.kinetic, b.energy.kinetic);
  EXPECT_EQ(a.energy.softening, b.energy.softening);
  EXPECT_EQ(a.walls.back().load.force, b.walls.back().load.force);
  EXPECT_EQ(a.walls.back().load.moment, b.walls.back().load.moment);
}

TEST(Engine3Grid, CellGridPairsEqualTheBruteForcePairs) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<Real> u(0, 1), rad(0.01, 0.03);
  std::vector<Vec3> pos;
  std::vector<Real> radius;
  for (int k = 0; k < 3000; ++k) {
    pos.push_back({u(rng), 0.5 * u(rng), 0.3 * u(rng)});
    radius.push_back(rad(rng));
  }
  CellGrid3 grid;
  std::vector<IndexPair> fast, slow;
  ASSERT_TRUE(grid.findPairs(pos, radius, 0.004, {}, fast));
  bruteForcePairs(std::span<const Vec3>(pos), radius, 0.004, slow);
  std::printf("[ grid ] %zu pairs from the cell grid, %zu from the brute-force search\n",
              fast.size(), slow.size());
  EXPECT_GT(slow.size(), 1000u);
  EXPECT_EQ(fast, slow);
  // particlesNear covers every centre in a box.
  std::vector<std::uint32_t> near;
  grid.particlesNear({0.2, 0.1, 0.1}, {0.4, 0.2, 0.2}, near);
  for (std::uint32_t p = 0; p < pos.size(); ++p) {
    const Vec3 x = pos[p];
    if (x.x >= 0.2 && x.x <= 0.4 && x.y >= 0.1 && x.y <= 0.2 && x.z >= 0.1 && x.z <= 0.2) {
      EXPECT_TRUE(std::binary_search(near.begin(), near.end(), p)) << p;
    }
  }
}

}  // namespace
}  // namespace debond
