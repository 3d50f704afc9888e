// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Random dense packing of discs in a region (MODELS.md section 5).
//
// Method: a constructive advancing front (after Feng, Han and Owen 2003) that
// sweeps the region from its boundary inwards: each new disc is placed tangent
// to two existing discs, or to one disc and the boundary, at the free position
// farthest from a centre point, beside the front disc farthest from it.
// Nothing is ever placed overlapping, so there are no locked-in overlaps and no
// relaxation, and every disc is born with two exact contacts (gaps ~1e-15 R;
// mean coordination about 4.3). Sweeping inwards lays the boundary row first
// and deposits the bulk onto it; a front that ends at a wall instead (growth
// from a seed) leaves a loose seam along it, which cost about 0.01 in porosity
// on 2000 discs. A density knob sets how often a placement takes, instead of the
// next drawn radius, the queued radius that best fills its pocket or the
// largest radius in range touching a third obstacle; a histogram check keeps
// the radii on the requested distribution, and a secant search on the knob
// over a few complete packings hits the target porosity. The densest setting
// gives about 0.17 for radii uniform in [1, 1.5] and 0.16 for [1, 2], close to
// the limit of overlap-free random packings (a frictionless soft-disc packing
// compressed to jamming in the same 2000-disc square reached 0.169), so lower
// targets are reported as missed rather than forced with overlaps.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/vec2.h"
#include "specimen/region.h"

namespace debond {

/// One point of a size distribution: the fraction (by number) of discs with a
/// radius at most `radius`.
struct SizePoint {
  Real radius = 0;    ///< (unit: m), > 0
  Real fraction = 0;  ///< cumulative number fraction in [0, 1]
};

/// Radii distribution as a cumulative table by number, linear between points
/// (uniform within each interval). Radius increasing; fractions from 0 to 1.
struct SizeDistribution {
  std::vector<SizePoint> table;

  /// Radii uniform in [rMin, rMax] (unit: m).
  static SizeDistribution uniform(Real rMin, Real rMax);
  Real minRadius() const { return table.empty() ? 0 : table.front().radius; }
  Real maxRadius() const { return table.empty() ? 0 : table.back().radius; }
  /// Mean of r^2 (unit: m^2), exact for the piecewise-uniform table.
  Real meanSquareRadius() const;
  /// Inverse cumulative distribution: the radius at fraction u in [0, 1).
  Real sample(Real u) const;
  /// Cumulative fraction of radii <= r.
  Real cdf(Real r) const;
  /// Readable problems, empty if the table is valid.
  std::vector<std::string> validate() const;
};

struct PackingParams {
  SizeDistribution sizes = SizeDistribution::uniform(1e-6, 1.5e-6);
  Real porosity = 0.16;           ///< target region porosity, in [0.05, 0.4]
  Real porosityTolerance = 0.01;  ///< accepted |achieved - target|
  /// Gap below which two discs count as touching (unit: m); 0 means 1e-3 r_min.
  Real contactTolerance = 0;
  std::uint64_t seed = 1;  ///< same seed, same packing, bit for bit
  /// Centre of the sweep (unit: m): the front ends here. Default: the deepest
  /// point of the region.
  std::optional<Vec2> centre;
  /// Fixed density knob in [-1, 1] (1 densest, 0 plain, -1 loosest); set, it
  /// skips the porosity search and packs once.
  std::optional<Real> density;
  int maxAttempts = 6;  ///< complete packings the porosity search may try, >= 1
  /// Readable problems, empty if valid.
  std::vector<std::string> validate() const;
};

/// What the packer achieved, measured on the final packing.
struct PackingReport {
  std::size_t particleCount = 0;
  Real regionArea = 0;  ///< (unit: m^2)
  Real targetPorosity = 0;
  Real porosity = 0;  ///< 1 - sum(pi r^2) / regionArea
  /// Porosity of the bulk, the part more than 6 r_max inside (disc areas
  /// assigned by centre): the material's own porosity, free of the boundary
  /// layer and the layering next to it; 0 where that part is empty.
  Real bulkPorosity = 0;
  Real bulkArea = 0;          ///< area the bulk porosity is measured on (unit: m^2)
  Real density = 0;           ///< the density knob used, in [-1, 1]
  int attempts = 0;           ///< complete packings made by the porosity search
  Real contactTolerance = 0;  ///< gap counted as a contact (unit: m)
  std::size_t contactCount = 0;
  Real meanCoordination = 0;      ///< 2 contacts / particles, all particles
  Real interiorCoordination = 0;  ///< the same over interior particles (> 2 r_max inside)
  std::size_t interiorCount = 0;
  std::uint32_t minInteriorContacts = 0;  ///< fewest contacts of an interior particle
  std::size_t floatersRemoved = 0;        ///< interior discs with < 2 contacts, others with 0
  Real maxOverlapRatio = 0;               ///< max over pairs of overlap / min(r_i, r_j), >= 0
  Real maxCrossing = 0;                   ///< largest boundary crossing of a disc (unit: m), >= 0
  Real anisotropy = 0;                    ///< fabric anisotropy of interior contacts (groups.h)
  Real radiusMean = 0;                    ///< (unit: m)
  Real radiusMin = 0;                     ///< (unit: m)
  Real radiusMax = 0;                     ///< (unit: m)
  Real sizeDeviation = 0;  ///< max |F_packed(r) - F_requested(r)| (Kolmogorov distance)
  /// Problems against MODELS.md section 5 (porosity, coordination >= 3.5, floaters,
  /// overlaps, crossings); empty when all criteria are met.
  std::vector<std::string> problems;
  bool ok() const { return problems.empty(); }
};

struct Packing {
  std::vector<Vec2> pos;     ///< centres (unit: m)
  std::vector<Real> radius;  ///< (unit: m)
  PackingReport report;
};

/// Pack discs into `region`. Deterministic: depends only on the arguments.
/// Throws std::invalid_argument if params.validate() finds problems.
Packing packDiscs(const Region& region, const PackingParams& params);

/// Measure a packing (any, not only ours) against MODELS.md section 5.
PackingReport measurePacking(const Region& region, const PackingParams& params,
                             const std::vector<Vec2>& pos, const std::vector<Real>& radius);

}  // namespace debond
