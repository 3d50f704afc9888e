// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Walls as platens: one disc squeezed between two walls. The history row
// carries each wall's force and displacement, and the loading force and
// displacement come from the wall named as the loading source.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "report/world_report.h"
#include "scenes/scenes.h"

namespace debond {
namespace {

constexpr Real kR = 1e-3;      // disc radius (m)
constexpr Real kKn = 1e6;      // wall contact stiffness (N/m)
constexpr Real kGap = 2e-6;    // top platen starts this far above the disc (m)
constexpr Real kSpeed = 2e-5;  // top platen speed (m/s)

/// A disc of radius R at the origin resting on a bottom platen (y = -R),
/// a top platen kGap above it moving down.
World platens() {
  World w;
  w.group("disc");
  LinearContactParams law;
  law.normalStiffness = kKn;
  w.setContactLawAll(law);
  w.settings.localDamping = 0.7;
  w.particles.add({0, 0}, kR, 1000, 1, 0);
  for (const auto& [name, y, v] :
       {std::tuple{"bottom", -kR, 0.0}, std::tuple{"top", kR + kGap, -kSpeed}}) {
    Wall wall;
    wall.name = name;
    wall.points = {{-2 * kR, y}, {2 * kR, y}};
    wall.velocity = {0, v};
    wall.contact.normalStiffness = kKn;
    wall.contact.friction = 0.3;
    w.walls.push_back(wall);
  }
  return w;
}

std::size_t column(const std::vector<std::string>& cols, const std::string& name) {
  const auto it = std::find(cols.begin(), cols.end(), name);
  EXPECT_NE(it, cols.end()) << "no column " << name;
  return std::size_t(it - cols.begin());
}

TEST(LoadingWall, PlatenForcesAreEqualAndOppositeAndMatchTheSeriesSpringClosedForm) {
  World w = platens();
  ASSERT_TRUE(initialize(w).empty());
  const Wall& bottom = w.walls[0];
  const Wall& top = w.walls[1];
  Loading load;
  load.wall = 1;
  const std::vector<Vec2> start = {w.particles.pos[0]};
  // Squeeze by ten times the gap; the disc follows at half the platen speed.
  const Real travel = 11 * kGap;
  while (top.displacement.y > -travel) {
    const std::uint32_t s = step(w);
    ASSERT_EQ(s & (kStepNaN | kStepEnergyBlowUp), 0u) << describeStatus(w, s);
  }
  // The forces were evaluated before the platen's last move of one step.
  const Real approach = -top.displacement.y - kSpeed * w.dt - kGap;
  ASSERT_GT(approach, 5 * kGap);
  // Two wall springs in series: F = (kn / 2) x total approach (closed form).
  const Real expected = 0.5 * kKn * approach;
  EXPECT_NEAR(top.force.y / expected, 1, 1e-3);
  EXPECT_NEAR(-bottom.force.y / expected, 1, 1e-3);
  EXPECT_NEAR(top.force.y - bottom.force.y, kKn * approach, 1e-9 * kKn * approach);
  EXPECT_NEAR(top.force.x + bottom.force.x, 0, 1e-9 * expected);

  const Vec2 f = loadingForce(w, load);
  EXPECT_DOUBLE_EQ(f.x, top.force.y);  // pressing down (+) is the push up on the platen
  EXPECT_NEAR(loadingDisplacement(w, load, start), -top.displacement.y, 1e-15);

  const std::vector<std::string> cols = historyColumns(w);
  const std::vector<double> row = historyRow(w, load, start);
  ASSERT_EQ(cols.size(), row.size());
  EXPECT_EQ(row[column(cols, "wall_top_fx_N")], top.force.x);
  EXPECT_EQ(row[column(cols, "wall_top_fy_N")], top.force.y);
  EXPECT_EQ(row[column(cols, "wall_bottom_fy_N")], bottom.force.y);
  EXPECT_NEAR(row[column(cols, "wall_top_disp_m")], -top.displacement.y, 1e-15);
  EXPECT_EQ(row[column(cols, "wall_bottom_disp_m")], 0);  // at rest
  EXPECT_EQ(row[column(cols, "force_x_N")], f.x);
  EXPECT_NEAR(row[column(cols, "force_x_N")], -row[column(cols, "wall_bottom_fy_N")],
              1e-3 * expected);
  EXPECT_EQ(row[column(cols, "disp_m")], row[column(cols, "wall_top_disp_m")]);
}

// The contact counts of history.csv against a count by brute force over
// every disc pair and every disc-segment pair of a compressed granular box
// (a box's corners are concave: a touching disc's nearest point on each
// segment it touches lies inside that segment).
TEST(HistoryContacts, CountsEqualTheTouchingPairsOfTheWorld) {
  World w = scenes::granularBox(400, 1e-6, 1.5e-6, 2500, 1e9, 0.5, 1.0, 7);
  ASSERT_TRUE(initialize(w).empty());
  for (int k = 0; k < 20000; ++k) ASSERT_EQ(step(w) & (kStepNaN | kStepEnergyBlowUp), 0u);
  const ParticleStore& P = w.particles;
  std::uint64_t discs = 0, walls = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    for (std::size_t j = i + 1; j < P.size(); ++j)
      discs += length(P.pos[j] - P.pos[i]) < P.radius[i] + P.radius[j];
    for (const Wall& wall : w.walls)
      for (std::size_t k = 0; k < wall.segmentCount(); ++k) {
        Real t;
        const Vec2 c = closestOnSegment(wall.vertex(k), wall.vertex(k + 1), P.pos[i], t);
        walls += t > 0 && t < 1 && length(P.pos[i] - c) < P.radius[i];
      }
  }
  ASSERT_GT(discs, P.size());  // a loaded packing, not a gas
  ASSERT_GT(walls, 20u);
  const std::vector<std::string> cols = historyColumns(w);
  const std::vector<double> row = historyRow(w, Loading{}, std::vector<Vec2>(P.size()));
  ASSERT_EQ(cols.size(), row.size());
  EXPECT_EQ(row[column(cols, "contacts")], double(discs));
  EXPECT_EQ(row[column(cols, "wall_contacts")], double(walls));
}

TEST(HistoryContacts, ADiscBetweenTwoPlatensHasTwoWallContacts) {
  World w = platens();
  ASSERT_TRUE(initialize(w).empty());
  const std::vector<std::string> cols = historyColumns(w);
  // Resting on the bottom platen with no overlap: touching is overlapping.
  EXPECT_EQ(historyRow(w, Loading{}, {w.particles.pos[0]})[column(cols, "wall_contacts")], 0);
  while (w.walls[1].displacement.y > -2 * kGap) step(w);
  EXPECT_EQ(historyRow(w, Loading{}, {w.particles.pos[0]})[column(cols, "wall_contacts")], 2);
  EXPECT_EQ(historyRow(w, Loading{}, {w.particles.pos[0]})[column(cols, "contacts")], 0);
}

// The ledger's columns (shared with the tension command's record) are those
// of history.csv, with the same values.
TEST(EnergyColumns, AreTheLedgerTermsOfTheHistoryRow) {
  World w = platens();
  ASSERT_TRUE(initialize(w).empty());
  while (w.walls[1].displacement.y > -3 * kGap) step(w);
  const std::vector<std::string> cols = historyColumns(w);
  const std::vector<double> row = historyRow(w, Loading{}, {w.particles.pos[0]});
  const std::vector<std::string> names = energyColumns();
  const std::vector<double> values = energyValues(w.energy);
  ASSERT_EQ(names.size(), values.size());
  ASSERT_EQ(names.size(), 10u);
  for (std::size_t k = 0; k < names.size(); ++k) EXPECT_EQ(row[column(cols, names[k])], values[k]);
  EXPECT_GT(w.energy.strain, 0);
  EXPECT_EQ(values[9], w.energy.imbalance());
}

}  // namespace
}  // namespace debond
