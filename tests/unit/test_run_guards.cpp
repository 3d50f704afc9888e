// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// What stops a run that cannot give a meaningful result: a fixed time step
// above the leapfrog's critical step 2 sqrt(m/k) (refused at initialisation,
// a failure bit when the interactions stiffen later).
#include <gtest/gtest.h>

#include <cmath>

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
  const Real rotational = std::sqrt(w.particles.inertia[0] /
                                    (w.contacts.ks[0] * 1e-3 * 1e-3));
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

}  // namespace
}  // namespace debond
