// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Results must be bitwise the same for any thread count: the same scene on
// 1 and 2 threads hashes to the same final state.
#include <gtest/gtest.h>
#include <omp.h>

#include <cstdio>
#include <cstring>

#include "scenes/scenes.h"
#include "world/install.h"
#include "world/world.h"

namespace debond {
namespace {

/// FNV-1a over the raw bytes of positions, velocities and spins.
std::uint64_t stateHash(const World& w) {
  std::uint64_t h = 1469598103934665603ull;
  auto mix = [&](const void* data, std::size_t bytes) {
    const auto* b = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < bytes; ++k) h = (h ^ b[k]) * 1099511628211ull;
  };
  mix(w.particles.pos.data(), w.particles.pos.size() * sizeof(Vec2));
  mix(w.particles.vel.data(), w.particles.vel.size() * sizeof(Vec2));
  mix(w.particles.spin.data(), w.particles.spin.size() * sizeof(Spin));
  mix(&w.energy, sizeof(w.energy));
  return h;
}

std::uint64_t runWith(int threads, World w, int steps, std::int64_t sortInterval = 0) {
  omp_set_num_threads(threads);
  w.settings.sortInterval = sortInterval;
  EXPECT_TRUE(initialize(w).empty());
  run(w, steps);
  return stateHash(w);
}

TEST(Determinism, GranularCompressionIsBitwiseTheSameOnOneAndTwoThreads) {
  // More than one block of particles and contacts, so both threads work.
  const World scene = scenes::granularBox(6000, 1e-6, 1.5e-6, 2500, 1e9, 0.5, 2.0, 5);
  const auto one = runWith(1, scene, 1500);
  const auto two = runWith(2, scene, 1500);
  omp_set_num_threads(omp_get_num_procs());
  EXPECT_EQ(one, two);
}

TEST(Determinism, BondedStripIsBitwiseTheSameOnOneAndTwoThreads) {
  const World scene = scenes::bondedStrip(6000, 1e-6, 1.5e-6, 2540, 0.5, 1);
  const auto one = runWith(1, scene, 500);
  const auto two = runWith(2, scene, 500);
  omp_set_num_threads(omp_get_num_procs());
  EXPECT_EQ(one, two);
}

TEST(Determinism, BreakingContactBondsAreBitwiseTheSameOnOneAndTwoThreads) {
  // The strip with contact bonds instead of parallel bonds, their strengths
  // scattered over a decade so that they break a few at a time, each broken
  // pair coming back to the contact list in place.
  World scene = scenes::bondedStrip(6000, 1e-6, 1.5e-6, 2540, 0.5, 1);
  std::get<BondStore<ParallelBond, BondState>>(scene.bonds) = {};
  ContactBond::Params cb;
  cb.modulus = 60e9;
  cb.stiffnessRatio = 2.5;
  cb.tensileStrength = 2;  // N: the strip carries up to about 17 N by step 500
  cb.shearStrength = 2;
  const BondRule rule{BondRule::kAnyGroup, BondRule::kAnyGroup, "fibre", cb};
  installBonds(scene, std::span(&rule, 1), 1e-9);
  auto& B = std::get<BondStore<ContactBond, BondState>>(scene.bonds);
  ASSERT_GT(B.size(), 10000u);
  for (std::size_t b = 0; b < B.size(); ++b) {
    const double f = 1 + 9 * double((b * 7919) % 1000) / 1000;
    B.coeffs[b].fnc *= f;
    B.coeffs[b].fsc *= f;
  }
  std::uint64_t hash[2];
  for (int threads : {1, 2}) {
    World w = scene;
    omp_set_num_threads(threads);
    ASSERT_TRUE(initialize(w).empty());
    const std::int64_t rebuilds = w.rebuildCount;
    run(w, 500);
    const std::uint64_t broken = w.bondCounts.total(BondStatus::Broken);
    std::printf("[ breaking   ] %d thread(s): %llu of %zu bonds broken, %lld rebuilds\n", threads,
                static_cast<unsigned long long>(broken), B.size(),
                static_cast<long long>(w.rebuildCount - rebuilds));
    EXPECT_GT(broken, 10u);
    EXPECT_LT(broken, B.size() / 2);
    hash[threads - 1] = stateHash(w);
  }
  omp_set_num_threads(omp_get_num_procs());
  EXPECT_EQ(hash[0], hash[1]);
}

TEST(Determinism, ResortingRunIsBitwiseTheSameOnOneAndTwoThreads) {
  const World scene = scenes::granularBox(6000, 1e-6, 1.5e-6, 2500, 1e9, 0.5, 2.0, 5);
  const auto one = runWith(1, scene, 1500, 1);
  const auto two = runWith(2, scene, 1500, 1);
  omp_set_num_threads(omp_get_num_procs());
  EXPECT_EQ(one, two);
}

}  // namespace
}  // namespace debond
