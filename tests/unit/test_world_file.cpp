// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The world file (saved specimens and checkpoints): round trip, exact
// continuation, and refusal of truncated, corrupt or foreign files.
#include <gtest/gtest.h>

#include <cstring>

#include "scenes/scenes.h"
#include "world/world.h"
#include "world/world_file.h"

namespace debond {
namespace {

bool sameState(const World& a, const World& b) {
  return a.particles.pos == b.particles.pos && a.particles.vel == b.particles.vel &&
         a.particles.spin == b.particles.spin && a.stepCount == b.stepCount &&
         std::memcmp(&a.energy, &b.energy, sizeof(EnergyLedger)) == 0;
}

World bondedScene() {
  World w = scenes::bondedStrip(1500, 1e-6, 1.5e-6, 2540, 0.5, 1);
  EXPECT_TRUE(initialize(w).empty());
  return w;
}

TEST(WorldFile, SaveLoadSaveGivesIdenticalBytes) {
  World w = bondedScene();
  run(w, 200);
  const std::string first = encodeWorld(w, "extra state");
  World loaded;
  std::string extra;
  ASSERT_EQ(decodeWorld(first, "mem", loaded, &extra), "");
  EXPECT_EQ(extra, "extra state");
  EXPECT_EQ(encodeWorld(loaded, extra), first);
}

TEST(WorldFile, LoadedWorldContinuesExactlyAsTheOriginal) {
  World straight = bondedScene();
  World halfway = straight;
  run(straight, 600);
  run(halfway, 300);
  World resumed;
  ASSERT_EQ(decodeWorld(encodeWorld(halfway), "mem", resumed), "");
  restoreDerived(resumed);
  run(resumed, 300);
  EXPECT_TRUE(sameState(straight, resumed));
  // And the granular case, with walls and wall contacts.
  World g = scenes::granularBox(800, 1e-6, 1.5e-6, 2500, 1e9, 0.5, 2.0, 3);
  ASSERT_TRUE(initialize(g).empty());
  World gHalf = g;
  run(g, 3000);
  run(gHalf, 1500);
  World gResumed;
  ASSERT_EQ(decodeWorld(encodeWorld(gHalf), "mem", gResumed), "");
  restoreDerived(gResumed);
  run(gResumed, 1500);
  EXPECT_TRUE(sameState(g, gResumed));
  EXPECT_EQ(g.walls[0].force, gResumed.walls[0].force);
}

// Velocity tables, a servo and a table-driven boundary are part of the saved
// state: a resumed run moves them on exactly as the original.
TEST(WorldFile, WallAndBoundaryMotionsContinueExactly) {
  World g = scenes::granularBox(400, 1e-6, 1.5e-6, 2500, 1e9, 0.5, 2.0, 3);
  const Real dt = 1e-9;
  for (std::size_t k = 1; k < g.walls.size(); ++k) {
    g.walls[k].velocityTable = {{0, {}}, {1000 * dt, g.walls[k].velocity}, {1, {}}};
    g.walls[k].velocity = {};
  }
  g.walls[0].servo = {true, {0, 1}, 1e-2, 1e-3, 2.0};
  g.walls[0].velocity = {};
  g.particles.fixity[0] = kFixVx | kFixVy;
  g.boundaryMotions.push_back(
      {{g.particles.tag[0]}, {{0, {}}, {1000 * dt, {0.5, 0}}}, true, true});
  ASSERT_TRUE(initialize(g).empty());
  World gHalf = g;
  run(g, 3000);
  run(gHalf, 1500);
  World gResumed;
  ASSERT_EQ(decodeWorld(encodeWorld(gHalf), "mem", gResumed), "");
  restoreDerived(gResumed);
  ASSERT_EQ(gResumed.boundaryMotions.size(), 1u);
  EXPECT_EQ(gResumed.walls[2].velocityTable, gHalf.walls[2].velocityTable);
  run(gResumed, 1500);
  EXPECT_TRUE(sameState(g, gResumed));
  for (std::size_t k = 0; k < g.walls.size(); ++k)
    EXPECT_EQ(
        std::memcmp(&g.walls[k].displacement, &gResumed.walls[k].displacement, sizeof(Vec2)), 0);
}

TEST(WorldFile, TruncatedCorruptAndForeignFilesAreRefused) {
  World w = bondedScene();
  const std::string bytes = encodeWorld(w);
  World out;
  for (std::size_t keep : {std::size_t(0), std::size_t(5), std::size_t(20), bytes.size() / 2, bytes.size() - 1}) {
    const std::string msg = decodeWorld(bytes.substr(0, keep), "cut.dbw", out);
    EXPECT_NE(msg.find("cut.dbw"), std::string::npos) << msg;
  }
  std::string corrupt = bytes;
  corrupt[corrupt.size() / 3] ^= 0x5a;
  EXPECT_NE(decodeWorld(corrupt, "x", out).find("checksum"), std::string::npos);
  std::string newer = bytes;
  const std::uint32_t v = kWorldFileVersion + 1;
  std::memcpy(newer.data() + 8, &v, 4);
  EXPECT_NE(decodeWorld(newer, "x", out).find("version"), std::string::npos);
  EXPECT_NE(decodeWorld("hello, world, not a specimen", "x", out).find("signature"), std::string::npos);
}

}  // namespace
}  // namespace debond
