// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Regular packings of equal spheres filling a 3D region (docs/models.md, "3D
// specimens"): simple cubic (6 touching neighbours), face-centred cubic and
// hexagonal close-packed (12 each, packing fraction pi / (3 sqrt 2)). Only
// spheres lying wholly inside the region are kept; an optional seeded jitter
// moves each centre by a uniform random offset (off by default).
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/vec3.h"
#include "specimen/region3.h"

namespace debond {

enum class Lattice3Kind : std::uint8_t {
  SimpleCubic,  ///< centres on a cubic grid of spacing 2R
  Fcc,          ///< cubic cells of side 2 sqrt(2) R with centres at corners and face centres
  Hcp,          ///< hexagonal layers in x-y (rows 2R apart along x, sqrt(3) R in y), ABAB along z
};

struct Lattice3Params {
  Lattice3Kind kind = Lattice3Kind::SimpleCubic;
  Real radius = 1e-6;  ///< sphere radius R (unit: m), > 0
  /// One lattice centre (unit: m); default the lowest corner of the region's
  /// bounding box plus (R, R, R).
  std::optional<Vec3> origin{};
  /// Each centre moved by an offset uniform in [-jitter, jitter] R per axis
  /// (0: off); spheres then overlap or part by up to 2 sqrt(3) jitter R.
  Real jitter = 0;
  std::uint64_t seed = 1;  ///< seed of the jitter (std::mt19937_64)
};

struct SphereLattice {
  std::vector<Vec3> centre;  ///< (unit: m)
  std::vector<Real> radius;  ///< all equal to the lattice radius (unit: m)
};

/// Fill a bounded `region` with the lattice; spheres ordered by layer (z),
/// then row (y), then x. Throws std::invalid_argument for a radius <= 0, a
/// negative jitter or an unbounded region.
SphereLattice fillLattice3(const Region3& region, const Lattice3Params& params);

}  // namespace debond
