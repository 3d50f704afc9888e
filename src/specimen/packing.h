// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Random dense packing of discs in a region (docs/models.md section 5), in two
// stages.
//
// 1. A constructive advancing front (after Feng, Han and Owen 2003) sweeps the
// region from its boundary inwards: each new disc is placed tangent to two
// existing discs, or to one disc and the boundary, at the free position
// farthest from a centre point, beside the front disc farthest from it.
// Nothing is ever placed overlapping, and every disc is born with two exact
// contacts (mean coordination about 4.3). A density knob sets how often a
// placement takes, instead of the next drawn radius, the queued radius that
// best fills its pocket or the largest radius in range touching a third
// obstacle; a histogram check keeps the radii on the requested distribution,
// and a secant search on the knob over a few complete packings hits looser
// targets. Its densest setting gives about 0.17 for radii uniform in [1, 1.5]
// (0.1725 on the microbond specimen; the bulk as loose), below random close
// packing: overlap-free constructive packings are looser than jammed ones.
//
// 2. Where the front misses the target by more than the tolerance, the front
// packing is densified (densify.h) by the jamming protocol: discs drawn from
// the same distribution are added up to the target's solid area, dropped into
// the largest holes of the packing shrunk to packing fraction 0.78, and the
// radii are grown back in steps of 0.1 %, the harmonic overlap energy
// (disc-disc and disc-boundary, Region::signedDistance) minimised by FIRE
// (Bitzek et al. 2006) after each step, under a faint body force away from
// the boundary that consolidates the packing. Near jamming the packing is
// agitated (a short undamped dynamics from random velocities) and, while
// jammed, radii are swapped between neighbours where that lowers the energy
// (the distribution is kept exactly). Where the growth jams before the nominal
// radii, discs are removed from where it jammed (the bulk, or a narrow part or
// corner that jams alone) and the growth goes on. The last step goes 2e-4
// past the nominal radii; after a final pressing from the boundary the radii
// are set to nominal, so that no overlap remains (no locked-in force) while
// the discs that touched keep gaps below 6e-4 r_min, within the contact
// tolerance. Rattlers are then moved against two neighbours of their cage,
// floaters removed and any hole left that fits a disc filled. Where the
// growth jammed and the result misses the tolerance by little, it is grown
// once more with a smaller removal margin; where it did not jam but the mean
// coordination stays below 3.6 (large packings, whose gaps below jamming lie
// too deep for the pressing), the packing is pressed by affine contractions
// (densify.h, press()). Serial and deterministic. Radii [1, 1.5] um reach
// porosity 0.160-0.164 on rectangles of 2000 to 100 000 discs (microbond
// specimen 0.160), up to 0.167 on 2000 discs in shapes with much boundary.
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
  Real porosity = 0.16;            ///< target region porosity, in [0.05, 0.4]
  Real porosityTolerance = 0.005;  ///< accepted |achieved - target|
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
  Real bulkArea = 0;                 ///< area the bulk porosity is measured on (unit: m^2)
  Real density = 0;                  ///< the density knob used, in [-1, 1]
  int attempts = 0;                  ///< complete packings made by the porosity search
  bool densified = false;            ///< the front packing was densified (densify.h)
  bool pressed = false;              ///< and then pressed together (densify.h, press())
  std::size_t inserted = 0;          ///< discs the densification inserted
  std::size_t removedAtJamming = 0;  ///< discs it removed again where the growth jammed
  std::size_t relaxationSteps = 0;   ///< its FIRE and dynamics steps
  std::size_t holesFilled = 0;       ///< discs added into holes left after it
  std::size_t settled = 0;           ///< loose discs moved against their cage
  /// Why a densification was made but its packing not kept, empty otherwise.
  std::string densifyNote;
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
  /// A loaded specimen (a saved world) keeps its discs but not the region they
  /// were packed in: its porosity is then measured over the discs' bounding
  /// box (regionArea is the box's area), which is the region for a rectangle
  /// and an overestimate of the porosity for any other shape.
  bool overBoundingBox = false;
  Real bondCoordination = 0;  ///< 2 bonds / particles (a loaded specimen; 0 otherwise)
  /// Problems against docs/models.md section 5 (porosity, coordination >= 3.5, floaters,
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

/// Measure a packing (any, not only ours) against docs/models.md section 5.
PackingReport measurePacking(const Region& region, const PackingParams& params,
                             const std::vector<Vec2>& pos, const std::vector<Real>& radius);

}  // namespace debond
