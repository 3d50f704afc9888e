// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Random dense packing of discs in a region (MODELS.md section 5).
//
// Method: a constructive advancing-front packing (after Feng, Han and Owen
// 2003). Discs grow outwards from a start point; each new disc, its radius
// drawn from the size distribution, is placed tangent to two existing discs
// (or to one disc and the region's boundary) at the free position closest to
// the start point, around the front disc closest to it. Every disc is
// therefore born touching two neighbours and nothing is ever placed
// overlapping, so the packing has no locked-in overlaps and needs no
// relaxation, and contacts are exact tangencies (gaps ~1e-15 R), far inside any
// contact tolerance used when installing bonds. The porosity is steered to the
// target while the front advances: each placement compares the tangent-to-two
// position with the densest (three-contact) positions for radii taken from a
// short queue of drawn radii, and a feedback on the running porosity decides how
// greedily to fill, which keeps the radii distribution (every drawn radius is
// eventually placed) and reaches the target within a few thousandths.
// Isolated discs are removed at the end and counted.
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
  /// Readable problems, empty if the table is valid.
  std::vector<std::string> validate() const;
};

struct PackingParams {
  SizeDistribution sizes = SizeDistribution::uniform(1e-6, 1.5e-6);
  Real porosity = 0.16;            ///< target 2D porosity, in [0.12, 0.3]
  Real porosityTolerance = 0.01;   ///< accepted |achieved - target|
  /// Gap below which two discs count as touching (unit: m); 0 means 1e-3 r_min.
  Real contactTolerance = 0;
  std::uint64_t seed = 1;          ///< same seed, same packing, bit for bit
  /// Where the front starts (unit: m); default: the deepest point of the region.
  std::optional<Vec2> start;
  /// Readable problems, empty if valid.
  std::vector<std::string> validate() const;
};

/// What the packer achieved, measured on the final packing.
struct PackingReport {
  std::size_t particleCount = 0;
  Real regionArea = 0;          ///< (unit: m^2)
  Real targetPorosity = 0;
  Real porosity = 0;            ///< 1 - sum(pi r^2) / regionArea
  Real contactTolerance = 0;    ///< gap counted as a contact (unit: m)
  std::size_t contactCount = 0;
  Real meanCoordination = 0;    ///< 2 contacts / particles, all particles
  Real interiorCoordination = 0;  ///< the same over interior particles (> 2 r_max inside)
  std::size_t interiorCount = 0;
  std::uint32_t minInteriorContacts = 0;  ///< fewest contacts of an interior particle
  std::size_t floatersRemoved = 0;  ///< interior discs with < 2 contacts, other discs with 0
  Real maxOverlapRatio = 0;     ///< max over contacts of overlap / min(r_i, r_j), >= 0
  Real maxCrossing = 0;         ///< largest boundary crossing of a disc (unit: m), >= 0
  Real radiusMean = 0;          ///< (unit: m)
  Real radiusMin = 0;           ///< (unit: m)
  Real radiusMax = 0;           ///< (unit: m)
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

}  // namespace debond
