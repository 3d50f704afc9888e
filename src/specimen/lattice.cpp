// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Lattice filling: walk the rows of the lattice over the region's bounding
// box and keep the discs the region contains. Positions are computed from
// integer row and column indices (never accumulated), so neighbours are 2R
// apart to round-off and a contact tolerance of 1e-9 R finds them all.
#include "specimen/lattice.h"

#include <cmath>

namespace debond {

LatticePacking fillLattice(const Region& region, LatticeKind kind, Real radius,
                           std::optional<Vec2> origin) {
  LatticePacking out;
  if (!(radius > 0)) return out;
  const Box box = region.bounds();
  const Vec2 o = origin ? *origin : box.lo + Vec2{radius, radius};
  const Real dx = 2 * radius;
  const Real dy = kind == LatticeKind::Square ? 2 * radius : std::sqrt(Real(3)) * radius;
  // Row and column ranges covering the box (one extra either side for the shift).
  const auto rowLo = static_cast<long long>(std::floor((box.lo.y - o.y) / dy)) - 1;
  const auto rowHi = static_cast<long long>(std::ceil((box.hi.y - o.y) / dy)) + 1;
  const auto colLo = static_cast<long long>(std::floor((box.lo.x - o.x) / dx)) - 1;
  const auto colHi = static_cast<long long>(std::ceil((box.hi.x - o.x) / dx)) + 1;
  // A disc touching the boundary exactly must pass despite round-off.
  const Real margin = radius * (1 - 1e-9);
  for (long long row = rowLo; row <= rowHi; ++row) {
    const bool shifted = kind == LatticeKind::Hexagonal && (row % 2 != 0);
    for (long long col = colLo; col <= colHi; ++col) {
      const Vec2 p{o.x + static_cast<Real>(col) * dx + (shifted ? radius : 0),
                   o.y + static_cast<Real>(row) * dy};
      if (region.contains(p, margin)) {
        out.pos.push_back(p);
        out.radius.push_back(radius);
      }
    }
  }
  return out;
}

}  // namespace debond
