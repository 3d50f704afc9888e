// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Random dense packing of spheres in a 3D region (docs/models.md, "3D
// specimens"), by radius growth with overlap relaxation:
//
// 1. The sphere count follows from the target porosity and the region's
//    volume. The radii are drawn stratified from the requested distribution
//    (the k-th of N radii from the k-th of N equal quantile intervals, then
//    shuffled), so that their Kolmogorov distance to it stays below 1/N.
// 2. The centres are drawn uniformly in the region with the spheres shrunk
//    to a fraction s0 of their radii (no overlap check: overlaps are cheap to
//    relax at that density).
// 3. The radii are grown in small steps back to nominal; after each step the
//    harmonic overlap energy (sphere-sphere, and sphere-boundary through
//    Region3::signedDistance) is minimised by FIRE (Bitzek et al. 2006) on a
//    Verlet neighbour list built on a cell grid, until the largest overlap is
//    below a stage tolerance; at nominal radii, until every overlap and every
//    boundary crossing is below the final tolerance. Where a stage does not
//    converge (the growth jams before the nominal radii), random spheres are
//    removed down to 0.5 % below the jammed solid fraction and the growth
//    goes on from the last relaxed stage. Spheres still crossing the
//    boundary at the end are moved inside along the distance's gradient.
//
// Serial and deterministic: the result depends only on the region and the
// parameters (std::mt19937_64 with fixed-order draws), bit for bit.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/vec3.h"
#include "specimen/packing.h"
#include "specimen/region3.h"

namespace debond {

struct SpherePackParams {
  /// Radii distribution (tabulated, cumulative by number; packing.h).
  SizeDistribution sizes = SizeDistribution::uniform(1e-6, 1.5e-6);
  /// Target porosity 1 - (sphere volume) / (region volume), in [0.35, 0.7].
  /// Below about 0.36 the growth jams before the nominal radii.
  Real porosity = 0.38;
  /// Gap below which two spheres count as touching (unit: m); 0 means 1e-3 r_min.
  Real contactTolerance = 0;
  /// Largest overlap and boundary crossing accepted at the end (unit: m); 0
  /// means 5e-4 r_min.
  Real overlapTolerance = 0;
  /// Fraction of the nominal radii the spheres are inserted at, in (0, 1].
  Real initialScale = 0.6;
  /// Radius growth per stage (a factor > 1).
  Real growthFactor = 1.01;
  /// Cap on the FIRE iterations of the whole packing.
  std::size_t maxIterations = 200000;
  std::uint64_t seed = 1;  ///< same seed, same packing, bit for bit
  /// Readable problems, empty if valid.
  std::vector<std::string> validate() const;
};

/// Figures of a sphere packing, measured on the final packing.
struct SpherePackStats {
  std::size_t count = 0;
  Real regionVolume = 0;  ///< (unit: m^3), Region3::volume()
  Real solidVolume = 0;   ///< sum of (4/3) pi r^3 (unit: m^3)
  Real targetPorosity = 0;
  Real porosity = 0;          ///< 1 - solidVolume / regionVolume
  Real contactTolerance = 0;  ///< gap counted as a contact (unit: m)
  std::size_t contactCount = 0;
  Real meanCoordination = 0;      ///< 2 contacts / spheres, all spheres
  Real interiorCoordination = 0;  ///< contacts per interior sphere (> 2 r_max inside)
  std::size_t interiorCount = 0;
  std::size_t interiorRattlers = 0;  ///< interior spheres with no contact
  Real maxOverlapRatio = 0;          ///< max over pairs of overlap / min(r_i, r_j), >= 0
  Real maxCrossing = 0;              ///< largest boundary crossing (unit: m), >= 0
  Real ksDistance = 0;  ///< Kolmogorov distance of the radii to the requested distribution
  /// Eigenvalues of the fabric tensor F = (1/Nc) sum n (x) n over the
  /// contacts of interior spheres, largest first (trace 1; 1/3 each if isotropic).
  std::array<Real, 3> fabric = {0, 0, 0};
  Real anisotropy = 0;         ///< fabric[0] - fabric[2]: 0 isotropic, 1 all normals parallel
  std::size_t iterations = 0;  ///< FIRE iterations (packSpheres only)
  std::size_t stages = 0;      ///< growth stages (packSpheres only)
  std::size_t removed = 0;     ///< spheres removed where the growth jammed (packSpheres only)
  bool converged = false;      ///< final tolerance reached (packSpheres only)
};

struct SpherePack {
  std::vector<Vec3> centre;  ///< (unit: m)
  std::vector<Real> radius;  ///< (unit: m)
  SpherePackStats stats;
};

/// Pack spheres into `region` (bounded, non-empty). Deterministic: depends
/// only on the arguments. Throws std::invalid_argument if params.validate()
/// finds problems or the region is unbounded or too small for one sphere.
SpherePack packSpheres(const Region3& region, const SpherePackParams& params);

/// Measure a sphere packing (any, not only ours).
SpherePackStats measureSpherePack(const Region3& region, const SpherePackParams& params,
                                  const std::vector<Vec3>& centre, const std::vector<Real>& radius);

/// Eigenvalues of the symmetric 3 x 3 matrix (xx, yy, zz, xy, xz, yz),
/// largest first (closed form, trigonometric).
std::array<Real, 3> symmetricEigenvalues(Real xx, Real yy, Real zz, Real xy, Real xz, Real yz);

}  // namespace debond
