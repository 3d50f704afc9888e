// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// What stops a run that cannot give a meaningful result: a fixed time step
// above the leapfrog's critical step 2 sqrt(m/k) (refused at initialisation,
// a failure bit when the interactions stiffen later), and a particle flung
// absurdly far (a blow-up, caught before the cell grid overflows).
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "scenes/scenes.h"
#include "world/world.h"

namespace debond {
namespace {

World strip(Real fixedDt) {
  World w = scenes::bondedStrip(300, 1e-6, 1.5e-6, 2540, 0.5, 1);
  w.settings.fixedTimeStep = fixedDt;
  return w;
}

bool mentions(const std::vector<std::string>& problems, const std::string& word) {
  for (const auto& p : problems)
    if (p.find(word) != std::string::npos) return true;
  return false;
}

TEST(TimeStepGuard, CriticalStepIsTwiceTheRootOfMassOverStiffness) {
  // Two equal discs joined by one contact bond, nothing else: k = kn + ks on
  // each disc (translation); the rotational term is smaller here.
  World w;
  w.group("default");
  LinearContactParams law;
  law.normalStiffness = 1e6;
  w.setContactLawAll(law);
  w.particles.add({0, 0}, 1e-3, 2500, 1, 0);
  w.particles.add({2e-3, 0}, 1e-3, 2500, 1, 0);
  ASSERT_TRUE(initialize(w).empty());
  const Real m = w.particles.mass[0];
  const Real k = w.contacts.kn[0] + w.contacts.ks[0];
  const Real rotational = std::sqrt(w.particles.inertia[0] / (w.contacts.ks[0] * 1e-3 * 1e-3));
  EXPECT_DOUBLE_EQ(criticalTimeStep(w), 2 * std::min(std::sqrt(m / k), rotational));
  EXPECT_DOUBLE_EQ(estimateTimeStep(w), 0.5 * criticalTimeStep(w));
}

TEST(TimeStepGuard, FixedStepAboveTheCriticalStepIsRefusedAtInitialisation) {
  World probe = strip(0);
  ASSERT_TRUE(initialize(probe).empty());
  const Real estimate = probe.dtEstimate;
  const Real limit = criticalTimeStep(probe);
  ASSERT_DOUBLE_EQ(limit, 2 * estimate);

  World far = strip(1e-3);
  EXPECT_TRUE(mentions(initialize(far), "world.time_step.fixed"));
  World justAbove = strip(1.01 * limit);
  EXPECT_TRUE(mentions(initialize(justAbove), "stability limit"));

  // Between the estimate and the limit: accepted, with the warning bit only.
  World warned = strip(1.5 * estimate);
  ASSERT_TRUE(initialize(warned).empty());
  const std::uint32_t s = step(warned);
  EXPECT_TRUE(s & kStepDtAboveEstimate);
  EXPECT_FALSE(s & kStepFailure);
}

TEST(TimeStepGuard, FixedStepBeyondTheLimitAfterARebuildFailsTheRun) {
  World probe = strip(0);
  ASSERT_TRUE(initialize(probe).empty());
  World w = strip(0.9 * criticalTimeStep(probe));
  ASSERT_TRUE(initialize(w).empty());
  EXPECT_FALSE(run(w, 20) & kStepFailure);
  // The bonds stiffen 100 times (as contacts crowd in a compaction): the
  // next rebuild finds the fixed step beyond the new limit.
  forEachStore(w.bonds, [](auto& store) {
    for (auto& c : store.coeffs) {
      c.kn *= 100;
      c.ks *= 100;
    }
  });
  w.needsRebuild = true;
  const std::uint32_t s = run(w, 20);
  EXPECT_TRUE(s & kStepDtUnstable);
  EXPECT_NE(describeStatus(w, s).find("world.time_step.fixed"), std::string::npos);
}

// A particle thrown off at an absurd speed: the step that takes it beyond
// 1e6 times the specimen's size reports a blow-up naming it, before the cell
// grid or a picture sees the coordinates.
TEST(RunawayGuard, AParticleFlungFarAwayIsABlowUpNamingIt) {
  World w = scenes::granularBox(200, 1e-6, 1.5e-6, 2500, 1e9, 0.5, 0.0, 3);
  ASSERT_TRUE(initialize(w).empty());
  ASSERT_FALSE(run(w, 10) & kStepFailure);
  const std::uint32_t thrown = 17;
  w.particles.vel[w.particles.indexOf(thrown)] = {1e12 / w.dt, 0};  // 1e12 m in a step
  const auto started = std::chrono::steady_clock::now();
  const std::uint32_t s = run(w, 100);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count(), 5.0);
  EXPECT_TRUE(s & kStepRunaway);
  const std::string why = describeStatus(w, s);
  EXPECT_NE(why.find("particle tag 17 "), std::string::npos) << why;
  EXPECT_NE(why.find("blew up"), std::string::npos) << why;

  // Moved there by hand (no step saw it go): the next step says so too.
  World v = scenes::granularBox(200, 1e-6, 1.5e-6, 2500, 1e9, 0.5, 0.0, 3);
  ASSERT_TRUE(initialize(v).empty());
  ASSERT_FALSE(run(v, 5) & kStepFailure);
  v.particles.pos[v.particles.indexOf(thrown)] = {3e250, -1e300};
  EXPECT_TRUE(run(v, 3) & kStepRunaway);
}

// The cell grid over a blown-up specimen: an extent of 1e300 m gets a few
// large cells instead of a cell count that overflows; coordinates that are
// not finite make no grid at all. Either way it returns at once.
TEST(RunawayGuard, CellGridSurvivesAbsurdAndNonFiniteExtents) {
  std::vector<Vec2> pos = {{0, 0}, {1.5e-6, 0}, {1e300, -1e300}, {5e-6, 0}};
  const std::vector<Real> radius(pos.size(), 1e-6);
  CellGrid grid;
  std::vector<IndexPair> pairs;
  EXPECT_TRUE(grid.findPairs(pos, radius, 0.1e-6, {}, pairs));
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0], (IndexPair{0, 1}));
  std::vector<std::uint32_t> near;
  grid.particlesNear({-1e-6, -1e-6}, {1e-6, 1e-6}, near);
  EXPECT_NE(std::find(near.begin(), near.end(), 0u), near.end());
  pos[2] = {-1.7e308, 0};  // finite, but the extent is not
  pos[3] = {1.7e308, 0};
  EXPECT_FALSE(grid.findPairs(pos, radius, 0.1e-6, {}, pairs));
  EXPECT_TRUE(pairs.empty());
  pos[2] = {std::numeric_limits<Real>::quiet_NaN(), 0};
  EXPECT_FALSE(grid.findPairs(pos, radius, 0.1e-6, {}, pairs));
  pos[2] = {0, std::numeric_limits<Real>::infinity()};
  EXPECT_FALSE(grid.findPairs(pos, radius, 0.1e-6, {}, pairs));
}

}  // namespace
}  // namespace debond
