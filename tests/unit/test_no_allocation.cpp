// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// A warmed-up step allocates nothing: a counting operator new (this test
// executable only) watches steps that need no neighbour-list rebuild.
#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "scenes/scenes.h"
#include "world/world.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace debond {
namespace {

void expectNoAllocation(World w, int threads) {
  omp_set_num_threads(threads);
  ASSERT_TRUE(initialize(w).empty());
  run(w, 300);  // warm up: first rebuilds, scratch buffers at their size
  int quietSteps = 0;
  for (int k = 0; k < 300; ++k) {
    const auto rebuilds = w.rebuildCount;
    const long before = g_allocations.load();
    step(w);
    if (w.rebuildCount != rebuilds) continue;  // rebuilds may allocate
    ++quietSteps;
    EXPECT_EQ(g_allocations.load() - before, 0) << "step " << w.stepCount << " allocated";
  }
  EXPECT_GT(quietSteps, 100);
  omp_set_num_threads(omp_get_num_procs());
}

TEST(NoAllocation, BondedStripStepAllocatesNothing) {
  expectNoAllocation(scenes::bondedStrip(3000, 1e-6, 1.5e-6, 2540, 0.1, 1), 1);
  expectNoAllocation(scenes::bondedStrip(3000, 1e-6, 1.5e-6, 2540, 0.1, 1), 2);
}

TEST(NoAllocation, GranularBoxStepAllocatesNothing) {
  expectNoAllocation(scenes::granularBox(3000, 1e-6, 1.5e-6, 2500, 1e9, 0.5, 0.2, 2), 1);
}

TEST(NoAllocation, TableServoAndTableBoundaryStepAllocatesNothing) {
  World w = scenes::granularBox(3000, 1e-6, 1.5e-6, 2500, 1e9, 0.5, 0.2, 2);
  for (std::size_t k = 1; k < w.walls.size(); ++k) {
    w.walls[k].velocityTable = {{0, {}}, {1e-8, w.walls[k].velocity}, {1, {}}};
    w.walls[k].velocity = {};
  }
  w.walls[0].servo = {true, {0, 1}, 1e-3, 1e-4, 0.2};
  w.walls[0].velocity = {};
  w.particles.fixity[0] = kFixVx | kFixVy;
  w.boundaryMotions.push_back({{w.particles.tag[0]}, {{0, {}}, {1e-8, {0.1, 0}}}, true, true});
  expectNoAllocation(std::move(w), 1);
}

}  // namespace
}  // namespace debond
