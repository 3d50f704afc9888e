// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Prescribed motion in time for walls and boundaries: a piecewise-linear
// velocity table (linear between its points, the first point's velocity
// before it and the last point's after it), and the servo that drives a wall
// towards a target force. The displacement over a step is the exact integral
// of the table over the step, so a table-driven wall ends where the closed
// form says, whatever the time steps.
#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "core/vec2.h"

namespace debond {

/// One point of a velocity table.
struct VelocityPoint {
  Real t = 0;  ///< (unit: s)
  Vec2 v;      ///< (unit: m/s)

  friend bool operator==(const VelocityPoint&, const VelocityPoint&) = default;
};

/// Velocity of the table at time t (table non-empty, times increasing).
inline Vec2 tableVelocity(const std::vector<VelocityPoint>& table, Real t) {
  if (t <= table.front().t) return table.front().v;
  for (std::size_t k = 1; k < table.size(); ++k)
    if (t < table[k].t) {
      const VelocityPoint &a = table[k - 1], &b = table[k];
      const Real s = (t - a.t) / (b.t - a.t);
      return a.v + s * (b.v - a.v);
    }
  return table.back().v;
}

/// Integral of the table's velocity from time t0 to t1 >= t0 (unit: m): each
/// linear piece that overlaps [t0, t1] by the trapezoid of its ends.
inline Vec2 tableDisplacement(const std::vector<VelocityPoint>& table, Real t0, Real t1) {
  Vec2 d;
  auto piece = [&](Real lo, Real hi) {
    lo = std::max(lo, t0);
    hi = std::min(hi, t1);
    if (hi > lo) d += (0.5 * (hi - lo)) * (tableVelocity(table, lo) + tableVelocity(table, hi));
  };
  if (t0 < table.front().t) piece(t0, table.front().t);
  for (std::size_t k = 1; k < table.size(); ++k)
    if (table[k].t > t0 && table[k - 1].t < t1) piece(table[k - 1].t, table[k].t);
  if (t1 > table.back().t) piece(table.back().t, t1);
  return d;
}

/// Unit vector of the table's fastest point (the first of equals); {0, 0}
/// for a table at rest throughout. The direction a table-driven wall or
/// boundary is measured along.
inline Vec2 tableDirection(const std::vector<VelocityPoint>& table) {
  Real best = 0;
  Vec2 dir;
  for (const VelocityPoint& p : table) {
    const Real s = length(p.v);
    if (s > best) best = s, dir = (1 / s) * p.v;
  }
  return dir;
}

/// Largest speed of a table (unit: m/s).
inline Real tableMaxSpeed(const std::vector<VelocityPoint>& table) {
  Real best = 0;
  for (const VelocityPoint& p : table) best = std::max(best, length(p.v));
  return best;
}

/// A servo-controlled wall: its speed along `direction` is
/// gain x (target - F), clamped to [-maxSpeed, maxSpeed], where F is the
/// force the wall exerts on the specimen along `direction`.
struct WallServo {
  bool enabled = false;
  Vec2 direction;     ///< unit vector the wall advances along to press harder
  Real target = 0;    ///< target force (unit: N)
  Real gain = 0;      ///< (unit: m/(N s))
  Real maxSpeed = 0;  ///< (unit: m/s)
};

/// Particles of a boundary whose prescribed velocity follows a table: every
/// step sets their fixed components to the table's mean velocity over the
/// step, so that they move by its integral.
struct BoundaryMotion {
  std::vector<std::uint32_t> tags;  ///< particles, by tag, sorted
  std::vector<VelocityPoint> table;
  bool fixVx = false, fixVy = false;
};

}  // namespace debond
