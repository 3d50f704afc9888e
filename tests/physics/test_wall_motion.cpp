// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Prescribed motion in time: a wall and a boundary driven by velocity
// tables move by the table's integral (closed form), a servo platen on an
// elastic disc settles on its target force, and the energy ledger closes
// while the velocities vary.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "scenes/scenes.h"
#include "world/world.h"

namespace debond {
namespace {

/// Ramp up, hold, turn, hold: [t (s), vx, vy (m/s)].
const std::vector<VelocityPoint> kTable = {
    {0, {0, 0}}, {1e-3, {0, -0.01}}, {2e-3, {0, -0.01}}, {2.5e-3, {0.004, 0}}};

/// Closed-form displacement of kTable from 0 to t (t >= 0), piece by piece.
Vec2 tableIntegral(Real t) {
  Vec2 d;
  const Real a = std::min(t, 1e-3);  // ramp 0 -> -0.01 in y
  d.y -= 0.5 * (0.01 / 1e-3) * a * a;
  if (t > 1e-3) d.y -= 0.01 * (std::min(t, 2e-3) - 1e-3);  // hold
  if (t > 2e-3) {  // y: -0.01 -> 0, x: 0 -> 0.004 over 0.5 ms
    const Real s = std::min(t, 2.5e-3) - 2e-3;
    d.y -= 0.01 * s - 0.5 * (0.01 / 0.5e-3) * s * s;
    d.x += 0.5 * (0.004 / 0.5e-3) * s * s;
  }
  if (t > 2.5e-3) d.x += 0.004 * (t - 2.5e-3);  // constant after the last point
  return d;
}

TEST(WallMotion, ATableMovesAWallAndABoundaryByTheIntegralOfTheTable) {
  World w;
  w.group("disc");
  LinearContactParams law;
  law.normalStiffness = 1e6;
  w.setContactLawAll(law);
  w.particles.add({0, 0}, 1e-3, 1000, 1, 0);  // driven by the table
  w.particles.fixity[0] = kFixVx | kFixVy;
  w.boundaryMotions.push_back({{0}, kTable, true, true});
  Wall wall;
  wall.name = "table";
  wall.points = {{1, 1}, {2, 1}};  // far from the disc
  wall.velocityTable = kTable;
  wall.contact.normalStiffness = 1e6;
  w.walls.push_back(wall);
  w.settings.fixedTimeStep = 0.7e-6;  // steps that do not fall on the table's times
  ASSERT_TRUE(initialize(w).empty());
  while (w.time < 3.2e-3) step(w);
  const Vec2 expected = tableIntegral(w.time);
  std::printf("after %.6f ms: wall (%.9e, %.9e) m, closed form (%.9e, %.9e) m\n", w.time * 1e3,
              w.walls[0].displacement.x, w.walls[0].displacement.y, expected.x, expected.y);
  EXPECT_NEAR(w.walls[0].displacement.x, expected.x, 1e-10 * std::abs(expected.y));
  EXPECT_NEAR(w.walls[0].displacement.y, expected.y, 1e-10 * std::abs(expected.y));
  EXPECT_NEAR(w.particles.pos[0].x, expected.x, 1e-10 * std::abs(expected.y));
  EXPECT_NEAR(w.particles.pos[0].y, expected.y, 1e-10 * std::abs(expected.y));
  // The velocity after the last point is the last point's.
  EXPECT_NEAR(w.walls[0].velocity.x, 0.004, 1e-12);
  EXPECT_NEAR(w.walls[0].velocity.y, 0, 1e-12);
}

/// A disc of radius R on a bottom platen; a top platen kGap above it.
World platens(Real kn) {
  World w;
  w.group("disc");
  LinearContactParams law;
  law.normalStiffness = kn;
  w.setContactLawAll(law);
  w.settings.localDamping = 0.7;
  constexpr Real r = 1e-3, gap = 2e-6;
  w.particles.add({0, 0}, r, 1000, 1, 0);
  for (const Real y : {-r, r + gap}) {
    Wall wall;
    wall.name = y < 0 ? "bottom" : "top";
    wall.points = {{-2 * r, y}, {2 * r, y}};
    wall.contact.normalStiffness = kn;
    wall.contact.friction = 0.3;
    w.walls.push_back(wall);
  }
  return w;
}

TEST(WallMotion, AServoPlatenOnAnElasticDiscReachesItsTargetForce) {
  const Real kn = 1e6, target = 10;  // overlaps of 10 um at each platen
  World w = platens(kn);
  WallServo& servo = w.walls[1].servo;
  servo.enabled = true;
  servo.direction = {0, -1};
  servo.target = target;
  // Time constant 1 / (gain kn/2) = 12.5 ms: fifty periods of the disc.
  servo.gain = 1.6e-4;
  servo.maxSpeed = 1e-3;
  ASSERT_TRUE(initialize(w).empty());
  while (w.time < 0.15) {
    const std::uint32_t s = step(w);
    ASSERT_EQ(s & (kStepNaN | kStepEnergyBlowUp), 0u) << describeStatus(w, s);
  }
  const Real top = w.walls[1].force.y, bottom = -w.walls[0].force.y;
  std::printf("servo platen %.6f N, bottom platen %.6f N (target %g N)\n", top, bottom, target);
  EXPECT_NEAR(top / target, 1, 0.01);
  EXPECT_NEAR(bottom / target, 1, 0.01);
  // Where the force is the target the platen's travel is the gap plus two
  // overlaps of target / kn (closed form of the two springs in series).
  EXPECT_NEAR(-w.walls[1].displacement.y, 2e-6 + 2 * target / kn, 0.01 * 2 * target / kn);
  updateStrainEnergy(w);
  const EnergyLedger& e = w.energy;
  ASSERT_GT(e.wallWork, 0);
  EXPECT_LT(std::abs(e.imbalance()), 0.01 * e.wallWork)
      << "wall " << e.wallWork << " strain " << e.strain << " damping " << e.damping;
}

TEST(WallMotion, EnergyBalanceClosesWithTableDrivenWalls) {
  World w = scenes::granularBox(900, 1e-6, 1.5e-6, 2500, 1e9, 0.5, 1.0, 11);
  ASSERT_TRUE(initialize(w).empty());
  // Each wall: its constant velocity reached over 2000 steps, held, and
  // brought back to rest at 20000 steps.
  const Real t1 = 2000 * w.dt, t2 = 18000 * w.dt, t3 = 20000 * w.dt;
  for (Wall& wall : w.walls) {
    const Vec2 v = wall.velocity;
    wall.velocityTable = {{0, {}}, {t1, v}, {t2, v}, {t3, {}}};
    wall.velocity = {};
  }
  for (int k = 0; k < 25000; ++k) {
    const std::uint32_t s = step(w);
    ASSERT_EQ(s & (kStepNaN | kStepEnergyBlowUp), 0u) << describeStatus(w, s);
  }
  updateStrainEnergy(w);
  const EnergyLedger& e = w.energy;
  ASSERT_GT(e.wallWork, 0);
  ASSERT_GT(e.strain, 0.05 * e.wallWork) << "the packing must be loaded, not just pushed";
  std::printf("measured: energy imbalance / wall work = %.2e\n", e.imbalance() / e.wallWork);
  EXPECT_LT(std::abs(e.imbalance()), 0.01 * e.wallWork)
      << "wall " << e.wallWork << " kinetic " << e.kinetic << " strain " << e.strain << " damping "
      << e.damping << " friction " << e.friction;
}

}  // namespace
}  // namespace debond
