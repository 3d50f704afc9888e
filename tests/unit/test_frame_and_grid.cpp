// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The contact frame conventions of docs/models.md section 1 and the neighbour
// search against a brute-force reference.
#include <gtest/gtest.h>

#include <algorithm>

#include "collide/cell_grid.h"
#include "laws/contact_frame.h"
#include "laws/linear_slip.h"
#include "scenes/scenes.h"
#include "world/world.h"

namespace debond {
namespace {

TEST(ContactFrame, TwoPressedDiscsRepel) {
  const ContactFrame f = makeFrame({0, 0}, {1.8, 0}, 1, 1, {}, {}, 0, 0, 1e-3);
  EXPECT_NEAR(f.overlap, 0.2, 1e-15);
  EXPECT_EQ(f.n, (Vec2{1, 0}));
  EXPECT_EQ(f.s, (Vec2{0, 1}));
  EXPECT_NEAR(f.xc.x, 0.9, 1e-15);
  Real shear = 0;
  const LinearSlipResult r = linearSlip(100, 100, 0.5, f, shear);
  const Vec2 fj = forceOnJ(f, r.force);
  EXPECT_GT(fj.x, 0);  // j is pushed away from i along +n
  EXPECT_NEAR(fj.x, 20, 1e-12);
}

TEST(ContactFrame, ShearDisplacementIsResisted) {
  // j moves along +s relative to i: the shear force on j must point along -s.
  const ContactFrame f = makeFrame({0, 0}, {1.9, 0}, 1, 1, {}, {0, 1}, 0, 0, 1e-3);
  EXPECT_NEAR(f.dUs, 1e-3, 1e-18);
  Real shear = 0;
  const LinearSlipResult r = linearSlip(1e4, 1e4, 10, f, shear);
  EXPECT_LT(forceOnJ(f, r.force).y, 0);
}

TEST(ContactFrame, MomentsBalanceAboutAnyPoint) {
  // Total moment of the pair of forces plus the bond moments vanishes about
  // the origin (Newton's third law for moments).
  const Vec2 xi{0.1, -0.3}, xj{1.7, 0.4};
  const ContactFrame f = makeFrame(xi, xj, 1.0, 0.9, {0.2, 0.1}, {-0.1, 0.3}, 0.5, -0.2, 1e-3);
  const FrameForce q{3.0, -1.5, 0.25};
  const Vec2 fj = forceOnJ(f, q);
  const Real total = momentOnI(f, q) + cross(xi, -fj) + momentOnJ(f, q) + cross(xj, fj);
  EXPECT_NEAR(total, 0, 1e-12);
}

TEST(ContactFrame, LeverArmFormsEqualTheDefinitions) {
  // docs/models.md section 1 written out with the contact point x_c: the code's
  // lever-arm forms must give the same increments and moments.
  const Vec2 xi{0.1, -0.3}, xj{1.7, 0.4};
  const Real ri = 1.0, rj = 0.9, wi = 0.5, wj = -0.2, dt = 1e-3;
  const Vec2 vi{0.2, 0.1}, vj{-0.1, 0.3};
  const ContactFrame f = makeFrame(xi, xj, ri, rj, vi, vj, wi, wj, dt);
  const Vec2 n = (1 / length(xj - xi)) * (xj - xi);
  const Real un = ri + rj - length(xj - xi);
  const Vec2 xc = xi + (ri - un / 2) * n;
  const Vec2 vrel = (vj + cross(wj, xc - xj)) - (vi + cross(wi, xc - xi));
  EXPECT_NEAR(f.dUs, dot(vrel, perp(n)) * dt, 1e-15);
  EXPECT_NEAR(f.dUn, -dot(vrel, n) * dt, 1e-15);
  const FrameForce q{3.0, -1.5, 0.25};
  const Vec2 fj = q.normal * n + q.shear * perp(n);
  EXPECT_NEAR(momentOnJ(f, q), cross(xc - xj, fj) + q.moment, 1e-14);
  EXPECT_NEAR(momentOnI(f, q), cross(xc - xi, -fj) - q.moment, 1e-14);

  // The wall frame: the wall point xw (moving, no spin) plays i.
  const Vec2 xw{1.0, -0.2}, vw{0.05, -0.02};
  const ContactFrame g = makeWallFrame(xw, vw, xj, rj, vj, wj, dt);
  const Vec2 m = (1 / length(xj - xw)) * (xj - xw);
  const Vec2 wrel = (vj + cross(wj, xw - xj)) - vw;
  EXPECT_NEAR(g.dUs, dot(wrel, perp(m)) * dt, 1e-15);
  EXPECT_NEAR(g.dUn, -dot(wrel, m) * dt, 1e-15);
  const Vec2 gj = q.normal * m + q.shear * perp(m);
  EXPECT_NEAR(momentOnJ(g, q), cross(xw - xj, gj) + q.moment, 1e-14);
}

TEST(ContactFrame, RigidRotationGivesNoShearDisplacement) {
  // Two discs rotating together as a rigid body about the midpoint of their
  // centres: no relative shear or normal motion at the contact.
  const Real w = 2.0;
  const Vec2 xi{-1, 0}, xj{1, 0};
  const Vec2 vi = cross(w, xi), vj = cross(w, xj);
  const ContactFrame f = makeFrame(xi, xj, 1, 1, vi, vj, w, w, 1e-3);
  EXPECT_NEAR(f.dUs, 0, 1e-15);
  EXPECT_NEAR(f.dUn, 0, 1e-15);
}

void sortPairs(std::vector<IndexPair>& p) {
  std::sort(p.begin(), p.end(),
            [](IndexPair a, IndexPair b) { return a.i != b.i ? a.i < b.i : a.j < b.j; });
}

TEST(CellGrid, FindsExactlyTheBruteForcePairs) {
  scenes::SplitMix rng{42};
  const std::size_t n = 10000;
  std::vector<Vec2> pos(n);
  std::vector<Real> radius(n);
  for (std::size_t p = 0; p < n; ++p) {
    pos[p] = {rng.uniform() * 300, rng.uniform() * 300};
    radius[p] = 1.0 + 0.5 * rng.uniform();
  }
  CellGrid grid;
  std::vector<IndexPair> fast, slow;
  for (int round = 0; round < 2; ++round) {
    grid.findPairs(pos, radius, 0.4, {}, fast);
    bruteForcePairs(pos, radius, 0.4, slow);
    sortPairs(slow);
    ASSERT_GT(slow.size(), 1000u);
    EXPECT_EQ(fast, slow);
    // Move every disc further than the skin and search again.
    for (auto& x : pos) x += Vec2{(rng.uniform() - 0.5) * 3, (rng.uniform() - 0.5) * 3};
  }
}

TEST(CellGrid, ParticlesNearABoxIncludeEveryCentreInsideIt) {
  scenes::SplitMix rng{11};
  const std::size_t n = 5000;
  std::vector<Vec2> pos(n);
  std::vector<Real> radius(n, 1.0);
  for (auto& x : pos) x = {rng.uniform() * 200, rng.uniform() * 100};
  CellGrid grid;
  std::vector<IndexPair> pairs;
  std::vector<std::uint32_t> near;
  // Before any search the grid knows no particle.
  grid.particlesNear({0, 0}, {1, 1}, near);
  EXPECT_TRUE(near.empty());
  grid.findPairs(pos, radius, 0.2, {}, pairs);
  EXPECT_EQ(grid.maxRadius(), 1.0);
  // Boxes inside, across the edge and wholly outside the specimen.
  const Vec2 boxes[][2] = {{{40, 30}, {55, 38}},
                           {{-20, -5}, {10, 120}},
                           {{190, 90}, {260, 140}},
                           {{500, 500}, {510, 505}}};
  for (const auto& box : boxes) {
    grid.particlesNear(box[0], box[1], near);
    EXPECT_TRUE(std::is_sorted(near.begin(), near.end()));
    EXPECT_EQ(std::adjacent_find(near.begin(), near.end()), near.end()) << "no duplicates";
    std::size_t inside = 0;
    for (std::uint32_t p = 0; p < n; ++p) {
      const bool in = pos[p].x >= box[0].x && pos[p].x <= box[1].x && pos[p].y >= box[0].y &&
                      pos[p].y <= box[1].y;
      if (!in) continue;
      ++inside;
      EXPECT_TRUE(std::binary_search(near.begin(), near.end(), p)) << "particle " << p;
    }
    // A superset, but a local one: far fewer than all for a small box.
    EXPECT_GE(near.size(), inside);
  }
  grid.particlesNear({40, 30}, {55, 38}, near);
  EXPECT_LT(near.size(), n / 10);
}

TEST(CellGrid, WorldKeepsEveryTouchingPairAfterMotion) {
  // Discs in free motion with random velocities: at every step the world's
  // contact list must contain every pair that overlaps.
  World w = scenes::granularBox(900, 1e-6, 1.5e-6, 2500, 1e9, 0.5, 0.0, 7);
  scenes::SplitMix rng{3};
  for (auto& v : w.particles.vel) v = {(rng.uniform() - 0.5) * 2, (rng.uniform() - 0.5) * 2};
  w.settings.localDamping = 0;
  ASSERT_TRUE(initialize(w).empty());
  std::vector<IndexPair> slow;
  for (int k = 0; k < 4000; ++k) {
    step(w);
    if (k % 200 != 0) continue;
    bruteForcePairs(w.particles.pos, w.particles.radius, 0.0, slow);
    for (IndexPair p : slow)
      EXPECT_TRUE(std::binary_search(
          w.contacts.pair.begin(), w.contacts.pair.end(), p,
          [](IndexPair a, IndexPair b) { return a.i != b.i ? a.i < b.i : a.j < b.j; }))
          << "pair " << p.i << "," << p.j << " missing at step " << k;
  }
  EXPECT_GT(w.rebuildCount, 2);
}

}  // namespace
}  // namespace debond
