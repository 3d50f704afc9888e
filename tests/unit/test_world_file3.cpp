// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The sphere world's file: a saved and reloaded World3 continues bit for bit
// as the uninterrupted run; a 3D file refuses to load as a 2D world and the
// reverse, by name; truncated, corrupt and inconsistent files are refused.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "laws/parallel_bond3.h"
#include "world/world_file.h"

namespace debond {
namespace {

/// A bonded column of spheres on a floor, pressed by a moving lid, plus a
/// few loose spheres rolling about: contacts, bonds and wall contacts with
/// history.
World3 bondedColumn() {
  World3 w;
  w.group("glass");
  LinearContactParams law;
  law.normalStiffness = 1e4;
  law.stiffnessRatio = 2;
  law.friction = 0.3;
  w.setContactLawAll(law);
  const Real r = 1e-4;
  for (int k = 0; k < 6; ++k) w.particles.add({0, 0, r + 2 * r * k}, r, 2500, 1, 0);
  for (int k = 0; k < 4; ++k)
    w.particles.add({4 * r, 0.3 * r * k, r * (1.2 + 2.1 * k)}, 0.9 * r, 2500, 1, 0);
  ParallelBond::Params pb;
  pb.normalStiffness = 1e12;
  pb.stiffnessRatio = 2;
  pb.tensileStrength = 1e9;
  pb.shearStrength = 1e9;
  const BondKindId kind = w.bondKind("column");
  for (std::uint32_t k = 0; k + 1 < 6; ++k) w.addBond<ParallelBond3>(k, k + 1, pb, kind);
  Wall3 floor;
  floor.name = "floor";
  addPlane3(floor, {0, 0, 0}, {0, 0, 1});
  floor.contact = law;
  w.walls.push_back(floor);
  Wall3 lid;
  lid.name = "lid";
  addRectangle3(lid, {0, 0, 12.05 * r}, {0, 0, -1}, {3 * r, 0, 0}, {0, 3 * r, 0});
  lid.contact = law;
  lid.velocity = {0.01, 0, -0.3};
  w.walls.push_back(lid);
  w.settings.gravity = {0, 0, -9.81};
  w.settings.localDamping = 0.05;
  w.particles.vel[7] = {0.02, -0.01, 0};
  return w;
}

void expectSameBits(const World3& a, const World3& b) {
  ASSERT_EQ(a.particles.size(), b.particles.size());
  for (std::size_t p = 0; p < a.particles.size(); ++p) {
    ASSERT_EQ(a.particles.pos[p], b.particles.pos[p]) << p;
    ASSERT_EQ(a.particles.vel[p], b.particles.vel[p]) << p;
    ASSERT_EQ(a.particles.spin[p], b.particles.spin[p]) << p;
  }
  const auto& sa = std::get<BondStore<ParallelBond3, BondState3>>(a.bonds).state;
  const auto& sb = std::get<BondStore<ParallelBond3, BondState3>>(b.bonds).state;
  ASSERT_EQ(sa.size(), sb.size());
  for (std::size_t k = 0; k < sa.size(); ++k) {
    EXPECT_EQ(sa[k].normal, sb[k].normal);
    EXPECT_EQ(sa[k].shear, sb[k].shear);
    EXPECT_EQ(sa[k].bend, sb[k].bend);
    EXPECT_EQ(sa[k].twist, sb[k].twist);
  }
  EXPECT_EQ(a.energy.kinetic, b.energy.kinetic);
  EXPECT_EQ(a.energy.wallWork, b.energy.wallWork);
  EXPECT_EQ(a.walls[1].load.force, b.walls[1].load.force);
  EXPECT_EQ(a.time, b.time);
}

TEST(WorldFile3, ReloadedWorldContinuesBitForBit) {
  World3 a = bondedColumn();
  ASSERT_TRUE(initialize(a).empty());
  ASSERT_EQ(run(a, 400) & kStepFailure, 0u);
  const std::string bytes = encodeWorld(a, "extra state");
  World3 b;
  std::string extra;
  ASSERT_EQ(decodeWorld(bytes, "mem.dbw", b, &extra), "");
  restoreDerived(b);
  EXPECT_EQ(extra, "extra state");
  ASSERT_EQ(run(a, 600) & kStepFailure, 0u);
  ASSERT_EQ(run(b, 600) & kStepFailure, 0u);
  std::printf(
      "[ world file 3D ] %zu bytes; after 1000 steps %zu contacts, %zu wall contacts, "
      "lid force z %.6e N (both runs)\n",
      bytes.size(), a.contacts.size(), a.wallContacts.size(), a.walls[1].load.force.z);
  EXPECT_GT(a.contacts.size() + a.wallContacts.size(), 0u);
  EXPECT_GT(a.walls[1].load.force.z, 0);  // the column pushes the lid up
  expectSameBits(a, b);
}

TEST(WorldFile3, EachDimensionRefusesTheOthersFileByName) {
  World3 w3 = bondedColumn();
  ASSERT_TRUE(initialize(w3).empty());
  World w2;
  w2.group("disc");
  w2.particles.add({0, 0}, 1e-3, 2500, 1e-3, 0);
  LinearContactParams law;
  law.normalStiffness = 1e4;
  w2.setContactLawAll(law);
  ASSERT_TRUE(initialize(w2).empty());
  World as2;
  const std::string e1 = decodeWorld(encodeWorld(w3), "spheres.dbw", as2);
  World3 as3;
  const std::string e2 = decodeWorld(encodeWorld(w2), "discs.dbw", as3);
  std::printf("[ dimension ] %s\n[ dimension ] %s\n", e1.c_str(), e2.c_str());
  EXPECT_NE(e1.find("spheres.dbw: this is a 3D (sphere) world file"), std::string::npos);
  EXPECT_NE(e2.find("discs.dbw: this is a 2D (disc) world file"), std::string::npos);
  EXPECT_EQ(as2.particles.size(), 0u);
  EXPECT_EQ(as3.particles.size(), 0u);
}

TEST(WorldFile3, TruncatedCorruptAndInconsistentFilesAreRefused) {
  World3 w = bondedColumn();
  ASSERT_TRUE(initialize(w).empty());
  ASSERT_EQ(run(w, 50) & kStepFailure, 0u);
  const std::string bytes = encodeWorld(w);
  int refused = 0, tried = 0;
  for (std::size_t cut = 0; cut < bytes.size(); cut += 97) {
    World3 x;
    ++tried;
    refused += !decodeWorld(bytes.substr(0, cut), "cut.dbw", x).empty();
  }
  for (std::size_t at = 8; at < bytes.size(); at += 131) {
    std::string bad = bytes;
    bad[at] = static_cast<char>(bad[at] ^ 0x5a);
    World3 x;
    ++tried;
    refused += !decodeWorld(bad, "flip.dbw", x).empty();
  }
  EXPECT_EQ(refused, tried);
  // A valid checksum over inconsistent content: a contact past the particles.
  World3 crafted = w;
  ASSERT_GT(crafted.contacts.size(), 0u);
  crafted.contacts.pair[0].j = 1000;
  World3 x;
  const std::string why = decodeWorld(encodeWorld(crafted), "crafted.dbw", x);
  std::printf("[ refused ] %d of %d damaged files; crafted: %s\n", refused, tried, why.c_str());
  EXPECT_NE(why.find("contact 0 joins particles"), std::string::npos);
  World3 facet = w;
  facet.walls[1].facets[0].count = 99;
  EXPECT_NE(decodeWorld(encodeWorld(facet), "facet.dbw", x).find("wall 'lid'"), std::string::npos);
}

}  // namespace
}  // namespace debond
