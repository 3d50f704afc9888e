// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Groups by region (first rule wins), selections, contact search against
// brute force, coordination, porosity, and the fabric tensor of known sets of
// normals.
#include <gtest/gtest.h>

#include <cmath>

#include "specimen/groups.h"

namespace debond {
namespace {

TEST(Groups, FirstMatchingRuleWinsAndDefaultGroupElsewhere) {
  const std::vector<Vec2> pos = {{1, 1}, {5, 1}, {5, 5}, {9, 9}};
  const std::vector<GroupRule> rules = {
      {1, Region::rectangle({0, 0}, {6, 2})},  // fibre
      {2, Region::ellipse({5, 3}, {3, 3})},    // matrix (also covers (5, 1))
  };
  const auto g = assignGroups(pos, rules, 7);
  EXPECT_EQ(g, (std::vector<std::int32_t>{1, 1, 2, 7}));
  EXPECT_EQ(selectInside(pos, Region::rectangle({4, 0}, {10, 10})),
            (std::vector<std::uint32_t>{1, 2, 3}));
}

TEST(Groups, ContactSearchMatchesBruteForce) {
  std::vector<Vec2> pos;
  std::vector<Real> radius;
  std::uint64_t state = 12345;
  auto next = [&] {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    return static_cast<Real>(state >> 11) * 0x1.0p-53;
  };
  for (int k = 0; k < 400; ++k) {
    pos.push_back({40 * next(), 30 * next()});
    radius.push_back(0.5 + next());
  }
  const Real tol = 0.1;
  const auto found = findContacts(pos, radius, tol);
  std::size_t expected = 0;
  for (std::size_t i = 0; i < pos.size(); ++i) {
    for (std::size_t j = i + 1; j < pos.size(); ++j) {
      expected += length(pos[j] - pos[i]) - radius[i] - radius[j] < tol;
    }
  }
  EXPECT_EQ(found.size(), expected);
  for (std::size_t k = 1; k < found.size(); ++k) {
    EXPECT_TRUE(found[k - 1].i < found[k].i ||
                (found[k - 1].i == found[k].i && found[k - 1].j < found[k].j));
  }
  const auto count = contactCounts(pos.size(), found);
  std::size_t sum = 0;
  for (auto c : count) sum += c;
  EXPECT_EQ(sum, 2 * found.size());
  EXPECT_DOUBLE_EQ(meanCoordination(pos.size(), found), 2.0 * found.size() / pos.size());
}

TEST(Groups, FabricOfIsotropicAndAlignedNormals) {
  // Six discs around one: normals every 60 degrees, an isotropic star.
  std::vector<Vec2> pos = {{0, 0}};
  std::vector<Real> radius = {1};
  for (int k = 0; k < 6; ++k) {
    pos.push_back({2 * std::cos(k * kPi / 3), 2 * std::sin(k * kPi / 3)});
    radius.push_back(1);
  }
  std::vector<ContactPair> star;
  for (std::uint32_t k = 1; k <= 6; ++k) star.push_back({0, k, 0});
  const Fabric iso = fabricTensor(pos, star);
  EXPECT_NEAR(iso.f11, 0.5, 1e-12);
  EXPECT_NEAR(iso.f22, 0.5, 1e-12);
  EXPECT_NEAR(iso.anisotropy, 0, 1e-12);
  // Only the contacts along x: all normals parallel, a = 2.
  const std::vector<ContactPair> row = {{0, 1, 0}, {0, 4, 0}};
  const Fabric aligned = fabricTensor(pos, row);
  EXPECT_NEAR(aligned.anisotropy, 2, 1e-12);
  EXPECT_NEAR(aligned.majorAngle, 0, 1e-12);
  // E(theta) ~ 1 + a cos 2 theta sampled finely gives back a.
  std::vector<Vec2> p2 = {{0, 0}};
  std::vector<ContactPair> c2;
  const Real a = 0.3;
  for (int k = 0; k < 3600; ++k) {
    const Real t = 2 * kPi * (k + 0.5) / 3600;
    const int copies = static_cast<int>(std::lround(100 * (1 + a * std::cos(2 * (t - 0.4)))));
    for (int c = 0; c < copies; ++c) c2.push_back({0, static_cast<std::uint32_t>(p2.size()), 0});
    p2.push_back({std::cos(t), std::sin(t)});
  }
  const Fabric f = fabricTensor(p2, c2);
  EXPECT_NEAR(f.anisotropy, a, 2e-3);
  EXPECT_NEAR(f.majorAngle, 0.4, 1e-2);
}

TEST(Groups, PorosityOfDiscsInABox) {
  const std::vector<Real> radius = {1, 1, 1, 1};
  EXPECT_NEAR(porosity(radius, 16), 1 - kPi / 4, 1e-15);
}

}  // namespace
}  // namespace debond
