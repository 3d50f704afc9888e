// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// A warmed-up step of the sphere engine allocates nothing, on one thread
// (forces straight onto the particles) and on two (per-interaction records
// and the ordered gather): a counting operator new (this test executable
// only) watches steps that need no neighbour-list rebuild, in a box of
// contacts, parallel bonds and contact bonds settling onto plane walls.
#include <gtest/gtest.h>
#include <omp.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "laws/contact_bond3.h"
#include "laws/parallel_bond3.h"
#include "world/world3.h"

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

/// n^3 spheres on a slightly jittered grid in a box of five planes, the
/// lower half bonded along x (parallel bonds) and y (contact bonds).
World3 box(int n) {
  World3 w;
  w.group("grain");
  const Real r = 1e-4, kn = 1e4;
  LinearContactParams law;
  law.normalStiffness = kn;
  law.stiffnessRatio = 2;
  law.friction = 0.4;
  w.setContactLawAll(law);
  const Real h = 2.01 * r;
  auto at = [n](int x, int y, int z) { return std::uint32_t((z * n + y) * n + x); };
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        w.particles.add({r + x * h + 1e-3 * r * ((x * 7 + y * 3 + z) % 5),
                         r + y * h + 1e-3 * r * ((x + y * 5 + z * 3) % 7), r + z * h},
                        r, 2500, 1, 0);
  ParallelBond3::Params pb;
  pb.modulus = 6.4e7;
  pb.stiffnessRatio = 2;
  pb.tensileStrength = 1e12;
  pb.shearStrength = 1e12;
  ContactBond3::Params cb;
  cb.normalStiffness = kn;
  cb.stiffnessRatio = 2;
  cb.tensileStrength = 1e3;
  cb.shearStrength = 1e3;
  const BondKindId kind = w.bondKind("bonded");
  for (int z = 0; z < n / 2; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        if (x + 1 < n) w.addBond<ParallelBond3>(at(x, y, z), at(x + 1, y, z), pb, kind);
        if (y + 1 < n) w.addBond<ContactBond3>(at(x, y, z), at(x, y + 1, z), cb, kind);
      }
  const Real side = n * h + 0.5 * r;
  auto plane = [&](Vec3 p, Vec3 nrm) {
    Wall3 wall;
    wall.name = "wall";
    addPlane3(wall, p, nrm);
    wall.contact = law;
    w.walls.push_back(wall);
  };
  plane({0, 0, 0}, {0, 0, 1});
  plane({0, 0, 0}, {1, 0, 0});
  plane({0, 0, 0}, {0, 1, 0});
  plane({side, 0, 0}, {-1, 0, 0});
  plane({0, side, 0}, {0, -1, 0});
  w.settings.localDamping = 0.1;
  w.settings.gravity = {0, 0, -9.81};
  return w;
}

void expectNoAllocation(int threads) {
  omp_set_num_threads(threads);
  World3 w = box(14);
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
  EXPECT_GT(w.contacts.size(), 1024u);  // several blocks
  EXPECT_GT(w.wallContacts.size(), 0u);
  omp_set_num_threads(omp_get_num_procs());
}

TEST(NoAllocation3, StepAllocatesNothingOnOneThread) { expectNoAllocation(1); }
TEST(NoAllocation3, StepAllocatesNothingOnTwoThreads) { expectNoAllocation(2); }

}  // namespace
}  // namespace debond
