// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Regions: exact areas of the primitives and of composed regions against
// closed forms, signed distances against brute force on the boundary, and
// the disc-inside test that the packer relies on.
#include <gtest/gtest.h>

#include <cmath>

#include "specimen/region.h"

namespace debond {
namespace {

// The microbond specimen of docs/virtual-tests.md section 6 (unit: um).
constexpr Real kFibreRadius = 14.17;
constexpr Real kSemiX = 183.35;
constexpr Real kSemiY = 143.3;

Region microbond() {
  return Region::rectangle({-333.35, 0}, {233.35, kFibreRadius}) |
         Region::halfEllipse({0, 0}, {kSemiX, kSemiY}, Axis::Y, 0);
}

// Area of the part of an ellipse with y >= c (closed form via the unit disc).
Real capArea(Real a, Real b, Real c) {
  const Real u = c / b;
  return a * b * (std::acos(u) - u * std::sqrt(1 - u * u));
}

TEST(Region, PrimitiveAreasAreExact) {
  EXPECT_DOUBLE_EQ(Region::rectangle({-1, 2}, {3, 5}).area(), 12.0);
  EXPECT_DOUBLE_EQ(Region::ellipse({1, 1}, {3, 2}).area(), kPi * 6);
  EXPECT_NEAR(Region::halfEllipse({0, 0}, {3, 2}, Axis::Y, 0).area(), kPi * 3, 1e-12);
  EXPECT_NEAR(Region::halfEllipse({0, 0}, {3, 2}, Axis::X, 1.5, Keep::Below).area(),
              kPi * 6 - capArea(2, 3, 1.5), 1e-12);
}

TEST(Region, UnionOfFibreAndDropletAreaMatchesClosedForm) {
  // Strip plus the cap of the droplet above the strip (the strip spans the droplet in x).
  const Real exact = (333.35 + 233.35) * kFibreRadius + capArea(kSemiX, kSemiY, kFibreRadius);
  EXPECT_NEAR(microbond().area() / exact, 1.0, 1e-6);
}

TEST(Region, DifferenceAreaMatchesClosedForm) {
  const Region plate = Region::rectangle({0, 0}, {10, 6}) - Region::ellipse({5, 3}, {2, 1});
  EXPECT_NEAR(plate.area() / (60 - 2 * kPi), 1.0, 1e-6);
  // Eroded by 0.5: the rectangle shrinks to 9 x 5, the hole grows by Steiner's
  // formula A + P d + pi d^2 (Ramanujan's perimeter, relative error ~1e-6).
  const Real perimeter = kPi * (9 - std::sqrt(35.0));
  const Real hole = 2 * kPi + 0.5 * perimeter + 0.25 * kPi;
  EXPECT_NEAR(plate.areaDeeperThan(0.5) / (45 - hole), 1.0, 1e-5);
  // Disjoint parts add exactly.
  const Region two = Region::rectangle({0, 0}, {1, 1}) | Region::rectangle({2, 0}, {3, 2});
  EXPECT_DOUBLE_EQ(two.area(), 3.0);
}

TEST(Region, ErodedRectangleArea) {
  const Region r = Region::rectangle({0, 0}, {10, 6});
  EXPECT_NEAR(r.areaDeeperThan(1) / (8.0 * 4.0), 1.0, 1e-5);
}

TEST(Region, EllipseDistanceMatchesBruteForce) {
  const Vec2 c{1, -2};
  const Vec2 e{5, 2};
  for (const Vec2 p :
       {Vec2{0, 0}, Vec2{7, 1}, Vec2{1, -2}, Vec2{3, -1.5}, Vec2{-9, 4}, Vec2{1, 0.5}}) {
    Real best = 1e300;
    for (int k = 0; k < 200000; ++k) {
      const Real t = 2 * kPi * k / 200000;
      best = std::min(best, length(p - (c + Vec2{e.x * std::cos(t), e.y * std::sin(t)})));
    }
    const Real inside =
        ((p.x - c.x) / e.x) * ((p.x - c.x) / e.x) + ((p.y - c.y) / e.y) * ((p.y - c.y) / e.y) < 1;
    EXPECT_NEAR(ellipseSignedDistance(p, c, e), inside ? -best : best, 1e-6) << p.x << "," << p.y;
  }
}

TEST(Region, SignedDistanceIsALowerBoundAndExactOnPrimitives) {
  const Region r = Region::rectangle({0, 0}, {4, 2});
  EXPECT_DOUBLE_EQ(r.signedDistance({1, 1}), -1.0);
  EXPECT_DOUBLE_EQ(r.signedDistance({5, 1}), 1.0);
  EXPECT_DOUBLE_EQ(r.signedDistance({7, 6}), 5.0);
  // The limited evaluation keeps the sign and never exceeds the truth.
  const Region m = microbond();
  for (const Vec2 p : {Vec2{0, 70}, Vec2{-300, 7}, Vec2{150, 100}, Vec2{0, 200}, Vec2{190, 5}}) {
    const Real exact = m.signedDistance(p);
    const Real limited = m.signedDistance(p, 1.0);
    EXPECT_EQ(exact < 0, limited < 0);
    EXPECT_LE(std::abs(limited), std::abs(exact) + 1e-12);
    if (std::abs(exact) < 1.0) {
      EXPECT_DOUBLE_EQ(limited, exact);
    }
  }
}

TEST(Region, ContainsDiscWithMargin) {
  const Region m = microbond();
  EXPECT_TRUE(m.contains({-320, 7}, 7));
  EXPECT_FALSE(m.contains({-320, 7}, 7.2));
  EXPECT_TRUE(m.contains({0, 143.3 - 1.5}, 1.4));
  EXPECT_FALSE(m.contains({0, 143.3 - 1.5}, 1.6));
  EXPECT_FALSE(m.contains({250, 5}));
  const Box b = m.bounds();
  EXPECT_DOUBLE_EQ(b.lo.x, -333.35);
  EXPECT_DOUBLE_EQ(b.hi.y, kSemiY);
  EXPECT_DOUBLE_EQ(b.lo.y, 0.0);
  EXPECT_TRUE(m.contains(m.interiorPoint(), 50));
}

}  // namespace
}  // namespace debond
