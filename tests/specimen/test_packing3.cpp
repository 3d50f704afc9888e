// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// 3D regions, sphere lattices and random sphere packings (docs/models.md,
// "3D specimens").
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "specimen/lattice3.h"
#include "specimen/packing3.h"
#include "specimen/region3.h"

using namespace debond;

namespace {

// Touching pairs per sphere (|d| within tol of r_i + r_j), brute force.
std::vector<int> touching(const std::vector<Vec3>& x, const std::vector<Real>& r, Real tol) {
  std::vector<int> n(x.size(), 0);
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (std::size_t j = i + 1; j < x.size(); ++j) {
      if (std::abs(length(x[j] - x[i]) - r[i] - r[j]) < tol) {
        ++n[i];
        ++n[j];
      }
    }
  }
  return n;
}

}  // namespace

TEST(Region3, BoxSignedDistanceIsExact) {
  const Region3 box = Region3::box({0, 0, 0}, {2, 4, 6});
  EXPECT_DOUBLE_EQ(box.signedDistance({1, 2, 3}), -1);              // nearest face x = 0 or 2
  EXPECT_DOUBLE_EQ(box.signedDistance({1, 0.5, 3}), -0.5);          // face y = 0
  EXPECT_DOUBLE_EQ(box.signedDistance({3, 2, 3}), 1);               // outside a face
  EXPECT_DOUBLE_EQ(box.signedDistance({3, 5, 3}), std::sqrt(2.0));  // outside an edge
  EXPECT_DOUBLE_EQ(box.signedDistance({-1, -2, -2}), 3);            // outside a corner
  EXPECT_TRUE(box.contains({2, 4, 6}));
  EXPECT_FALSE(box.contains({2.001, 4, 6}));
  EXPECT_TRUE(box.contains({1, 2, 3}, 0.999));
  EXPECT_FALSE(box.contains({1, 2, 3}, 1.001));
  EXPECT_DOUBLE_EQ(box.volume(), 48);
}

TEST(Region3, CylinderAlongAxesAndAnyAxis) {
  const Region3 cz = Region3::cylinder(Axis3::Z, {0, 0, 0}, 4, 1);  // z in [-2, 2]
  EXPECT_DOUBLE_EQ(cz.signedDistance({0, 0, 0}), -1);
  EXPECT_NEAR(cz.signedDistance({0.5, 0, 1.9}), -0.1, 1e-12);  // cap nearer than the side
  EXPECT_DOUBLE_EQ(cz.signedDistance({3, 0, 0}), 2);
  EXPECT_DOUBLE_EQ(cz.signedDistance({0, 4, 5}), std::sqrt(9.0 + 9.0));  // beyond the rim
  EXPECT_NEAR(cz.volume(), kPi * 4, 1e-12);
  // The same cylinder along the diagonal (1, 1, 1) through two end points.
  const Vec3 u = (1 / std::sqrt(3.0)) * Vec3{1, 1, 1};
  const Region3 cd = Region3::cylinder(-2 * u, 2 * u, 1);
  const Vec3 side = (1 / std::sqrt(2.0)) * Vec3{1, -1, 0};  // normal to u
  EXPECT_NEAR(cd.signedDistance(0.5 * u + 3 * side), 2, 1e-12);
  EXPECT_NEAR(cd.signedDistance(2.5 * u), 0.5, 1e-12);
  EXPECT_NEAR(cd.signedDistance(0.25 * side), -0.75, 1e-12);
  // Bounds of a tilted cylinder: end points plus R sqrt(1 - u_i^2) = R sqrt(2/3).
  const Box3 b = cd.bounds();
  EXPECT_NEAR(b.hi.x, 2 / std::sqrt(3.0) + std::sqrt(2.0 / 3.0), 1e-12);
  const Region3 cx = Region3::cylinder(Axis3::X, {1, 0, 0}, 2, 0.5);
  EXPECT_TRUE(cx.contains({1.9, 0.3, 0.3}));
  EXPECT_FALSE(cx.contains({2.1, 0, 0}));
  EXPECT_FALSE(cx.contains({1, 0.4, 0.4}));
  std::printf("diagonal cylinder: bounds x [%.6f, %.6f]\n", b.lo.x, b.hi.x);
}

