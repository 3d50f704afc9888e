// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Regular packings: square lattice with 4 touching neighbours and hexagonal
// with 6 in the interior, discs kept wholly inside the region.
#include <gtest/gtest.h>

#include "specimen/groups.h"
#include "specimen/lattice.h"

namespace debond {
namespace {

void expectInteriorCoordination(LatticeKind kind, std::uint32_t expected) {
  const Real r = 0.5e-3;
  const Region layer =
      Region::rectangle({0, 0}, {40e-3, 2e-3}) | Region::ellipse({20e-3, 8e-3}, {6e-3, 5e-3});
  const LatticePacking lat = fillLattice(layer, kind, r);
  ASSERT_FALSE(lat.pos.empty());
  const auto contacts = findContacts(lat.pos, lat.radius, 1e-9 * r);
  const auto count = contactCounts(lat.pos.size(), contacts);
  std::size_t interior = 0;
  for (std::size_t k = 0; k < lat.pos.size(); ++k) {
    EXPECT_TRUE(layer.contains(lat.pos[k], r * (1 - 1e-6)));
    if (layer.signedDistance(lat.pos[k]) < -3 * r) {
      EXPECT_EQ(count[k], expected);
      ++interior;
    }
    EXPECT_LE(count[k], expected);
  }
  EXPECT_GT(interior, 20u);
  for (const ContactPair& c : contacts) EXPECT_NEAR(c.gap, 0, 1e-12 * r);
}

TEST(Lattice, SquareLatticeHasFourNeighboursInside) {
  expectInteriorCoordination(LatticeKind::Square, 4);
}

TEST(Lattice, HexagonalLatticeHasSixNeighboursInside) {
  expectInteriorCoordination(LatticeKind::Hexagonal, 6);
}

TEST(Lattice, SquareLatticeFillsARectangleEdgeToEdge) {
  // The DCB layer: 40 mm x 1 mm with R = 0.125 mm is 160 x 4 discs.
  const LatticePacking lat =
      fillLattice(Region::rectangle({0, 0}, {40e-3, 1e-3}), LatticeKind::Square, 0.125e-3);
  EXPECT_EQ(lat.pos.size(), 640u);
  EXPECT_NEAR(porosity(lat.radius, 40e-6), 1 - kPi / 4, 1e-9);
}

TEST(Lattice, HexagonalPorosityInTheBulk) {
  const LatticePacking lat =
      fillLattice(Region::rectangle({0, 0}, {1, 1}), LatticeKind::Hexagonal, 0.005);
  EXPECT_NEAR(porosity(lat.radius, 1.0), 1 - kPi / (2 * std::sqrt(3.0)), 0.01);
}

}  // namespace
}  // namespace debond
