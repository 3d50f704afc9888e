// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The microbond test at coarse resolution (docs/virtual-tests.md section 6): the
// cutting force rises from zero, damage starts in the matrix or at the
// interface and never in the fibre, the held fibre end carries the
// reaction to the cutting force once the system is quasi-static, the energy
// balance closes, and the sign of the vise angle decides which end of the
// blade face touches the droplet first.
#include <gtest/gtest.h>

#include <cmath>

#include "report/world_report.h"
#include "scenario/parse.h"
#include "setup/build_world.h"

#ifndef DEBOND_TEST_RUNS_DIR
#error "DEBOND_TEST_RUNS_DIR must point at tests/runs"
#endif

namespace debond {
namespace {

BuildResult coarse(std::vector<std::string> overrides = {}) {
  const ParseResult parsed =
      parseScenario(std::string(DEBOND_TEST_RUNS_DIR) + "/microbond-coarse.toml", overrides);
  EXPECT_TRUE(parsed.scenario.has_value());
  BuildResult b = buildWorld(*parsed.scenario);
  EXPECT_TRUE(b.errors.empty()) << (b.errors.empty() ? "" : b.errors.front());
  return b;
}

int kindOf(const World& w, const std::string& name) {
  for (std::size_t k = 0; k < w.bondKindNames.size(); ++k)
    if (w.bondKindNames[k] == name) return int(k);
  return -1;
}

std::uint64_t damaged(const World& w, int kind) {
  if (kind < 0 || std::size_t(kind) >= w.bondCounts.byKind.size()) return 0;
  const auto& c = w.bondCounts.byKind[std::size_t(kind)];
  return c[1] + c[2];
}

/// x force that the held fibre end exerts on the specimen: minus what the
/// rest of the specimen pushes on the held particles.
Real heldReaction(const World& w, const Loading& load) {
  Real f = 0;
  for (std::uint32_t tag : load.held) {
    const std::uint32_t p = w.particles.indexOf(tag);
    if (w.particles.fixity[p] & kFixVx) f -= w.particles.force[p].x;
  }
  return f;
}

TEST(Microbond, CuttingForceRisesAndDamageStartsOutsideTheFibre) {
  BuildResult b = coarse();
  World& w = b.world;
  const Loading& load = b.loading;
  ASSERT_GE(load.bladeWall, 0);
  std::vector<Vec2> start(w.particles.size());
  for (std::size_t p = 0; p < w.particles.size(); ++p)
    start[w.particles.tag[p]] = w.particles.pos[p];
  const int fibre = kindOf(w, "fibre"), matrix = kindOf(w, "matrix"),
            interface = kindOf(w, "interface");
  ASSERT_GE(fibre, 0);
  EXPECT_EQ(loadingForce(w, load).x, 0);
  bool firstDamageSeen = false;
  Real forceAt2um = 0, forceAt4um = 0;
  Real reactionSum = 0, cutSum = 0;
  while (loadingDisplacement(w, load, start) < 6e-6) {
    const std::uint32_t s = step(w);
    ASSERT_EQ(s & (kStepNaN | kStepEnergyBlowUp), 0u) << describeStatus(w, s);
    if (!firstDamageSeen && damaged(w, matrix) + damaged(w, interface) + damaged(w, fibre) > 0) {
      firstDamageSeen = true;
      EXPECT_EQ(damaged(w, fibre), 0u) << "the first bonds to yield must not be in the fibre";
    }
    const Real d = loadingDisplacement(w, load, start);
    const Real cut = loadingForce(w, load).x;
    if (forceAt2um == 0 && d >= 2e-6) forceAt2um = cut;
    if (forceAt4um == 0 && d >= 4e-6) forceAt4um = cut;
    if (d >= 3e-6) {
      reactionSum += heldReaction(w, load);
      cutSum += cut;
    }
  }
  EXPECT_TRUE(firstDamageSeen);
  EXPECT_GT(forceAt2um, 0);
  EXPECT_GT(forceAt4um, forceAt2um) << "the force rises while the blade cuts in";
  EXPECT_EQ(damaged(w, fibre), 0u);
  // Quasi-static: the held end carries the cutting force (time averages over
  // the last half of the travel, where the blade is well engaged).
  ASSERT_GT(cutSum, 0);
  EXPECT_NEAR(reactionSum / cutSum, -1.0, 0.05) << "held-end reaction / cutting force";
  // Energy balance within 2 % of the work put in.
  updateStrainEnergy(w);
  EXPECT_GT(w.energy.input(), 0);
  EXPECT_LT(std::abs(w.energy.imbalance()), 0.02 * w.energy.input());
}

/// Height above the blade tip of the first disc-wall contact with the blade.
Real firstContactHeight(const std::string& style) {
  BuildResult b = coarse({"blade.style=" + style, "blade.face_angle_deg=30"});
  World& w = b.world;
  const Wall* blade = &w.walls[std::size_t(b.loading.bladeWall)];
  for (int k = 0; k < 200000; ++k) {
    step(w);
    blade = &w.walls[std::size_t(b.loading.bladeWall)];
    if (blade->force.x == 0) continue;
    // The disc touching the blade: the wall contact with an overlap.
    for (std::size_t c = 0; c < w.wallContacts.size(); ++c) {
      const std::uint32_t p = w.wallContacts.particle[c];
      const SegmentRef& seg = w.segments[w.wallContacts.segment[c]];
      if (seg.wall != std::uint32_t(b.loading.bladeWall)) continue;
      Real t;
      const Vec2 x = closestOnSegment(blade->vertex(seg.first), blade->vertex(seg.first + 1),
                                      w.particles.pos[p], t);
      if (length(w.particles.pos[p] - x) < w.particles.radius[p]) return x.y - blade->vertex(1).y;
    }
  }
  return -1;
}

TEST(Microbond, VerticalViseTouchesWithItsTipInclinedWithItsTop) {
  const Real vertical = firstContactHeight("vertical");
  const Real inclined = firstContactHeight("inclined");
  EXPECT_GE(vertical, 0);
  EXPECT_LT(vertical, 5e-6) << "vertical vise: the tip leads";
  // A face leaning over the droplet by 30 degrees first meets the elliptical
  // surface where its slope matches the face: about 40 um above the tip.
  EXPECT_GT(inclined, 20e-6) << "inclined vise: the upper part of the face leads";
}

}  // namespace
}  // namespace debond
