// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Internal to the specimen layer: one complete advancing-front packing at a
// fixed density knob (the method is described at the top of packing.h).
// packDiscs() calls it, possibly several times, and does the clean-up and
// the report.
#pragma once

#include <vector>

#include "core/vec2.h"
#include "specimen/packing.h"
#include "specimen/region.h"

namespace debond {

struct FrontPacking {
  std::vector<Vec2> pos;     ///< centres (unit: m)
  std::vector<Real> radius;  ///< (unit: m)
};

/// Fill `region` from its boundary inwards towards `centre` (unit: m).
/// density in [-1, 1]: 1 densest (pocket discs and best-fitting radii at every
/// placement), 0 radii in draw order, -1 worst-fitting radii (loosest).
FrontPacking packFront(const Region& region, const PackingParams& params, Vec2 centre,
                       Real density);

}  // namespace debond
