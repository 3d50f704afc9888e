// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Rigid walls: polylines of line segments that translate with a prescribed
// velocity (docs/models.md section 3), constant, from a table in time, or from a
// servo on the wall's force. A wall is infinitely stiff geometry; the
// contact springs come from its LinearContactParams. The engine records the
// total force and moment each wall receives every step (the vise's cutting
// force is the x component of its wall force).
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "core/vec2.h"
#include "laws/linear_slip.h"
#include "walls/motion.h"

namespace debond {

struct Wall {
  std::string name;
  std::vector<Vec2> points;  ///< polyline vertices at the start (unit: m), >= 2
  Vec2 displacement;         ///< translation since the start (unit: m)
  Vec2 velocity;             ///< (unit: m/s) prescribed; of the last step for a table or servo
  std::vector<VelocityPoint> velocityTable;  ///< non-empty: the velocity in time (motion.h)
  WallServo servo;                           ///< enabled: the velocity follows the force (motion.h)
  LinearContactParams contact;               ///< springs and friction of disc-wall contacts
  Vec2 reference;                            ///< point about which the moment is recorded (unit: m)

  // Recorded each step (what the particles push on the wall):
  Vec2 force;       ///< (unit: N)
  Real moment = 0;  ///< about reference + displacement (unit: N m)

  /// Unit vector along which the wall moves ({0, 0} for a wall at rest): the
  /// direction its loading displacement and force are measured in.
  Vec2 direction() const {
    if (servo.enabled) return servo.direction;
    if (!velocityTable.empty()) return tableDirection(velocityTable);
    const Real speed = length(velocity);
    return speed > 0 ? (1 / speed) * velocity : Vec2{};
  }

  std::size_t segmentCount() const { return points.size() < 2 ? 0 : points.size() - 1; }
  Vec2 vertex(std::size_t k) const { return points[k] + displacement; }
};

/// Closest point of segment [a, b] to p, and the parameter t in [0, 1].
inline Vec2 closestOnSegment(Vec2 a, Vec2 b, Vec2 p, Real& t) {
  const Vec2 ab = b - a;
  const Real len2 = lengthSq(ab);
  t = len2 > 0 ? std::clamp(dot(p - a, ab) / len2, Real(0), Real(1)) : 0;
  return a + t * ab;
}

}  // namespace debond
