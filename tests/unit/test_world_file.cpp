// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The world file (saved specimens and checkpoints): round trip, exact
// continuation, and refusal of truncated, corrupt or foreign files.
#include <gtest/gtest.h>

#include <cmath>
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
  g.boundaryMotions.push_back({{g.particles.tag[0]}, {{0, {}}, {1000 * dt, {0.5, 0}}}, true, true});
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
    EXPECT_EQ(std::memcmp(&g.walls[k].displacement, &gResumed.walls[k].displacement, sizeof(Vec2)),
              0);
}

TEST(WorldFile, TruncatedCorruptAndForeignFilesAreRefused) {
  World w = bondedScene();
  const std::string bytes = encodeWorld(w);
  World out;
  for (std::size_t keep :
       {std::size_t(0), std::size_t(5), std::size_t(20), bytes.size() / 2, bytes.size() - 1}) {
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
  EXPECT_NE(decodeWorld("hello, world, not a specimen", "x", out).find("signature"),
            std::string::npos);
}

/// Recompute the trailing FNV-1a checksum of a world file after its bytes
/// were edited, so that only the content checks can catch the edit.
void reseal(std::string& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (std::size_t k = 0; k + 8 < bytes.size(); ++k)
    h = (h ^ static_cast<unsigned char>(bytes[k])) * 1099511628211ull;
  std::memcpy(bytes.data() + bytes.size() - 8, &h, 8);
}

/// A world with bonds, contacts, walls and wall contacts, stepped a little.
World wallScene() {
  World g = scenes::granularBox(300, 1e-6, 1.5e-6, 2500, 1e9, 0.5, 2.0, 3);
  EXPECT_TRUE(initialize(g).empty());
  run(g, 200);
  return g;
}

/// Decode `w` re-encoded after `corrupt` edited it: the message, "" if accepted.
template <class Fn>
std::string afterEdit(const World& good, Fn&& corrupt) {
  World w = good;
  corrupt(w);
  World out;
  return decodeWorld(encodeWorld(w), "edited.dbw", out);
}

TEST(WorldFile, ConsistentChecksumButInconsistentContentIsRefused) {
  const World bonded = bondedScene();
  const World walled = wallScene();
  ASSERT_GT(std::get<0>(bonded.bonds).size() + std::get<1>(bonded.bonds).size() +
                std::get<2>(bonded.bonds).size(),
            0u);
  ASSERT_GT(walled.contacts.size(), 0u);
  ASSERT_GT(walled.wallContacts.size(), 0u);
  const std::uint32_t n = std::uint32_t(bonded.particles.size());
  auto expectRefused = [](const std::string& msg, const char* what) {
    EXPECT_NE(msg.find("edited.dbw"), std::string::npos) << what << ": " << msg;
    EXPECT_NE(msg.find(what), std::string::npos) << msg;
  };
  EXPECT_EQ(afterEdit(bonded, [](World&) {}), "");
  expectRefused(afterEdit(bonded, [&](World& w) { w.particles.tag[3] = n + 7; }), "tag-to-index");
  expectRefused(afterEdit(bonded, [&](World& w) { w.particles.tag[3] = w.particles.tag[4]; }),
                "permutation");
  expectRefused(afterEdit(bonded, [&](World& w) { w.particles.tagToIndex[0] = n - 1; }),
                "permutation");
  expectRefused(afterEdit(bonded, [&](World& w) { w.particles.group[2] = 9; }), "group");
  expectRefused(afterEdit(bonded, [&](World& w) { w.particles.tagToIndex.pop_back(); }),
                "different lengths");
  expectRefused(afterEdit(bonded,
                          [&](World& w) {
                            forEachStore(w.bonds, [&](auto& s) {
                              if (!s.i.empty()) s.j[0] = n + 1;
                            });
                          }),
                "joins particles");
  expectRefused(afterEdit(bonded,
                          [&](World& w) {
                            forEachStore(w.bonds, [&](auto& s) {
                              if (!s.i.empty()) s.tagI[0] = n;
                            });
                          }),
                "tags");
  expectRefused(afterEdit(bonded,
                          [&](World& w) {
                            forEachStore(w.bonds, [&](auto& s) {
                              if (!s.i.empty()) s.kind[0] = 200;
                            });
                          }),
                "kind");
  expectRefused(afterEdit(walled, [&](World& w) { w.contacts.pair[0].j = 100000; }), "contact 0");
  expectRefused(afterEdit(walled, [&](World& w) { w.contacts.kn.pop_back(); }), "contact arrays");
  expectRefused(afterEdit(walled, [&](World& w) { w.wallContacts.particle[0] = 1u << 30; }),
                "wall contact 0");
  expectRefused(afterEdit(walled, [&](World& w) { w.wallContacts.segment[0] = 999; }),
                "wall contact 0");
  expectRefused(afterEdit(bonded, [](World& w) { w.stepCount = -3; }), "negative step");
  expectRefused(afterEdit(bonded, [](World& w) { w.time = std::nan(""); }), "time");
  expectRefused(afterEdit(bonded, [](World& w) { w.particles.pos[1].x = INFINITY; }), "finite");
  expectRefused(afterEdit(bonded, [](World& w) { w.contactLaw.pop_back(); }), "contact laws");

  // Absurd counts, patched into the bytes: a group count far beyond what the
  // rest of the file could hold, for a file whose checksum is recomputed.
  World marked = bonded;
  marked.groupNames[0] = "GROUP-MARK";
  std::string bytes = encodeWorld(marked);
  const std::size_t at = bytes.find("GROUP-MARK");
  ASSERT_NE(at, std::string::npos);
  const std::uint64_t absurd = 1ull << 40;
  std::memcpy(bytes.data() + at - 16, &absurd, 8);  // the count precedes the first length
  reseal(bytes);
  World out;
  expectRefused(
      [&] {
        const std::string m = decodeWorld(bytes, "edited.dbw", out);
        return m;
      }(),
      "group count");
}

}  // namespace
}  // namespace debond
