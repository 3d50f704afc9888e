// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Regions of the plane that specimens are packed into and groups are assigned
// by (docs/models.md section 5): rectangles, ellipses, half-ellipses (an ellipse cut
// by an axis-aligned line) and their unions and differences. A Region is a
// small value type: a tree of nodes stored in one vector in post-order (root
// last), evaluated by recursion; no virtual calls. The one query everything
// rests on is `signedDistance`: negative inside, and its magnitude never
// exceeds the true distance to the boundary (exact for the primitives, exact
// away from the seams for unions and differences, conservative at concave
// seams), so `contains(x, margin)` never lets a disc of radius `margin` cross
// the boundary. All lengths are in the caller's unit (m in the engine).
#pragma once

#include <cstdint>
#include <vector>

#include "core/vec2.h"

namespace debond {

/// Axis-aligned box (unit: m).
struct Box {
  Vec2 lo;  ///< lower-left corner (unit: m)
  Vec2 hi;  ///< upper-right corner (unit: m)

  Real width() const { return hi.x - lo.x; }
  Real height() const { return hi.y - lo.y; }
  bool isEmpty() const { return !(hi.x > lo.x && hi.y > lo.y); }
};

enum class Axis : std::uint8_t { X, Y };

/// Which side of the cut line a half-ellipse keeps.
enum class Keep : std::uint8_t { Above, Below };  // Above: coordinate >= cut

class Region {
 public:
  enum class Kind : std::uint8_t { Rectangle, Ellipse, HalfEllipse, Union, Difference };

  /// One node of the tree. Primitives use the geometric fields, operators the
  /// child indices (into the same node vector).
  struct Node {
    Kind kind = Kind::Rectangle;
    Vec2 a;                   ///< rectangle: lower-left corner; ellipse: centre (unit: m)
    Vec2 b;                   ///< rectangle: upper-right corner; ellipse: semi-axes (unit: m), > 0
    Real cut = 0;             ///< half-ellipse: coordinate of the cut line (unit: m)
    Axis cutAxis = Axis::Y;   ///< half-ellipse: the line is `cutAxis == cut`
    Keep keep = Keep::Above;  ///< half-ellipse: the side kept
    std::int32_t left = -1;   ///< operator: first operand
    std::int32_t right = -1;  ///< operator: second operand (subtracted for Difference)
  };

  /// The region lo <= x <= hi (unit: m).
  static Region rectangle(Vec2 lo, Vec2 hi);
  /// Ellipse with semi-axes `semiAxes.x` along x and `semiAxes.y` along y (unit: m).
  static Region ellipse(Vec2 centre, Vec2 semiAxes);
  /// The part of an ellipse with coordinate `axis` >= cut (Keep::Above) or <= cut.
  /// Example: the upper half of an ellipse at the origin: halfEllipse({0,0}, {a,b}, Axis::Y, 0).
  static Region halfEllipse(Vec2 centre, Vec2 semiAxes, Axis axis, Real cut,
                            Keep keep = Keep::Above);

  /// Set union and difference (this minus `other`).
  Region unite(const Region& other) const;
  Region subtract(const Region& other) const;
  friend Region operator|(const Region& a, const Region& b) { return a.unite(b); }
  friend Region operator-(const Region& a, const Region& b) { return a.subtract(b); }

  /// Signed distance-like value (unit: m): < 0 inside, > 0 outside, and
  /// |value| <= true distance to the boundary. Where the true |value| is at
  /// least `limit`, the result may be any value of the right sign with
  /// magnitude >= limit (this lets deep points skip the exact ellipse distance).
  Real signedDistance(Vec2 p, Real limit = kNoLimit) const;
  /// True if the disc of radius `margin` (unit: m) centred at p lies inside.
  bool contains(Vec2 p, Real margin = 0) const { return signedDistance(p, margin) <= -margin; }
  /// By how much a disc of radius r at p crosses the boundary (unit: m), 0 if inside.
  Real crossing(Vec2 p, Real r) const;

  /// A box containing the region (tight for primitives and unions).
  Box bounds() const;
  /// Area (unit: m^2): exact for primitives and disjoint unions; otherwise adaptive
  /// quadrature on a quadtree, relative error about 1e-6 for smooth boundaries.
  Real area() const;
  /// Area of the points at least `depth` inside (unit: m^2), by the quadrature;
  /// depth 0 gives area().
  Real areaDeeperThan(Real depth) const;
  /// A point well inside the region (for seeding): the centre of the largest
  /// inscribed disc found on a coarse grid.
  Vec2 interiorPoint() const;

  const std::vector<Node>& nodes() const { return m_nodes; }

  static constexpr Real kNoLimit = 1e300;

 private:
  Real distanceAt(std::int32_t node, Vec2 p, Real limit) const;
  Box boundsAt(std::int32_t node) const;
  Real areaAt(std::int32_t node) const;
  Real quadratureArea(std::int32_t node, Real depth) const;
  std::int32_t root() const { return static_cast<std::int32_t>(m_nodes.size()) - 1; }
  static Region combine(const Region& a, const Region& b, Kind kind);

  std::vector<Node> m_nodes;  // post-order, root last
};

/// Distance from p to the ellipse with centre c and semi-axes e (unit: m),
/// negative inside. Robust bisection (Eberly, "Distance from a point to an ellipse").
Real ellipseSignedDistance(Vec2 p, Vec2 c, Vec2 e);

}  // namespace debond
