// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Results must be bitwise the same for any thread count: the same scene on
// 1 and 2 threads hashes to the same final state.
#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>

#include "scenes/scenes.h"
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

TEST(Determinism, ResortingRunIsBitwiseTheSameOnOneAndTwoThreads) {
  const World scene = scenes::granularBox(6000, 1e-6, 1.5e-6, 2500, 1e9, 0.5, 2.0, 5);
  const auto one = runWith(1, scene, 1500, 1);
  const auto two = runWith(2, scene, 1500, 1);
  omp_set_num_threads(omp_get_num_procs());
  EXPECT_EQ(one, two);
}

}  // namespace
}  // namespace debond