TEST(Region3, EllipsoidDistanceIsExact) {
  const Vec3 c{1, 2, 3};
  const Region3 e = Region3::ellipsoid(c, {3, 2, 1});
  EXPECT_NEAR(e.signedDistance(c), -1, 1e-12);  // the smallest semi-axis
  EXPECT_NEAR(e.signedDistance(c + Vec3{5, 0, 0}), 2, 1e-12);
  EXPECT_NEAR(e.signedDistance(c + Vec3{0, -2.5, 0}), 0.5, 1e-12);
  EXPECT_NEAR(e.signedDistance(c + Vec3{0, 0, 0.25}), -0.75, 1e-12);
  // A general point: the nearest surface point x satisfies x + d n = p with
  // n the unit normal at x, so check that the distance is attained.
  const Vec3 p = c + Vec3{2.5, 1.5, 0.9};
  const Real d = e.signedDistance(p);
  EXPECT_GT(d, 0);
  // Sample the surface densely: no surface point is nearer than d, and one is
  // within 1e-3 of d.
  Real nearest = 1e300;
  for (int i = 0; i <= 400; ++i) {
    for (int j = 0; j <= 400; ++j) {
      const Real th = kPi * i / 400;
      const Real ph = 2 * kPi * j / 400;
      const Vec3 x =
          c + Vec3{3 * std::sin(th) * std::cos(ph), 2 * std::sin(th) * std::sin(ph), std::cos(th)};
      nearest = std::min(nearest, length(x - p));
    }
  }
  EXPECT_LE(d, nearest + 1e-12);
  EXPECT_NEAR(d, nearest, 2e-3);
  EXPECT_NEAR(e.volume(), 4.0 / 3.0 * kPi * 6, 1e-12);
  std::printf("ellipsoid: distance %.9f, nearest sampled surface point %.9f\n", d, nearest);
}

TEST(Region3, CsgHalvesQuartersUnionDifference) {
  const Region3 cyl = Region3::cylinder(Axis3::Z, {0, 0, 0}, 2, 1);
  const Region3 quarter =
      cyl & Region3::halfSpace(Axis3::X, 0, true) & Region3::halfSpace(Axis3::Y, 0, true);
  EXPECT_TRUE(quarter.contains({0.5, 0.5, 0}));
  EXPECT_FALSE(quarter.contains({-0.1, 0.5, 0}));
  EXPECT_FALSE(quarter.contains({0.5, -0.1, 0}));
  EXPECT_NEAR(quarter.signedDistance({0.2, 0.5, 0}), -0.2, 1e-12);  // the cut x = 0
  EXPECT_NEAR(quarter.signedDistance({-0.3, 0.5, 0}), 0.3, 1e-12);
  const Box3 qb = quarter.bounds();
  EXPECT_DOUBLE_EQ(qb.lo.x, 0);
  EXPECT_DOUBLE_EQ(qb.lo.y, 0);
  EXPECT_DOUBLE_EQ(qb.hi.x, 1);
  const Real qv = quarter.volume(200);
  EXPECT_NEAR(qv, kPi * 2 / 4, 2e-3 * qv);
  // A plane through any normal: keeps (x - p) . n <= 0.
  const Region3 h = Region3::halfSpace({1, 1, 1}, {1, 1, 1});
  EXPECT_NEAR(h.signedDistance({0, 0, 0}), -std::sqrt(3.0), 1e-12);
  // Union of two boxes, and a box minus a cylinder.
  const Region3 u = Region3::box({0, 0, 0}, {1, 1, 1}) | Region3::box({2, 0, 0}, {3, 1, 1});
  EXPECT_TRUE(u.contains({2.5, 0.5, 0.5}));
  EXPECT_FALSE(u.contains({1.5, 0.5, 0.5}));
  EXPECT_NEAR(u.signedDistance({1.5, 0.5, 0.5}), 0.5, 1e-12);
  EXPECT_NEAR(u.volume(300), 2, 1e-9);  // cells aligned with the faces: exact
  const Region3 d =
      Region3::box({-2, -2, -2}, {2, 2, 2}) - Region3::cylinder(Axis3::X, {0, 0, 0}, 10, 1);
  EXPECT_FALSE(d.contains({0, 0.5, 0}));
  EXPECT_TRUE(d.contains({0, 1.5, 0}));
  EXPECT_NEAR(d.signedDistance({0, 1.25, 0}), -0.25, 1e-12);
  EXPECT_NEAR(d.signedDistance({0, 0.5, 0}), 0.5, 1e-12);
  const Real dv = d.volume(200);
  EXPECT_NEAR(dv, 64 - kPi * 4, 2e-3 * dv);
  std::printf("quarter cylinder volume %.6f (exact %.6f); box minus cylinder %.6f (exact %.6f)\n",
              qv, kPi / 2, dv, 64 - 4 * kPi);
}

