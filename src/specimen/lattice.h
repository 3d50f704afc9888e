// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Regular packings of equal discs filling a region (docs/models.md section 5):
// square ("cubic" in the paper, used for the DCB test) and hexagonal. Each
// disc touches its lattice neighbours (4 and 6 of them), and only discs lying
// wholly inside the region are kept.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "core/vec2.h"
#include "specimen/region.h"

namespace debond {

enum class LatticeKind : std::uint8_t {
  Square,     ///< centres on a square grid of spacing 2R
  Hexagonal,  ///< rows 2R apart along x, sqrt(3) R apart along y, odd rows shifted by R
};

struct LatticePacking {
  std::vector<Vec2> pos;     ///< centres (unit: m)
  std::vector<Real> radius;  ///< all equal to the lattice radius (unit: m)
};

/// Fill `region` with a lattice of discs of radius `radius` (unit: m, > 0).
/// `origin` is one lattice centre (unit: m); by default the lower-left corner
/// of the region's bounding box plus (R, R), so that a rectangle is filled
/// edge to edge. Discs are ordered row by row, bottom to top, left to right.
LatticePacking fillLattice(const Region& region, LatticeKind kind, Real radius,
                           std::optional<Vec2> origin = {});

}  // namespace debond
