// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Rigid walls in 3D (docs/models.md, "Walls in 3D"): a wall is a rigid body
// made of facets, each a convex planar polygon or an unbounded plane, that
// translates with a prescribed velocity. The facets are stored once, in the
// wall's reference position; the current geometry is the reference geometry
// plus the accumulated displacement, so a moving wall never rewrites its
// vertices. The engine records the total force and moment the spheres push
// on each wall (WallLoad3). The geometry, the closest points and the
// pushed-once rule are in walls/wall_geometry3.h.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/vec3.h"
#include "laws/linear_slip.h"

namespace debond {

enum class FacetKind : std::uint8_t {
  Polygon,  ///< a convex planar polygon of >= 3 vertices
  Plane,    ///< an unbounded plane (a point and the outward normal)
};

/// One facet of a wall, in the wall's reference position.
struct Facet3 {
  FacetKind kind = FacetKind::Polygon;
  /// Polygon: its vertices are Wall3::vertices[first, first + count), wound
  /// counter-clockwise seen from the outward side; edge k joins vertex k and
  /// vertex (k + 1) mod count.
  std::uint32_t first = 0;
  std::uint32_t count = 0;
  Vec3 normal;        ///< unit outward normal
  Vec3 origin;        ///< a point of the facet's plane (a polygon's vertex 0) (unit: m)
  Vec3 boxLo, boxHi;  ///< bounding box (infinite for a plane) (unit: m)
  /// The facets of the same wall that touch this one (share a vertex, or
  /// hold one of its vertices): Wall3::neighbours[neighbourFirst, + neighbourCount).
  std::uint32_t neighbourFirst = 0;
  std::uint32_t neighbourCount = 0;
};

/// Total force and moment the spheres push on a wall in one step.
struct WallLoad3 {
  Vec3 force;   ///< (unit: N)
  Vec3 moment;  ///< about Wall3::momentCentre() (unit: N m)
};

/// Add one contact's force on the wall, `forceOnWall` acting at `point`, to
/// `load`: the force, and its moment (point - centre) x forceOnWall about
/// `centre`.
inline void addWallContactForce(WallLoad3& load, Vec3 centre, Vec3 point, Vec3 forceOnWall) {
  load.force += forceOnWall;
  load.moment += cross(point - centre, forceOnWall);
}

struct Wall3 {
  std::string name;
  std::vector<Facet3> facets;
  std::vector<Vec3> vertices;    ///< polygon vertices, per facet in turn (reference, unit: m)
  std::vector<Vec3> edgeInward;  ///< per vertex k of a polygon: unit in-plane normal of
                                 ///< edge k pointing into the polygon
  std::vector<std::uint32_t> neighbours;  ///< see Facet3::neighbourFirst
  Vec3 boxLo, boxHi;  ///< bounding box of every facet (reference, infinite with a plane)
  /// Length below which two points of the wall are the same point (unit: m):
  /// 1e-9 times the wall's size and distance from the origin (finalizeWall3).
  Real tolerance = 0;
  bool finalized = false;  ///< finalizeWall3 ran after the last facet was added

  Vec3 displacement;            ///< translation since the start (unit: m)
  Vec3 velocity;                ///< prescribed (unit: m/s)
  Vec3 reference;               ///< point, at the start, the moment is taken about (unit: m)
  LinearContactParams contact;  ///< springs and friction of sphere-wall contacts

  WallLoad3 load;  ///< recorded each step (what the spheres push on the wall)

  /// Current position of polygon vertex k (of Wall3::vertices).
  Vec3 vertex(std::size_t k) const { return vertices[k] + displacement; }
  /// The point the moment is recorded about: the reference point moved with the wall.
  Vec3 momentCentre() const { return reference + displacement; }
};

/// A wall's move over a step of dt at its prescribed velocity.
inline void advanceWall3(Wall3& wall, Real dt) { wall.displacement += dt * wall.velocity; }

}  // namespace debond
