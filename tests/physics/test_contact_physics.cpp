// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The unbonded engine against closed forms: contact duration of a linear
// spring, conservation in an elastic collision, Coulomb slip on a wall and on
// an incline, rolling without slip, the energy ledger of a damped granular
// compression, and blow-up detection.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "scenes/scenes.h"
#include "world/world.h"

namespace debond {
namespace {

constexpr Real kG = 9.81;

/// Two discs approaching head-on along x.
World collision(Real r1, Real r2, Real v1, Real v2, Real kn) {
  World w;
  w.group("disc");
  LinearContactParams law;
  law.normalStiffness = kn;
  law.stiffnessRatio = 1;
  law.friction = 0.5;
  w.setContactLawAll(law);
  w.particles.add({0, 0}, r1, 1000, 1, 0);
  w.particles.add({r1 + r2 + 1e-4, 0}, r2, 1000, 1, 0);
  w.particles.vel[0] = {v1, 0};
  w.particles.vel[1] = {v2, 0};
  return w;
}

TEST(LinearContact, ContactLastsHalfTheSpringPeriod) {
  const Real kn = 1e5;
  World w = collision(0.01, 0.015, 0.3, -0.2, kn);
  const Real m1 = w.particles.mass[0], m2 = w.particles.mass[1];
  const Real mEff = m1 * m2 / (m1 + m2);
  const Real period = 2 * kPi * std::sqrt(mEff / kn);
  w.settings.fixedTimeStep = period / 20000;
  ASSERT_TRUE(initialize(w).empty());
  const Real p0 = m1 * w.particles.vel[0].x + m2 * w.particles.vel[1].x;
  const Real e0 = 0.5 * m1 * lengthSq(w.particles.vel[0]) + 0.5 * m2 * lengthSq(w.particles.vel[1]);
  Real inContact = 0;
  bool touched = false;
  for (int k = 0; k < 400000; ++k) {
    step(w);
    const Real gap = length(w.particles.pos[1] - w.particles.pos[0]) - 0.025;
    if (gap < 0) {
      inContact += w.dt;
      touched = true;
    } else if (touched) {
      break;
    }
  }
  ASSERT_TRUE(touched);
  // Contact time of a linear spring is half its period.
  std::printf("measured: contact duration / half period - 1 = %.2e (step resolution 1e-4)\n",
              2 * inContact / period - 1);
  EXPECT_NEAR(2 * inContact / period, 1.0, 0.005);
  const Real p1 = m1 * w.particles.vel[0].x + m2 * w.particles.vel[1].x;
  const Real e1 = 0.5 * m1 * lengthSq(w.particles.vel[0]) + 0.5 * m2 * lengthSq(w.particles.vel[1]);
  std::printf("measured: momentum relative error %.2e, kinetic energy relative error %.2e\n",
              std::abs(p1 - p0) / std::abs(p0), std::abs(e1 / e0 - 1));
  EXPECT_NEAR(p1, p0, 1e-12 * std::abs(p0) + 1e-15);
  EXPECT_NEAR(e1 / e0, 1.0, 1e-6);
  // Momentum exchange of an elastic collision: v1' = ((m1-m2)v1 + 2 m2 v2)/(m1+m2).
  const Real v1Expected = ((m1 - m2) * 0.3 + 2 * m2 * -0.2) / (m1 + m2);
  EXPECT_NEAR(w.particles.vel[0].x, v1Expected, 1e-4 * std::abs(v1Expected));
}

/// A disc resting on a wall whose direction is `dir` (unit), gravity down.
World discOnWall(Real theta, Real mu, bool spinFixed) {
  World w;
  w.group("disc");
  LinearContactParams none;
  none.normalStiffness = 1e6;
  w.setContactLawAll(none);
  const Vec2 d{std::cos(theta), -std::sin(theta)};  // downhill to the right
  const Vec2 n{std::sin(theta), std::cos(theta)};   // wall normal, up
  Wall wall;
  wall.name = "floor";
  wall.points = {-2.0 * d, 2.0 * d};
  wall.contact.normalStiffness = 1e6;
  wall.contact.stiffnessRatio = 1;
  wall.contact.friction = mu;
  w.walls.push_back(wall);
  const Real r = 0.01;
  w.particles.add({}, r, 1000, 1, 0);
  const Real m = w.particles.mass[0];
  const Real overlap = m * kG * std::cos(theta) / 1e6;
  w.particles.pos[0] = (r - overlap) * n;
  if (spinFixed) w.particles.fixity[0] = kFixSpin;
  w.settings.gravity = {0, -kG};
  return w;
}

/// Start the disc in static equilibrium: the wall contact's shear spring
/// already carries the tangential load (capped at mu N), so no elastic
/// transient muddles the stick/slip threshold.
void presetStaticShear(World& w) {
  ASSERT_EQ(w.wallContacts.size(), 1u);
  const Real m = w.particles.mass[0];
  const Vec2 n = (1 / length(w.particles.pos[0])) * w.particles.pos[0];
  const Vec2 s = perp(n);
  const Real normal = -m * dot(w.settings.gravity, n);
  const Real limit = w.walls[0].contact.friction * normal;
  w.wallContacts.shear[0] = std::clamp(-m * dot(w.settings.gravity, s), -limit, limit);
}

/// Displacement along the slope after `seconds`.
Real slideAfter(World& w, Real theta, Real seconds) {
  const Vec2 d{std::cos(theta), -std::sin(theta)};
  const Vec2 x0 = w.particles.pos[0];
  while (w.time < seconds) step(w);
  return dot(w.particles.pos[0] - x0, d);
}

TEST(LinearContact, SlidesWhenTangentialForceReachesMuN) {
  // Horizontal wall, sideways body force T = m gx on a disc that cannot turn.
  const Real mu = 0.4;
  for (Real ratio : {0.99, 1.01}) {
    World w = discOnWall(0, mu, true);
    w.settings.gravity = {ratio * mu * kG, -kG};
    ASSERT_TRUE(initialize(w).empty());
    presetStaticShear(w);
    const Real x = slideAfter(w, 0, 0.5);
    const Real elastic = w.particles.mass[0] * kG * mu / 1e6;  // shear spring travel at mu N
    if (ratio < 1) {
      EXPECT_LT(std::abs(x), 3 * elastic) << "stuck below mu N";
    } else {
      // Sliding: x = (ratio - 1) mu g t^2 / 2 after the spring's short travel.
      const Real expected = 0.5 * (ratio - 1) * mu * kG * 0.25;
      EXPECT_GT(x, 10 * elastic);
      std::printf("measured: sliding at 1.01 mu N, travel error %.2e\n", x / expected - 1);
      EXPECT_NEAR(x, expected, 0.05 * expected);
    }
  }
}

TEST(LinearContact, InclineSticksBelowFrictionAngleAndSlidesAbove) {
  const Real mu = 0.5;
  const Real critical = std::atan(mu);
  for (Real theta : {critical - 0.03, critical + 0.03}) {
    World w = discOnWall(theta, mu, true);
    ASSERT_TRUE(initialize(w).empty());
    presetStaticShear(w);
    const Real s = slideAfter(w, theta, 0.4);
    const Real elastic = w.particles.mass[0] * kG / 1e6;
    if (theta < critical) {
      std::printf("measured: %.2f deg below atan(mu): travel %.2e m (spring travel %.2e m)\n",
                  (critical - theta) * 180 / kPi, s, elastic);
      EXPECT_LT(std::abs(s), 3 * elastic);
    } else {
      const Real a = kG * (std::sin(theta) - mu * std::cos(theta));
      std::printf("measured: above atan(mu): slide / (a t^2 / 2) - 1 = %.2e\n",
                  s / (0.5 * a * 0.16) - 1);
      EXPECT_NEAR(s, 0.5 * a * 0.16, 0.02 * 0.5 * a * 0.16);
    }
  }
}

TEST(LinearContact, DiscRollsDownInclineAtTwoThirdsGSinTheta) {
  const Real theta = 20 * kPi / 180;
  World w = discOnWall(theta, 1.0, false);
  ASSERT_TRUE(initialize(w).empty());
  const Real t = 0.5;
  const Real s = slideAfter(w, theta, t);
  const Real a = 2 * s / (w.time * w.time);
  std::printf("measured: rolling acceleration / (2/3 g sin theta) - 1 = %.2e\n",
              a / ((2.0 / 3.0) * kG * std::sin(theta)) - 1);
  EXPECT_NEAR(a / ((2.0 / 3.0) * kG * std::sin(theta)), 1.0, 0.01);
  // Rolling without slip: the spin matches the speed.
  EXPECT_NEAR(-w.particles.spin[0] * 0.01 / length(w.particles.vel[0]), 1.0, 0.01);
}

TEST(EnergyLedger, DampedGranularCompressionBalances) {
  World w = scenes::granularBox(900, 1e-6, 1.5e-6, 2500, 1e9, 0.5, 1.0, 11);
  ASSERT_TRUE(initialize(w).empty());
  for (int k = 0; k < 25000; ++k) {
    const std::uint32_t s = step(w);
    ASSERT_EQ(s & (kStepNaN | kStepEnergyBlowUp), 0u) << describeStatus(w, s);
  }
  updateStrainEnergy(w);
  const EnergyLedger& e = w.energy;
  ASSERT_GT(e.wallWork, 0);
  ASSERT_GT(e.strain, 0.05 * e.wallWork) << "the packing must be loaded, not just pushed";
  ASSERT_GT(e.damping, 0);
  ASSERT_GT(e.friction, 0);
  std::printf("measured: energy imbalance / wall work = %.2e\n", e.imbalance() / e.wallWork);
  EXPECT_LT(std::abs(e.imbalance()), 0.01 * e.wallWork)
      << "wall " << e.wallWork << " kinetic " << e.kinetic << " strain " << e.strain << " damping "
      << e.damping << " friction " << e.friction;
}

TEST(BlowUp, AbsurdFixedTimeStepStopsWithAMessage) {
  World w = collision(0.01, 0.01, 0.3, -0.3, 1e5);
  w.particles.pos[1] = {0.019, 0};  // overlapping from the start
  w.settings.fixedTimeStep = 1.0;   // far above the critical step 2 sqrt(m/k) ~ 2e-3 s
  const std::vector<std::string> problems = initialize(w);
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_NE(problems[0].find("world.time_step.fixed"), std::string::npos) << problems[0];
  // Forced past the check (the step itself set to 1 s): the blow-up is
  // detected and described.
  w.settings.fixedTimeStep = 0;
  ASSERT_TRUE(initialize(w).empty());
  w.dt = 1.0;
  const std::uint32_t s = run(w, 10000);
  EXPECT_TRUE(s & kStepFailure);
  EXPECT_LT(w.stepCount, 10000);
  const std::string msg = describeStatus(w, s);
  EXPECT_NE(msg.find("blew up at step"), std::string::npos) << msg;
  EXPECT_NE(msg.find("particle"), std::string::npos) << msg;
}

}  // namespace
}  // namespace debond
