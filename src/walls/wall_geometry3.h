// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The geometry of 3D walls (docs/models.md, "Walls in 3D"): building facets
// (polygons, rectangles, planes, the knife-edge blade), the closest point of
// a facet to a sphere centre with its feature (face, edge, vertex), the
// candidate sphere-wall contacts within a skin, and the pushed-once rule that
// decides which facet carries a contact near an edge or vertex that facets
// share.
//
// Contact is one-sided: a sphere interacts with a facet only while its
// centre is on the facet's outward side (height > 0). A sphere whose centre
// has crossed a facet's plane has gone through that facet and is not pulled
// back by it, so a thin blade or a symmetry plane acts from one side only.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "core/vec2.h"
#include "core/vec3.h"
#include "walls/wall3.h"

namespace debond {

// ---- Building -------------------------------------------------------------

/// Add a convex planar polygon, its outward normal from the winding
/// (counter-clockwise seen from the outward side, Newell's normal). Returns
/// the facet's index. finalizeWall3 checks it.
std::uint32_t addFacet3(Wall3& wall, std::span<const Vec3> vertices);

/// Add a convex planar polygon whose outward side is the side `outward`
/// points to: the vertices are taken in reverse order when their winding
/// opposes it. The normal stored is the polygon's own (outward only picks the side).
std::uint32_t addFacet3(Wall3& wall, std::span<const Vec3> vertices, Vec3 outward);

/// Add the rectangle centre +- halfA +- halfB (halfA, halfB in its plane and
/// perpendicular to each other) facing `outward`.
std::uint32_t addRectangle3(Wall3& wall, Vec3 centre, Vec3 outward, Vec3 halfA, Vec3 halfB);

/// Add the unbounded plane through `point` facing `outward` (normalised here).
std::uint32_t addPlane3(Wall3& wall, Vec3 point, Vec3 outward);

/// After the last facet: the tolerance, the bounding boxes and the
/// neighbours of every facet. Returns the problems of the wall (empty when it
/// is sound): a polygon with fewer than 3 vertices, a repeated vertex, not
/// planar or not convex (each named by facet index), a plane with a zero
/// normal, a wall without facets.
std::vector<std::string> finalizeWall3(Wall3& wall);

/// A knife-edge blade: two rectangular faces meeting at a straight edge
/// parallel to z. Directions in the xy-plane are turned about +z
/// (anticlockwise seen from +z).
struct KnifeEdge3 {
  Vec3 edgeCentre;  ///< midpoint of the edge (unit: m)
  Real halfLength =
      0;               ///< the edge runs from edgeCentre - halfLength z to + halfLength z (unit: m)
  Vec2 up{0, 1};       ///< unit: direction of the contact face from the edge at face angle 0
  Real faceAngle = 0;  ///< the contact face runs along `up` turned by this (rad)
  Real wedgeAngle = 0;  ///< the back face runs along the contact face's direction turned by
                        ///< this (rad), 0 < |wedgeAngle| < pi; the blade's body is between
  Real faceLength = 0;  ///< extent of both faces from the edge (unit: m)
};

/// Direction (unit, in the xy-plane) of the contact face (`back` false) or of
/// the back face (`back` true) of a knife edge, from the edge.
Vec3 knifeEdgeFaceDirection(const KnifeEdge3& spec, bool back);

/// The blade as a finalized wall: facet 0 the contact face, facet 1 the back
/// face, each facing away from the blade's body, sharing the edge's two
/// vertices. `problems` receives finalizeWall3's list (empty for a sound spec).
Wall3 knifeEdgeBlade(const KnifeEdge3& spec, std::string name,
                     std::vector<std::string>* problems = nullptr);

// ---- Closest points -------------------------------------------------------

enum class WallFeature : std::uint8_t {
  Face,    ///< the facet's interior (for a plane, always)
  Edge,    ///< edge `index` (vertex index -> index + 1)
  Vertex,  ///< vertex `index`
};

/// The closest point of a facet to a point x (a sphere centre).
struct WallPoint3 {
  Vec3 point;         ///< closest point of the facet, current geometry (unit: m)
  Vec3 normal;        ///< unit, from `point` towards x (the facet normal when x is on the facet)
  Real distance = 0;  ///< |x - point| (unit: m)
  /// Signed distance of x from the facet's plane, > 0 on the outward side (unit: m).
  Real height = 0;
  WallFeature feature = WallFeature::Face;
  std::uint32_t index = 0;  ///< edge or vertex number within the facet (0 for Face)
};

/// Closest point of the plane through `origin` with unit normal `normal` to x.
WallPoint3 closestOnPlane(Vec3 origin, Vec3 normal, Vec3 x);

/// Closest point of the convex polygon `vertices` (unit normal `normal`,
/// edge inward normals `inward`, as Wall3 stores them) to x. A point of the
/// plane closer than `tolerance` to an edge line counts as on that edge, so
/// two facets meeting at an edge never both see their interior there.
WallPoint3 closestOnPolygon(std::span<const Vec3> vertices, std::span<const Vec3> inward,
                            Vec3 normal, Vec3 x, Real tolerance);

/// Closest point of facet `facet` of `wall` (at its current position) to x.
WallPoint3 closestOnFacet(const Wall3& wall, std::uint32_t facet, Vec3 x);

/// Signed distance of x from the facet's plane, > 0 on the outward side (unit: m).
Real facetHeight(const Wall3& wall, std::uint32_t facet, Vec3 x);

/// Whether the point q (current geometry) lies on the facet, within the wall's tolerance.
bool facetContains(const Wall3& wall, std::uint32_t facet, Vec3 q);

// ---- Candidates and the pushed-once rule ---------------------------------

/// A candidate sphere-wall contact.
struct WallCandidate3 {
  std::uint32_t wall;
  std::uint32_t facet;
  std::uint32_t sphere;
  friend bool operator==(const WallCandidate3&, const WallCandidate3&) = default;
};

/// The candidates: every (sphere, wall, facet) with the sphere's centre
/// closer to the facet than radius + skin, on either side of it (the law
/// decides the side with wallContactPoint3). Sorted by (wall, facet,
/// sphere). A wall's box, then a facet's box, grown by the reach, sorts out
/// the far spheres first; `near` is scratch.
void findWallCandidates3(std::span<const Wall3> walls, std::span<const Vec3> centres,
                         std::span<const Real> radii, Real skin, std::vector<WallCandidate3>& out,
                         std::vector<std::uint32_t>& near);

/// The point where a sphere centred at x acts on facet `facet` of `wall`
/// (`at`, filled in any case), and whether this candidate acts. False when x
/// is not on the facet's outward side, or when the closest point is on an
/// edge or vertex that a neighbouring facet holds too and that facet carries
/// the contact: a neighbour (with x on its outward side) holding the point
/// carries it when its own closest point is in its interior, or is closer
/// than this one, or is as close (the same point) and its index is lower.
/// So a sphere is pushed once at a shared edge or vertex, and an edge
/// contact gives way to the face of the neighbour the sphere touches. The
/// answer depends on x and the wall only, not on the radius or the skin.
bool wallContactPoint3(const Wall3& wall, std::uint32_t facet, Vec3 x, WallPoint3& at);

}  // namespace debond
