// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Internal to the specimen layer: the second packing stage, which densifies an
// advancing-front packing (advancing_front.h) to random close packing (the
// method is described at the top of packing.h), and the clean-up tools that
// packDiscs() applies to its result: hole filling and the settling of loose
// discs. packDiscs() also does the floater removal and the report.
#pragma once

#include <cstdint>
#include <vector>

#include "core/vec2.h"
#include "specimen/packing.h"
#include "specimen/region.h"

namespace debond {

/// Default margin of the removal where the growth jams (see densify()).
inline constexpr Real kRemovalMargin = 0.002;

struct DensePacking {
  std::vector<Vec2> pos;     ///< centres (unit: m)
  std::vector<Real> radius;  ///< nominal radii (unit: m)
  std::size_t added = 0;     ///< discs inserted into the front packing
  std::size_t removed = 0;   ///< discs removed again where the growth jammed
  /// True if the discs grew to their nominal radii with every overlap and
  /// boundary crossing minimised below the final margin, so that the packing
  /// at the nominal radii is overlap-free; pos and radius are meaningful only then.
  bool reached = false;
  std::size_t iterations = 0;  ///< force evaluations (FIRE and dynamics steps), all stages
};

/// Insert discs drawn from params.sizes into the largest holes of the front
/// packing until the solid area reaches `solidArea` (unit: m^2), shrink every
/// radius, grow them back to nominal in small steps, minimising the harmonic
/// overlap energy (disc-disc and disc-boundary) with FIRE after each, and
/// remove discs where the growth jams first. Serial and deterministic:
/// depends only on the arguments.
/// `removalMargin`: the solid fraction removed at a jam beyond what the growth
/// to nominal needs.
DensePacking densify(const Region& region, const PackingParams& params,
                     const std::vector<Vec2>& frontPos, const std::vector<Real>& frontRadius,
                     Real solidArea, Real removalMargin = kRemovalMargin);

/// Press a packing at its nominal radii (overlap-free) together: contract
/// every position towards the discs' centroid by a small strain and relax the
/// overlaps (FIRE, radii 2e-4 above nominal, boundary included), as long as
/// the packing relaxes; halve the strain when it jams, until it jams at
/// strains below 3e-5. The contraction is affine, so it closes the gaps left
/// below jamming everywhere at once, however far from the boundary, where a
/// body force would have to push the free area through the whole packing;
/// the free area gathers in a gap along the boundary. The radii come back at
/// nominal, free of overlaps. Returns false (and leaves the discs as they
/// were) if no contraction relaxed; `iterations` counts its force evaluations.
bool press(const Region& region, const PackingParams& params, std::vector<Vec2>& pos,
           std::vector<Real>& radius, std::size_t& iterations);

/// Fill the holes that another disc of radius r_min would fit into (grid
/// search at 0.2 r_min, refined by hill climbing on the clearance): each gets
/// a disc of a radius drawn from params.sizes, or the largest that fits if
/// that is smaller, placed without overlap. Returns the number added.
std::size_t fillHoles(const Region& region, const PackingParams& params, std::vector<Vec2>& pos,
                      std::vector<Real>& radius);

/// Move each loose disc (fewer than two contacts, gap below `tolerance`,
/// unit: m, for a disc deeper than `interiorDepth` inside; none for the
/// others) to the nearest position within `reach` (unit: m) tangent to two
/// obstacles (two discs, or a disc and the boundary) where it overlaps
/// nothing: the rattlers of a jammed packing come to rest against their cage,
/// keeping the porosity. A few passes; returns the number of moves.
std::size_t settleLooseDiscs(const Region& region, Real tolerance, Real interiorDepth, Real reach,
                             std::vector<Vec2>& pos, const std::vector<Real>& radius);

}  // namespace debond