TEST(Lattice3, SimpleCubicInABoxHasSixNeighbours) {
  const Real r = 1;
  const Region3 box = Region3::box({0, 0, 0}, {10, 12, 14});
  const SphereLattice l = fillLattice3(box, {Lattice3Kind::SimpleCubic, r});
  ASSERT_EQ(l.centre.size(), 5u * 6u * 7u);
  const std::vector<int> n = touching(l.centre, l.radius, 1e-9);
  int interior = 0;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (box.signedDistance(l.centre[i]) < -1.5 * r) {
      ++interior;
      EXPECT_EQ(n[i], 6) << i;
    }
    EXPECT_LE(box.signedDistance(l.centre[i]), -r + 1e-9);
  }
  EXPECT_EQ(interior, 3 * 4 * 5);
  std::printf("simple cubic: %zu spheres, %d interior with 6 neighbours\n", l.centre.size(),
              interior);
}

void closePacked(Lattice3Kind kind, const char* name) {
  const Real r = 1;
  const Region3 box = Region3::box({0, 0, 0}, {24, 24, 24});
  const SphereLattice l = fillLattice3(box, {kind, r});
  const std::vector<int> n = touching(l.centre, l.radius, 1e-9);
  int interior = 0;
  for (std::size_t i = 0; i < n.size(); ++i) {
    if (box.signedDistance(l.centre[i]) < -2.5 * r) {
      ++interior;
      EXPECT_EQ(n[i], 12) << name << " sphere " << i;
    }
  }
  EXPECT_GT(interior, 100);
  // Packing fraction in an interior box of whole cells (centres counted
  // in a half-open box shifted by a quarter cell off the lattice planes).
  const Vec3 cell = kind == Lattice3Kind::Fcc
                        ? Vec3{2 * std::sqrt(2.0), 2 * std::sqrt(2.0), 2 * std::sqrt(2.0)}
                        : Vec3{2, 2 * std::sqrt(3.0), 4 * std::sqrt(2.0 / 3.0)};
  const Vec3 lo = Vec3{r, r, r} + cell - 0.25 * cell;
  const Vec3 hi = lo + 3 * cell;
  int inside = 0;
  for (const Vec3& p : l.centre) {
    inside += p.x >= lo.x && p.x < hi.x && p.y >= lo.y && p.y < hi.y && p.z >= lo.z && p.z < hi.z;
  }
  const Real fraction = inside * 4.0 / 3.0 * kPi * r * r * r / (27 * cell.x * cell.y * cell.z);
  EXPECT_NEAR(fraction, kPi / (3 * std::sqrt(2.0)), 1e-12);
  std::printf("%s: %zu spheres, %d interior with 12 neighbours, packing fraction %.6f (%.6f)\n",
              name, l.centre.size(), interior, fraction, kPi / (3 * std::sqrt(2.0)));
}

TEST(Lattice3, FccHasTwelveNeighboursAndClosePackedFraction) {
  closePacked(Lattice3Kind::Fcc, "FCC");
}

TEST(Lattice3, HcpHasTwelveNeighboursAndClosePackedFraction) {
  closePacked(Lattice3Kind::Hcp, "HCP");
}

