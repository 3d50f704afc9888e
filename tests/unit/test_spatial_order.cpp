// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Re-sorting the particles along a Hilbert curve renumbers them: every pair
// (bond, contact, wall contact) must keep its particles and its history by
// tag, and a run that re-sorts must follow the one that does not (up to the
// rounding of force sums taken in another order).
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <utility>

#include "scenes/scenes.h"
#include "world/world.h"

namespace debond {
namespace {

using TagPair = std::pair<std::uint32_t, std::uint32_t>;

TagPair tagsOf(const World& w, std::uint32_t i, std::uint32_t j) {
  const std::uint32_t a = w.particles.tag[i], b = w.particles.tag[j];
  return {std::min(a, b), std::max(a, b)};
}

std::map<TagPair, Real> contactShearByTags(const World& w) {
  std::map<TagPair, Real> out;
  for (std::size_t c = 0; c < w.contacts.size(); ++c)
    out[tagsOf(w, w.contacts.pair[c].i, w.contacts.pair[c].j)] = w.contacts.shear[c];
  return out;
}

TEST(SpatialOrder, SortingKeepsEveryContactAndWallContactWithItsHistory) {
  World w = scenes::granularBox(3000, 1e-6, 1.5e-6, 2500, 1e9, 0.5, 2.0, 3);
  ASSERT_TRUE(initialize(w).empty());
  run(w, 3000);  // compressed: contacts with shear history and wall contacts exist
  const auto shear = contactShearByTags(w);
  std::map<std::pair<std::uint32_t, std::uint32_t>, Real> wallShear;
  for (std::size_t c = 0; c < w.wallContacts.size(); ++c)
    wallShear[{w.wallContacts.segment[c], w.particles.tag[w.wallContacts.particle[c]]}] =
        w.wallContacts.shear[c];
  std::map<std::uint32_t, Vec2> posByTag;
  for (std::size_t p = 0; p < w.particles.size(); ++p)
    posByTag[w.particles.tag[p]] = w.particles.pos[p];
  std::size_t nonzero = 0;
  for (const auto& [k, s] : shear) nonzero += s != 0;
  ASSERT_GT(nonzero, 100u);
  ASSERT_GT(wallShear.size(), 10u);

  sortAlongCurve(w);
  EXPECT_EQ(contactShearByTags(w), shear);
  for (std::size_t c = 0; c < w.contacts.size(); ++c)
    EXPECT_LT(w.contacts.pair[c].i, w.contacts.pair[c].j);
  std::map<std::pair<std::uint32_t, std::uint32_t>, Real> wallAfter;
  for (std::size_t c = 0; c < w.wallContacts.size(); ++c)
    wallAfter[{w.wallContacts.segment[c], w.particles.tag[w.wallContacts.particle[c]]}] =
        w.wallContacts.shear[c];
  EXPECT_EQ(wallAfter, wallShear);
  for (std::size_t p = 0; p < w.particles.size(); ++p) {
    EXPECT_EQ(w.particles.indexOf(w.particles.tag[p]), p);
    EXPECT_EQ(posByTag[w.particles.tag[p]], w.particles.pos[p]);
  }
  // The run goes on from the sorted state.
  EXPECT_EQ(run(w, 50) & (kStepNaN | kStepEnergyBlowUp), 0u);
}

TEST(SpatialOrder, SortingKeepsEveryBondWithItsEndsAndState) {
  World w = scenes::bondedStrip(3000, 1e-6, 1.5e-6, 2540, 0.5, 1);
  ASSERT_TRUE(initialize(w).empty());
  run(w, 200);
  std::map<TagPair, Real> normal;
  forEachStore(w.bonds, [&](const auto& store) {
    for (std::size_t b = 0; b < store.size(); ++b) {
      // Stored tags and current indices agree, before and after.
      EXPECT_EQ(w.particles.tag[store.i[b]], store.tagI[b]);
      normal[{store.tagI[b], store.tagJ[b]}] = store.state[b].normal;
    }
  });
  ASSERT_GT(normal.size(), 5000u);
  sortAlongCurve(w);
  std::size_t seen = 0;
  forEachStore(w.bonds, [&](const auto& store) {
    for (std::size_t b = 0; b < store.size(); ++b) {
      EXPECT_EQ(w.particles.tag[store.i[b]], store.tagI[b]);
      EXPECT_EQ(w.particles.tag[store.j[b]], store.tagJ[b]);
      EXPECT_EQ((normal[{store.tagI[b], store.tagJ[b]}]), store.state[b].normal);
      ++seen;
    }
  });
  EXPECT_EQ(seen, normal.size());
}

TEST(SpatialOrder, ARunThatResortsFollowsTheRunThatDoesNot) {
  const World scene = scenes::bondedStrip(3000, 1e-6, 1.5e-6, 2540, 0.5, 1);
  World plain = scene, sorted = scene;
  sorted.settings.sortInterval = 1;  // and re-sort at every rebuild
  ASSERT_TRUE(initialize(plain).empty());
  ASSERT_TRUE(initialize(sorted).empty());
  for (int k = 0; k < 15; ++k) {  // a rebuild (and a re-sort) every 100 steps
    run(plain, 100);
    run(sorted, 100);
    plain.needsRebuild = sorted.needsRebuild = true;
  }
  std::printf("%lld rebuilds, each with a re-sort\n", static_cast<long long>(sorted.rebuildCount));
  ASSERT_GE(sorted.rebuildCount, 15);
  // Same motion by tag, to the rounding of sums taken in another order.
  Real maxDiff = 0;
  for (std::size_t p = 0; p < plain.particles.size(); ++p) {
    const std::uint32_t tag = plain.particles.tag[p];
    const Vec2 a = plain.particles.pos[p];
    const Vec2 b = sorted.particles.pos[sorted.particles.indexOf(tag)];
    maxDiff = std::max(maxDiff, length(a - b));
  }
  std::printf("max position difference %.3e m (radius 1.25e-6 m)\n", maxDiff);
  EXPECT_LT(maxDiff, 1e-9 * 1.25e-6);
  ASSERT_GT(plain.energy.fixityWork, 0);
  EXPECT_NEAR(sorted.energy.fixityWork, plain.energy.fixityWork, 1e-9 * plain.energy.fixityWork);
}

}  // namespace
}  // namespace debond
