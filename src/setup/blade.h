// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The microbond vise blade (docs/virtual-tests.md section 6) as a wall polyline:
// back-top -> tip -> face-top. phi tilts the contact face from the plane
// perpendicular to the fibre: a vertical vise's face leans away from the
// droplet (the tip leads), an inclined vise's face leans over it (the top
// leads). The wedge angle opens the back face away from the droplet. The
// blade is placed with its tip `tipGap` above the fibre and moved along x
// until it stands `clearance` clear of the nearest particle.
#pragma once

#include <string>
#include <vector>

#include "scenario/scenario_def.h"
#include "world/world.h"

namespace debond {

struct BladeGeometry {
  std::vector<Vec2> points;  ///< back-top, tip, face-top (unit: m)
  Vec2 tip;                  ///< (unit: m)
  Vec2 faceDirection;        ///< unit vector from the tip up the contact face
  std::string error;         ///< non-empty when the blade cannot be placed
};

/// Blade shape with its tip at `tip`, face of length `faceLength`.
BladeGeometry bladeShape(const BladeDef& def, Vec2 tip, Real faceLength);

/// Shape and place the blade for the particles of `w` (group "fibre" gives
/// the fibre surface; the blade approaches from -x).
BladeGeometry placeBlade(const World& w, const BladeDef& def);

}  // namespace debond