TEST(Lattice3, JitterIsSeededAndOffByDefault) {
  const Region3 box = Region3::box({0, 0, 0}, {10, 10, 10});
  Lattice3Params p{Lattice3Kind::SimpleCubic, 1};
  const SphereLattice plain = fillLattice3(box, p);
  p.jitter = 0.01;
  const SphereLattice a = fillLattice3(box, p);
  const SphereLattice b = fillLattice3(box, p);
  ASSERT_EQ(a.centre.size(), plain.centre.size());
  EXPECT_EQ(a.centre, b.centre);
  Real largest = 0;
  for (std::size_t i = 0; i < a.centre.size(); ++i) {
    const Vec3 d = a.centre[i] - plain.centre[i];
    largest = std::max({largest, std::abs(d.x), std::abs(d.y), std::abs(d.z)});
  }
  EXPECT_GT(largest, 0);
  EXPECT_LE(largest, 0.01);
  p.seed = 2;
  EXPECT_NE(fillLattice3(box, p).centre, a.centre);
}

namespace {

SpherePackParams smallParams(std::uint64_t seed) {
  SpherePackParams p;
  p.sizes = SizeDistribution::uniform(1, 1.5);
  p.seed = seed;
  return p;
}

void expectSound(const Region3& region, const SpherePack& pack, const SpherePackParams& params,
                 const char* name) {
  const SpherePackStats& s = pack.stats;
  std::printf(
      "%s: %zu spheres (%zu removed at jamming), porosity %.4f, coordination %.3f all / %.3f "
      "interior (%zu interior), max overlap/R %.3g, max crossing %.3g, KS %.4f, fabric %.4f %.4f "
      "%.4f (anisotropy %.4f), %zu iterations\n",
      name, s.count, s.removed, s.porosity, s.meanCoordination, s.interiorCoordination,
      s.interiorCount, s.maxOverlapRatio, s.maxCrossing, s.ksDistance, s.fabric[0], s.fabric[1],
      s.fabric[2], s.anisotropy, s.iterations);
  EXPECT_TRUE(s.converged);
  EXPECT_GT(s.count, 0u);
  // The tolerance is 5e-4 r_min on the overlap, 1e-3 r_min accepted.
  EXPECT_LT(s.maxOverlapRatio, 1e-3);
  for (std::size_t i = 0; i < pack.centre.size(); ++i) {
    ASSERT_TRUE(region.contains(pack.centre[i])) << name << " sphere " << i;
    ASSERT_LE(region.signedDistance(pack.centre[i]) + pack.radius[i], 0) << name << " " << i;
    ASSERT_GE(pack.radius[i], params.sizes.minRadius());
    ASSERT_LE(pack.radius[i], params.sizes.maxRadius());
  }
}

}  // namespace

TEST(Packing3, RandomBoxIsDenseSoundAndReproducible) {
  // About 4500 spheres: big enough for the wall layers, which are looser,
  // to leave the porosity within [0.34, 0.42].
  const Region3 box = Region3::box({0, 0, 0}, {40, 40, 40});
  const SpherePackParams params = smallParams(7);
  const SpherePack a = packSpheres(box, params);
  expectSound(box, a, params, "box");
  EXPECT_GE(a.stats.porosity, 0.34);
  EXPECT_LE(a.stats.porosity, 0.42);
  // Stratified radii: within 1/N of the distribution, plus the removals.
  EXPECT_LT(a.stats.ksDistance, 0.03);
  EXPECT_NEAR(a.stats.fabric[0] + a.stats.fabric[1] + a.stats.fabric[2], 1, 1e-12);
  const SpherePack b = packSpheres(box, params);
  ASSERT_EQ(a.centre.size(), b.centre.size());
  EXPECT_EQ(a.centre, b.centre);
  EXPECT_EQ(a.radius, b.radius);
  const Region3 small = Region3::box({0, 0, 0}, {15, 15, 15});
  const SpherePack c = packSpheres(small, smallParams(8));
  const SpherePack d = packSpheres(small, smallParams(9));
  EXPECT_NE(c.centre, d.centre);
}

TEST(Packing3, QuarterCylinderKeepsOutOfTheCut) {
  const Region3 quarter = Region3::cylinder(Axis3::Z, {0, 0, 0}, 20, 20) &
                          Region3::halfSpace(Axis3::X, 0, true) &
                          Region3::halfSpace(Axis3::Y, 0, true);
  const SpherePackParams params = smallParams(3);
  const SpherePack p = packSpheres(quarter, params);
  expectSound(quarter, p, params, "quarter cylinder");
  for (const Vec3& c : p.centre) {
    ASSERT_GE(c.x, 1);
    ASSERT_GE(c.y, 1);
  }
  // A small shape, mostly boundary layer: looser than the bulk.
  EXPECT_LE(p.stats.porosity, 0.5);
}

