// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Regions of space that 3D specimens are packed into (docs/models.md,
// "3D specimens"): boxes, finite cylinders (axis along x, y, z or any axis
// given by its two end points), ellipsoids, half-spaces, and their
// intersections, unions and differences (halves and quarters of a shape are
// the shape intersected with half-spaces). Like the 2D Region (region.h), a
// Region3 is a small value type: a tree of nodes stored in one vector in
// post-order (root last), evaluated by recursion; no virtual calls.
//
// `signedDistance` is negative inside and its magnitude never exceeds the
// true distance to the boundary, so `contains(p, r)` never lets a sphere of
// radius r cross the boundary. It is exact for boxes, cylinders, half-spaces
// and ellipsoids (Eberly's bisection; a cheap bound e_min (|q| - 1), with q
// the point in the ellipsoid's unit frame, is returned instead where that
// bound already exceeds the caller's `limit`). Intersections and differences
// (max(a, b), max(a, -b)) are exact inside and a lower bound outside; unions
// (min(a, b)) exact outside and a lower bound inside.
#pragma once

#include <cstdint>
#include <vector>

#include "core/vec3.h"

namespace debond {

/// Axis-aligned box in space (unit: m).
struct Box3 {
  Vec3 lo;  ///< lowest corner (unit: m)
  Vec3 hi;  ///< highest corner (unit: m)

  Vec3 size() const { return hi - lo; }
  Real volume() const { return isEmpty() ? 0 : (hi.x - lo.x) * (hi.y - lo.y) * (hi.z - lo.z); }
  bool isEmpty() const { return !(hi.x > lo.x && hi.y > lo.y && hi.z > lo.z); }
  /// True if every side is finite (a half-space alone is unbounded).
  bool isFinite() const;
};

enum class Axis3 : std::uint8_t { X, Y, Z };

class Region3 {
 public:
  enum class Kind : std::uint8_t {
    Box,
    Cylinder,
    Ellipsoid,
    HalfSpace,
    Intersection,
    Union,
    Difference
  };

  /// One node of the tree. Primitives use the geometric fields, operators the
  /// child indices (into the same node vector).
  struct Node {
    Kind kind = Kind::Box;
    /// box: lowest corner; cylinder: first end point; ellipsoid: centre;
    /// half-space: a point on the plane (unit: m)
    Vec3 a;
    /// box: highest corner; cylinder: second end point; ellipsoid: semi-axes
    /// (> 0); half-space: unit outward normal (unit: m, or 1 for the normal)
    Vec3 b;
    Real radius = 0;          ///< cylinder radius (unit: m)
    std::int32_t left = -1;   ///< operator: first operand
    std::int32_t right = -1;  ///< operator: second operand (subtracted for Difference)
  };

  /// The box lo <= x <= hi (unit: m).
  static Region3 box(Vec3 lo, Vec3 hi);
  /// Cylinder of radius `radius` whose axis runs from end point p0 to p1
  /// (flat caps at both ends; unit: m). p0 != p1, radius > 0.
  static Region3 cylinder(Vec3 p0, Vec3 p1, Real radius);
  /// Cylinder along a coordinate axis: centre of the axis segment, its
  /// length and the radius (unit: m).
  static Region3 cylinder(Axis3 axis, Vec3 centre, Real length, Real radius);
  /// Ellipsoid with semi-axes semiAxes.x, .y, .z along x, y, z (unit: m, > 0).
  static Region3 ellipsoid(Vec3 centre, Vec3 semiAxes);
  /// The half-space of points x with (x - point) . normal <= 0: `normal`
  /// (normalised here, non-zero) points out of the region.
  static Region3 halfSpace(Vec3 point, Vec3 normal);
  /// The half-space `axis` coordinate >= cut (keepAbove) or <= cut.
  static Region3 halfSpace(Axis3 axis, Real cut, bool keepAbove);

  /// Set intersection, union and difference (this minus `other`).
  Region3 intersect(const Region3& other) const;
  Region3 unite(const Region3& other) const;
  Region3 subtract(const Region3& other) const;
  friend Region3 operator&(const Region3& a, const Region3& b) { return a.intersect(b); }
  friend Region3 operator|(const Region3& a, const Region3& b) { return a.unite(b); }
  friend Region3 operator-(const Region3& a, const Region3& b) { return a.subtract(b); }

  /// Signed distance-like value (unit: m): < 0 inside, > 0 outside and
  /// |value| <= true distance to the boundary (see the header comment for
  /// where it is exact). Where the true |value| is at least `limit`, the
  /// result may be any value of the right sign with magnitude >= limit.
  Real signedDistance(Vec3 p, Real limit = kNoLimit) const;
  /// True if p is inside or on the boundary (exact for every node kind).
  bool contains(Vec3 p) const { return insideAt(root(), p); }
  /// True if the sphere of radius `margin` (unit: m) centred at p lies inside.
  bool contains(Vec3 p, Real margin) const { return signedDistance(p, margin) <= -margin; }
  /// Unit outward direction of increasing signedDistance at p, by central
  /// differences with step h (unit: m, > 0).
  Vec3 gradient(Vec3 p, Real h) const;

  /// A box containing the region: exact for primitives (infinite sides for a
  /// half-space), the box intersection or union for those operators, the
  /// first operand's box for a difference.
  Box3 bounds() const { return boundsAt(root()); }
  /// Volume (unit: m^3): closed form for a single box, cylinder or
  /// ellipsoid; otherwise the midpoint rule on a grid of `cells` cells along
  /// the longest side of the bounding box (relative error of order 1/cells^2
  /// for smooth boundaries, 1/cells at worst). Zero for unbounded regions.
  Real volume(int cells = 256) const;

  const std::vector<Node>& nodes() const { return m_nodes; }
  bool empty() const { return m_nodes.empty(); }

  static constexpr Real kNoLimit = 1e300;

 private:
  Real distanceAt(std::int32_t node, Vec3 p, Real limit) const;
  bool insideAt(std::int32_t node, Vec3 p) const;
  Box3 boundsAt(std::int32_t node) const;
  std::int32_t root() const { return static_cast<std::int32_t>(m_nodes.size()) - 1; }
  static Region3 combine(const Region3& a, const Region3& b, Kind kind);

  std::vector<Node> m_nodes;  // post-order, root last
};

/// Signed distance from p to the ellipsoid with centre c and semi-axes e
/// (unit: m), negative inside; exact to rounding (Eberly's bisection).
Real ellipsoidSignedDistance(Vec3 p, Vec3 c, Vec3 e);

}  // namespace debond
