// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Random dense packing against docs/models.md section 5, on about 2000 discs for
// every region shape and two radius ranges at the PFC porosity of 0.16:
// porosity, coordination, no floaters, no overlaps (so no locked-in contact
// forces), nothing across the boundary, the radii on the asked distribution,
// no room left for another disc; and determinism and isotropy.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "specimen/densify.h"
#include "specimen/groups.h"
#include "specimen/packing.h"

namespace debond {
namespace {

constexpr Real kUm = 1e-6;

struct Shape {
  std::string name;
  Region region;
};

// Shapes of about 12000 um^2 (times scale^2), so about 2000 discs of [1, 1.5] um.
std::vector<Shape> shapes(Real scale) {
  const Real s = scale * kUm;
  return {
      {"rectangle", Region::rectangle({0, 0}, {110 * s, 110 * s})},
      {"ellipse", Region::ellipse({0, 0}, {70 * s, 55 * s})},
      {"half-ellipse", Region::halfEllipse({0, 0}, {90 * s, 85 * s}, Axis::Y, 0)},
      {"fibre strip + droplet", Region::rectangle({-170 * s, 0}, {120 * s, 14.17 * s}) |
                                    Region::halfEllipse({0, 0}, {90 * s, 70 * s}, Axis::Y, 0)},
      {"plate with hole", Region::rectangle({0, 0}, {120 * s, 110 * s}) -
                              Region::ellipse({60 * s, 55 * s}, {25 * s, 15 * s})},
  };
}

// Largest number of disjoint spots where one more smallest disc would fit: a
// grid of trial centres 0.1 r_min apart, brute force over nearby discs.
int freeSpots(const Region& region, const Packing& p, Real rMin) {
  const Box box = region.bounds();
  const Real cell = 4 * rMin;
  const auto nx = static_cast<int>(box.width() / cell) + 1;
  const auto ny = static_cast<int>(box.height() / cell) + 1;
  std::vector<std::vector<std::size_t>> bins(static_cast<std::size_t>(nx * ny));
  auto binOf = [&](Vec2 q) {
    const int x = std::clamp(static_cast<int>((q.x - box.lo.x) / cell), 0, nx - 1);
    const int y = std::clamp(static_cast<int>((q.y - box.lo.y) / cell), 0, ny - 1);
    return std::pair{x, y};
  };
  for (std::size_t k = 0; k < p.pos.size(); ++k) {
    const auto [x, y] = binOf(p.pos[k]);
    bins[static_cast<std::size_t>(y * nx + x)].push_back(k);
  }
  std::vector<Vec2> spots;
  for (Real y = box.lo.y; y <= box.hi.y; y += 0.1 * rMin) {
    for (Real x = box.lo.x; x <= box.hi.x; x += 0.1 * rMin) {
      const Vec2 q{x, y};
      if (!region.contains(q, rMin)) continue;
      bool free = true;
      const auto [bx, by] = binOf(q);
      for (int j = std::max(by - 1, 0); j <= std::min(by + 1, ny - 1) && free; ++j) {
        for (int i = std::max(bx - 1, 0); i <= std::min(bx + 1, nx - 1) && free; ++i) {
          for (std::size_t k : bins[static_cast<std::size_t>(j * nx + i)]) {
            if (length(p.pos[k] - q) < p.radius[k] + rMin) {
              free = false;
              break;
            }
          }
        }
      }
      bool counted = false;
      for (Vec2 s : spots) counted = counted || length(s - q) < 2 * rMin;
      if (free && !counted) spots.push_back(q);
    }
  }
  return static_cast<int>(spots.size());
}

void expectSoundPacking(const std::string& name, const Region& region, const PackingParams& params,
                        const Packing& p) {
  SCOPED_TRACE(name);
  const PackingReport& r = p.report;
  std::printf(
      "%-22s %zu discs, porosity %.4f (bulk %.4f), coordination %.3f, min interior %u, "
      "max overlap/R %.2g, Kolmogorov %.4f, anisotropy %.3f%s\n",
      name.c_str(), r.particleCount, r.porosity, r.bulkPorosity, r.meanCoordination,
      r.minInteriorContacts, r.maxOverlapRatio, r.sizeDeviation, r.anisotropy,
      r.densified ? ", densified" : "");
  const Real rMin = params.sizes.minRadius();
  const Real rMax = params.sizes.maxRadius();
  EXPECT_GT(r.particleCount, 1500u);
  EXPECT_LT(r.particleCount, 2600u);
  EXPECT_NEAR(r.porosity, params.porosity, 0.01);
  EXPECT_GE(r.meanCoordination, 3.5);
  EXPECT_GE(r.minInteriorContacts, 2u);
  EXPECT_LT(r.maxOverlapRatio, 1e-9);
  EXPECT_LE(r.maxCrossing, 1e-9 * rMin);
  EXPECT_LT(r.sizeDeviation, 0.03);
  EXPECT_GE(r.radiusMin, rMin);
  EXPECT_LE(r.radiusMax, rMax);
  EXPECT_TRUE(r.ok()) << (r.problems.empty() ? "" : r.problems.front());
  // The report agrees with an independent count.
  const auto contacts = findContacts(p.pos, p.radius, r.contactTolerance);
  EXPECT_EQ(contacts.size(), r.contactCount);
  EXPECT_DOUBLE_EQ(porosity(p.radius, region.area()), r.porosity);
  EXPECT_LE(freeSpots(region, p, rMin), 1);
}

TEST(Packing, EveryShapeMeetsTheCriteriaWithRadii1To2) {
  PackingParams params;
  params.sizes = SizeDistribution::uniform(1 * kUm, 2 * kUm);
  params.porosity = 0.16;
  for (const Shape& s : shapes(1.22)) {
    expectSoundPacking(s.name, s.region, params, packDiscs(s.region, params));
  }
}

// Radii [1, 1.5] um (the paper's): the advancing front alone stays near 0.17,
// so these packings are densified (densify.h). The shapes with the most
// boundary per area (the fibre strip, the plate with a hole) jam at up to
// 0.167 at this size, outside the default tolerance of 0.005: 0.01 here.
TEST(Packing, EveryShapeMeetsTheCriteriaWithRadii1To1p5) {
  PackingParams params;
  params.sizes = SizeDistribution::uniform(1 * kUm, 1.5 * kUm);
  params.porosity = 0.16;
  params.porosityTolerance = 0.01;
  for (const Shape& s : shapes(1.0)) {
    expectSoundPacking(s.name, s.region, params, packDiscs(s.region, params));
  }
}

// The default packing (radii [1, 1.5] um, porosity 0.16) of a 110 um square,
// made once for the tests below.
const Packing& denseSquare() {
  static const Packing p = packDiscs(Region::rectangle({0, 0}, {110 * kUm, 110 * kUm}), {});
  return p;
}

// A rectangle of aspect 2 sized for 2000 discs at the default porosity 0.16
// reaches it within the default tolerance 0.005 (the growth jams there at
// 0.1655 with the removal's margin; the second growth with a quarter of it
// reaches it), with a mean coordination of at least 3.6. The larger sizes
// (10 000 to 100 000 discs) are measured by `debond_pack_bench --sizes`.
TEST(Packing, RectangleOf2000DiscsMeetsTheTargetWithinTheDefaultTolerance) {
  const PackingParams params;
  EXPECT_EQ(params.porosityTolerance, 0.005);
  const Real discArea = kPi * params.sizes.meanSquareRadius();
  const Real height = std::sqrt(2000 * discArea / (1 - params.porosity) / 2);
  const Region region = Region::rectangle({0, 0}, {2 * height, height});
  const Packing p = packDiscs(region, params);
  const PackingReport& r = p.report;
  std::printf("2000-disc rectangle: %zu discs, porosity %.4f (bulk %.4f), coordination %.3f\n",
              r.particleCount, r.porosity, r.bulkPorosity, r.meanCoordination);
  EXPECT_NEAR(r.porosity, 0.16, 0.005);
  EXPECT_GE(r.meanCoordination, 3.6);
  EXPECT_TRUE(r.ok()) << (r.problems.empty() ? "" : r.problems.front());
  EXPECT_DOUBLE_EQ(porosity(p.radius, region.area()), r.porosity);
}

// The press closes gaps however far from the boundary they are: a dense
// packing and its square dilated affinely by 0.3 % about the centre (every
// contact opened by 0.3 % of r_i + r_j, where 1e-3 r_min counts as a contact)
// is pressed back together, overlap-free and inside.
TEST(Packing, PressClosesGapsEverywhere) {
  const PackingParams params;
  const Packing& dense = denseSquare();
  const Real f = 1.003;
  const Vec2 centre{55 * kUm, 55 * kUm};
  const Region square = Region::rectangle(centre - f * Vec2{55 * kUm, 55 * kUm},
                                          centre + f * Vec2{55 * kUm, 55 * kUm});
  std::vector<Vec2> pos;
  std::vector<Real> radius = dense.radius;
  for (const Vec2& x : dense.pos) pos.push_back(centre + f * (x - centre));
  const Real tolerance = 1e-3 * params.sizes.minRadius();
  const Real before = meanCoordination(pos.size(), findContacts(pos, radius, tolerance));
  std::size_t steps = 0;
  ASSERT_TRUE(press(square, params, pos, radius, steps));
  const PackingReport r = measurePacking(square, params, pos, radius);
  std::printf(
      "dilated square: coordination %.3f, pressed %.3f, interior %.3f (%zu steps; the "
      "packing %.3f)\n",
      before, r.meanCoordination, r.interiorCoordination, steps, dense.report.meanCoordination);
  // Jammed again: the interior as connected as a packing's; the discs along
  // the boundary, now a gap away from it, have fewer contacts (packDiscs
  // settles them afterwards).
  EXPECT_LT(before, 0.5);
  EXPECT_GE(r.interiorCoordination, 3.6);
  EXPECT_GE(r.meanCoordination, 3.5);
  EXPECT_LT(r.maxOverlapRatio, 1e-6);
  EXPECT_LE(r.maxCrossing, 1e-9 * params.sizes.minRadius());
}

// Installing bonds on a packing turns every overlap into a locked-in contact
// force kn * overlap. For epoxy kn ~ 2 E t and a bond strength sigma 2 R t
// with E / sigma ~ 56, a force below 1 % of the strength needs
// overlap / R < 0.01 sigma / E ~ 1.8e-4; the densified packing must stay
// below 1e-4.
TEST(Packing, DensifiedPackingHasNoLockedInOverlaps) {
  const PackingParams params;
  const Packing& p = denseSquare();
  ASSERT_TRUE(p.report.densified);
  EXPECT_GT(p.report.inserted, 0u);
  EXPECT_LT(p.report.maxOverlapRatio, 1e-4);
  EXPECT_LE(p.report.maxCrossing, 1e-9 * params.sizes.minRadius());
  // An independent check over every overlapping pair against the 1 % bound:
  // force / strength = 2 E t overlap / (sigma 2 R t) = (E / sigma) overlap / R.
  const Real epoxyModulusOverStrength = 56;
  Real worst = 0;
  for (const ContactPair& c : findContacts(p.pos, p.radius, 0)) {
    const Real overlap = -c.gap;
    worst = std::max(worst,
                     epoxyModulusOverStrength * overlap / std::min(p.radius[c.i], p.radius[c.j]));
  }
  EXPECT_LT(worst, 0.01);
  RecordProperty("maxOverlapRatio", std::to_string(p.report.maxOverlapRatio));
  std::printf("densified square: max overlap / R = %.3g, worst locked-in force / strength = %.3g\n",
              p.report.maxOverlapRatio, worst);
}

// The advancing front alone (the density knob fixed) packs once and is not
// densified; it is overlap-free and near, but looser than, random close packing.
TEST(Packing, FixedDensityKnobPacksTheFrontOnly) {
  PackingParams params;
  params.density = 1;
  const Region square = Region::rectangle({0, 0}, {110 * kUm, 110 * kUm});
  const Packing p = packDiscs(square, params);
  EXPECT_EQ(p.report.attempts, 1);
  EXPECT_FALSE(p.report.densified);
  EXPECT_LT(p.report.porosity, 0.18);
  EXPECT_GT(p.report.porosity, 0.16);
  EXPECT_LT(p.report.maxOverlapRatio, 1e-9);
}

TEST(Packing, PorositySearchHitsAnIntermediateTarget) {
  PackingParams params;
  params.porosity = 0.182;
  params.porosityTolerance = 0.004;
  const Region square = Region::rectangle({0, 0}, {110 * kUm, 110 * kUm});
  const Packing p = packDiscs(square, params);
  EXPECT_NEAR(p.report.porosity, 0.182, 0.004);
  EXPECT_GE(p.report.attempts, 2);
  EXPECT_LT(p.report.density, 1);
}

TEST(Packing, SameSeedIsBitIdenticalAndOtherSeedDiffers) {
  PackingParams params;
  params.porosity = 0.16;
  const Region r = Region::rectangle({-24 * kUm, 0}, {24 * kUm, 36 * kUm}) |
                   Region::halfEllipse({0, 0}, {18 * kUm, 48 * kUm}, Axis::Y, 0);
  params.seed = 7;
  const Packing a = packDiscs(r, params);
  const Packing b = packDiscs(r, params);
  params.seed = 8;
  const Packing c = packDiscs(r, params);
  EXPECT_TRUE(a.report.densified);
  ASSERT_EQ(a.pos.size(), b.pos.size());
  for (std::size_t k = 0; k < a.pos.size(); ++k) {
    ASSERT_EQ(a.pos[k].x, b.pos[k].x);
    ASSERT_EQ(a.pos[k].y, b.pos[k].y);
    ASSERT_EQ(a.radius[k], b.radius[k]);
  }
  EXPECT_TRUE(a.pos.size() != c.pos.size() || a.pos != c.pos || a.radius != c.radius);
  EXPECT_NE(a.radius[5], c.radius[5]);
}

TEST(Packing, ContactNormalsAreIsotropic) {
  const Packing& p = denseSquare();
  EXPECT_TRUE(p.report.densified);
  EXPECT_LT(p.report.anisotropy, 0.1);
  // Also in a quarter of the square, away from the centre of the sweep.
  std::vector<std::uint8_t> mask(p.pos.size(), 0);
  for (std::size_t k = 0; k < p.pos.size(); ++k) {
    mask[k] = p.pos[k].x > 8 * kUm && p.pos[k].x < 55 * kUm && p.pos[k].y > 8 * kUm &&
              p.pos[k].y < 55 * kUm;
  }
  const auto contacts = findContacts(p.pos, p.radius, p.report.contactTolerance);
  EXPECT_LT(fabricTensor(p.pos, contacts, mask).anisotropy, 0.1);
}

TEST(Packing, TabulatedSizeDistributionIsFollowed) {
  PackingParams params;
  params.sizes.table = {{1 * kUm, 0}, {1.2 * kUm, 0.5}, {2 * kUm, 1}};
  params.porosity = 0.165;
  const Region square = Region::rectangle({0, 0}, {120 * kUm, 120 * kUm});
  const Packing p = packDiscs(square, params);
  EXPECT_LT(p.report.sizeDeviation, 0.03);
  std::size_t below = 0;
  for (Real r : p.radius) below += r <= 1.2 * kUm;
  EXPECT_NEAR(static_cast<Real>(below) / p.radius.size(), 0.5, 0.03);
  EXPECT_GE(p.report.meanCoordination, 3.5);
  EXPECT_NEAR(params.sizes.meanSquareRadius(),
              (0.5 * (1 + 1.2 + 1.44) / 3 + 0.5 * (1.44 + 2.4 + 4) / 3) * kUm * kUm, 1e-24);
}

TEST(Packing, InvalidParametersAreRejectedWithReadableMessages) {
  PackingParams params;
  params.sizes.table = {{2 * kUm, 0}, {1 * kUm, 1}};
  params.porosity = 0.9;
  const auto problems = params.validate();
  EXPECT_GE(problems.size(), 2u);
  EXPECT_THROW(packDiscs(Region::rectangle({0, 0}, {1e-5, 1e-5}), params), std::invalid_argument);
}

}  // namespace
}  // namespace debond