TEST(Packing3, DropletShapeLeavesTheFibreEmpty) {
  // The microbond droplet: an ellipsoid of semi-axes a along x and b in y, z,
  // minus the fibre, a cylinder of radius rf along x through it.
  const Real a = 16;
  const Real b = 11;
  const Real rf = 3;
  const Region3 fibre = Region3::cylinder(Axis3::X, {0, 0, 0}, 4 * a, rf);
  const Region3 droplet = Region3::ellipsoid({0, 0, 0}, {a, b, b}) - fibre;
  const SpherePackParams params = smallParams(5);
  const SpherePack p = packSpheres(droplet, params);
  expectSound(droplet, p, params, "droplet");
  for (std::size_t i = 0; i < p.centre.size(); ++i) {
    const Vec3 c = p.centre[i];
    ASSERT_GE(std::hypot(c.y, c.z), rf + p.radius[i]) << i;
    ASSERT_LE(ellipsoidSignedDistance(c, {0, 0, 0}, {a, b, b}), -p.radius[i]) << i;
  }
  // A thin shell (3 diameters thick), mostly boundary layer: looser.
  EXPECT_LE(p.stats.porosity, 0.5);
}

TEST(Packing3, RejectsBadInput) {
  const Region3 box = Region3::box({0, 0, 0}, {10, 10, 10});
  SpherePackParams p = smallParams(1);
  p.porosity = 0.1;
  EXPECT_THROW(packSpheres(box, p), std::invalid_argument);
  EXPECT_THROW(packSpheres(Region3::halfSpace(Axis3::X, 0, true), smallParams(1)),
               std::invalid_argument);
}

TEST(Packing3, MeasuresALatticeInAnUnboundedRegion) {
  // Simple cubic spheres of radius 1 (5 x 5 x 5, centres at odd
  // coordinates) in the half-space z <= 10: 300 touching pairs, no overlap.
  // Interior spheres (> 2 R_max inside) are the layers z = 1 to 7; their
  // contacts: 80 along x, 80 along y and 100 along z (4 layer pairs x 25).
  const SphereLattice l =
      fillLattice3(Region3::box({0, 0, 0}, {10, 10, 10}), {Lattice3Kind::SimpleCubic, 1});
  SpherePackParams p = smallParams(1);
  p.sizes = SizeDistribution::uniform(1, 1);
  const SpherePackStats s =
      measureSpherePack(Region3::halfSpace(Axis3::Z, 10, false), p, l.centre, l.radius);
  EXPECT_EQ(s.contactCount, 3u * 4u * 5u * 5u);
  EXPECT_NEAR(s.maxOverlapRatio, 0, 1e-12);
  EXPECT_EQ(s.interiorCount, 100u);
  EXPECT_NEAR(s.fabric[0], 100.0 / 260.0, 1e-12);
  EXPECT_NEAR(s.fabric[1], 80.0 / 260.0, 1e-12);
  EXPECT_NEAR(s.fabric[2], 80.0 / 260.0, 1e-12);
  EXPECT_NEAR(s.anisotropy, 20.0 / 260.0, 1e-12);
  EXPECT_EQ(s.regionVolume, 0) << "an unbounded region has no volume";
}

TEST(Packing3, FabricEigenvaluesOfKnownTensors) {
  const auto e = symmetricEigenvalues(2, 2, 2, 1, 1, 1);  // eigenvalues 4, 1, 1
  EXPECT_NEAR(e[0], 4, 1e-12);
  EXPECT_NEAR(e[1], 1, 1e-12);
  EXPECT_NEAR(e[2], 1, 1e-12);
  const auto d = symmetricEigenvalues(0.2, 0.5, 0.3, 0, 0, 0);
  EXPECT_DOUBLE_EQ(d[0], 0.5);
  EXPECT_DOUBLE_EQ(d[2], 0.2);
}
