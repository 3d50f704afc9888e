// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// 3D walls (docs/models.md, "Walls in 3D"): closest points and their
// features against closed forms, the pushed-once rule at shared edges and
// vertices, the knife-edge blade's faces, the candidates and the force and
// moment accumulator.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "walls/wall3.h"
#include "walls/wall_geometry3.h"

namespace debond {
namespace {

constexpr Real kTight = 1e-12;

void expectNear(Vec3 a, Vec3 b, Real tol) {
  EXPECT_NEAR(a.x, b.x, tol);
  EXPECT_NEAR(a.y, b.y, tol);
  EXPECT_NEAR(a.z, b.z, tol);
}

/// The unit square [x0, x0 + 1] x [y0, y0 + 1] in z = 0, facing +z.
std::uint32_t addSquare(Wall3& w, Real x0, Real y0) {
  const Vec3 v[4] = {{x0, y0, 0}, {x0 + 1, y0, 0}, {x0 + 1, y0 + 1, 0}, {x0, y0 + 1, 0}};
  return addFacet3(w, v);
}

Wall3 finalized(Wall3 w) {
  const std::vector<std::string> problems = finalizeWall3(w);
  EXPECT_TRUE(problems.empty()) << (problems.empty() ? "" : problems.front());
  return w;
}

/// The contacts that act on a sphere of radius r at x (touching: distance < r).
std::vector<std::pair<std::uint32_t, WallPoint3>> acting(const Wall3& w, Vec3 x, Real r) {
  std::vector<std::pair<std::uint32_t, WallPoint3>> out;
  for (std::uint32_t f = 0; f < w.facets.size(); ++f) {
    WallPoint3 at;
    if (wallContactPoint3(w, f, x, at) && at.distance < r) out.emplace_back(f, at);
  }
  return out;
}

/// How many facets the sphere touches, pushed-once rule aside.
int touching(const Wall3& w, Vec3 x, Real r) {
  int n = 0;
  for (std::uint32_t f = 0; f < w.facets.size(); ++f) {
    const WallPoint3 p = closestOnFacet(w, f, x);
    if (p.height > 0 && p.distance < r) ++n;
  }
  return n;
}

TEST(Walls3ClosestPoint, SquareFaceEdgeVertexAndBehind) {
  Wall3 w;
  addSquare(w, 0, 0);
  w = finalized(w);
  expectNear(w.facets[0].normal, {0, 0, 1}, kTight);

  const WallPoint3 face = closestOnFacet(w, 0, {0.3, 0.6, 2});
  EXPECT_EQ(face.feature, WallFeature::Face);
  expectNear(face.point, {0.3, 0.6, 0}, kTight);
  EXPECT_NEAR(face.distance, 2, kTight);
  EXPECT_NEAR(face.height, 2, kTight);
  expectNear(face.normal, {0, 0, 1}, kTight);

  // Beyond edge 1, from (1, 0) to (1, 1).
  const WallPoint3 edge = closestOnFacet(w, 0, {1.5, 0.5, 1});
  EXPECT_EQ(edge.feature, WallFeature::Edge);
  EXPECT_EQ(edge.index, 1u);
  expectNear(edge.point, {1, 0.5, 0}, kTight);
  EXPECT_NEAR(edge.distance, std::sqrt(0.25 + 1), kTight);
  EXPECT_NEAR(edge.height, 1, kTight);
  expectNear(edge.normal, (1 / std::sqrt(1.25)) * Vec3{0.5, 0, 1}, kTight);

  // Beyond vertex 2, (1, 1).
  const WallPoint3 vertex = closestOnFacet(w, 0, {1.5, 1.5, 1});
  EXPECT_EQ(vertex.feature, WallFeature::Vertex);
  EXPECT_EQ(vertex.index, 2u);
  expectNear(vertex.point, {1, 1, 0}, kTight);
  EXPECT_NEAR(vertex.distance, std::sqrt(1.5), kTight);

  // Behind the plane: the closest point is found, the height is negative and
  // no contact acts (one-sided).
  const WallPoint3 behind = closestOnFacet(w, 0, {0.3, 0.6, -0.5});
  expectNear(behind.point, {0.3, 0.6, 0}, kTight);
  EXPECT_NEAR(behind.height, -0.5, kTight);
  EXPECT_NEAR(behind.distance, 0.5, kTight);
  WallPoint3 at;
  EXPECT_FALSE(wallContactPoint3(w, 0, {0.3, 0.6, -0.5}, at));
  EXPECT_TRUE(wallContactPoint3(w, 0, {0.3, 0.6, 0.5}, at));
  std::printf(
      "square: face d %.6f, edge d %.6f (sqrt 1.25 = %.6f), vertex d %.6f (sqrt 1.5 = "
      "%.6f), behind h %.6f\n",
      face.distance, edge.distance, std::sqrt(1.25), vertex.distance, std::sqrt(1.5),
      behind.height);
}

TEST(Walls3ClosestPoint, RotatedAndMovedFacetGivesTheSameDistances) {
  // The square turned by 50 degrees about a skew axis and moved: distances
  // and features are those of the square in its own frame.
  const Vec3 axis = (1 / std::sqrt(14.0)) * Vec3{1, 2, 3};
  const Real c = std::cos(50 * kPi / 180), s = std::sin(50 * kPi / 180);
  const Vec3 shift{0.4, -2, 7};
  auto map = [&](Vec3 p) { return rotateAbout(p, axis, c, s) + shift; };
  Wall3 w;
  const Vec3 v[4] = {map({0, 0, 0}), map({1, 0, 0}), map({1, 1, 0}), map({0, 1, 0})};
  addFacet3(w, v);
  w = finalized(w);
  w.displacement = {0.25, 0.5, -1};  // and the wall has moved since
  auto query = [&](Vec3 local) { return closestOnFacet(w, 0, map(local) + w.displacement); };
  const WallPoint3 edge = query({1.5, 0.5, 1});
  EXPECT_EQ(edge.feature, WallFeature::Edge);
  EXPECT_NEAR(edge.distance, std::sqrt(1.25), 1e-12);
  expectNear(edge.point, map({1, 0.5, 0}) + w.displacement, 1e-12);
  const WallPoint3 vertex = query({-0.5, -0.5, 1});
  EXPECT_EQ(vertex.feature, WallFeature::Vertex);
  EXPECT_EQ(vertex.index, 0u);
  EXPECT_NEAR(vertex.distance, std::sqrt(1.5), 1e-12);
  const WallPoint3 behind = query({0.5, 0.5, -0.25});
  EXPECT_NEAR(behind.height, -0.25, 1e-12);
  std::printf("rotated square: edge d %.15f, vertex d %.15f, behind h %.15f\n", edge.distance,
              vertex.distance, behind.height);
}

TEST(Walls3ClosestPoint, RectangleAndUnboundedPlane) {
  // A rectangle of half-axes 2 (along (1, 1, 0)/sqrt 2) and 0.5 (along z),
  // facing (1, -1, 0)/sqrt 2, centred at (1, 2, 3).
  const Real r2 = std::sqrt(0.5);
  const Vec3 ea{r2, r2, 0}, eb{0, 0, 1}, n{r2, -r2, 0}, centre{1, 2, 3};
  Wall3 w;
  addRectangle3(w, centre, n, 2 * ea, 0.5 * eb);
  addPlane3(w, {0, 0, -10}, {0, 0, 2});
  w = finalized(w);
  expectNear(w.facets[0].normal, n, kTight);
  EXPECT_EQ(w.facets[1].kind, FacetKind::Plane);
  expectNear(w.facets[1].normal, {0, 0, 1}, kTight);

  // In local coordinates (a, b, h): inside, beyond the long side, beyond a corner.
  auto at = [&](Real a, Real b, Real h) { return centre + a * ea + b * eb + h * n; };
  const WallPoint3 inside = closestOnFacet(w, 0, at(1.5, -0.25, 0.7));
  EXPECT_EQ(inside.feature, WallFeature::Face);
  EXPECT_NEAR(inside.distance, 0.7, kTight);
  const WallPoint3 side = closestOnFacet(w, 0, at(0.3, 1.5, 0.4));
  EXPECT_EQ(side.feature, WallFeature::Edge);
  expectNear(side.point, at(0.3, 0.5, 0), kTight);
  EXPECT_NEAR(side.distance, std::hypot(1.0, 0.4), kTight);
  const WallPoint3 corner = closestOnFacet(w, 0, at(-3, -1, 0.5));
  EXPECT_EQ(corner.feature, WallFeature::Vertex);
  expectNear(corner.point, at(-2, -0.5, 0), kTight);
  EXPECT_NEAR(corner.distance, std::sqrt(1 + 0.25 + 0.25), kTight);

  // The plane z = -10 facing +z: far off to the side the distance is the height.
  const WallPoint3 plane = closestOnFacet(w, 1, {1e3, -5e2, -7.5});
  EXPECT_EQ(plane.feature, WallFeature::Face);
  expectNear(plane.point, {1e3, -5e2, -10}, 1e-9);
  EXPECT_NEAR(plane.distance, 2.5, 1e-12);
  EXPECT_NEAR(closestOnFacet(w, 1, {3, 4, -12}).height, -2, 1e-12);
  std::printf(
      "rectangle: face d %.6f, side d %.6f (closed %.6f), corner d %.6f (closed %.6f); "
      "plane d %.6f\n",
      inside.distance, side.distance, std::hypot(1.0, 0.4), corner.distance, std::sqrt(1.5),
      plane.distance);
}

TEST(Walls3PushedOnce, SphereOverTheSharedEdgeOfCoplanarFacetsGetsOneContact) {
  Wall3 w;
  addSquare(w, 0, 0);
  addSquare(w, 1, 0);
  w = finalized(w);
  ASSERT_EQ(w.facets[0].neighbourCount, 1u);
  const Vec3 x{1, 0.5, 0.9};
  const auto contacts = acting(w, x, 1);
  std::printf("coplanar shared edge: touching %d facets, %zu contact(s) act\n", touching(w, x, 1),
              contacts.size());
  EXPECT_EQ(touching(w, x, 1), 2);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].first, 0u);  // the lower index carries it
  expectNear(contacts[0].second.point, {1, 0.5, 0}, kTight);
  EXPECT_NEAR(contacts[0].second.distance, 0.9, kTight);
  expectNear(contacts[0].second.normal, {0, 0, 1}, kTight);
}

TEST(Walls3PushedOnce, SphereAtTheSharedVertexOfFourFacetsGetsOneContact) {
  Wall3 w;
  addSquare(w, 0, 0);
  addSquare(w, 1, 0);
  addSquare(w, 0, 1);
  addSquare(w, 1, 1);
  w = finalized(w);
  const Vec3 x{1, 1, 0.6};
  const auto contacts = acting(w, x, 1);
  std::printf("shared vertex of 4 coplanar facets: touching %d, %zu contact(s) act\n",
              touching(w, x, 1), contacts.size());
  EXPECT_EQ(touching(w, x, 1), 4);
  ASSERT_EQ(contacts.size(), 1u);
  expectNear(contacts[0].second.point, {1, 1, 0}, kTight);
  EXPECT_NEAR(contacts[0].second.distance, 0.6, kTight);
}

TEST(Walls3PushedOnce, SphereBeyondACubeCornerGetsOneContactAtTheVertex) {
  // Three faces of the unit cube meeting at (1, 1, 1), facing out.
  Wall3 w;
  const Vec3 c{0.5, 0.5, 0.5};
  addRectangle3(w, c + Vec3{0.5, 0, 0}, {1, 0, 0}, {0, 0.5, 0}, {0, 0, 0.5});
  addRectangle3(w, c + Vec3{0, 0.5, 0}, {0, 1, 0}, {0.5, 0, 0}, {0, 0, 0.5});
  addRectangle3(w, c + Vec3{0, 0, 0.5}, {0, 0, 1}, {0.5, 0, 0}, {0, 0.5, 0});
  w = finalized(w);
  const Vec3 x{1.3, 1.4, 1.2};
  const auto contacts = acting(w, x, 1);
  const Real closed = std::sqrt(0.09 + 0.16 + 0.04);
  std::printf("cube corner: touching %d, %zu contact(s), d %.6f (closed %.6f)\n", touching(w, x, 1),
              contacts.size(), contacts.empty() ? -1.0 : contacts[0].second.distance, closed);
  EXPECT_EQ(touching(w, x, 1), 3);
  ASSERT_EQ(contacts.size(), 1u);
  expectNear(contacts[0].second.point, {1, 1, 1}, kTight);
  EXPECT_NEAR(contacts[0].second.distance, closed, kTight);
  // Beyond the edge x = y = 1 (0 < z < 1): one contact on that edge.
  const auto onEdge = acting(w, {1.2, 1.1, 0.3}, 1);
  ASSERT_EQ(onEdge.size(), 1u);
  expectNear(onEdge[0].second.point, {1, 1, 0.3}, kTight);
}

TEST(Walls3PushedOnce, AConcaveCornerPushesAtBothFaces) {
  // A floor (z = 0, facing +z) and a wall (x = 1, facing -x) meeting at a
  // concave corner: a sphere in the corner touches both at two different
  // points, and both push.
  Wall3 w;
  addRectangle3(w, {0.5, 0.5, 0}, {0, 0, 1}, {0.5, 0, 0}, {0, 0.5, 0});
  addRectangle3(w, {1, 0.5, 0.5}, {-1, 0, 0}, {0, 0.5, 0}, {0, 0, 0.5});
  w = finalized(w);
  const auto inCorner = acting(w, {0.6, 0.5, 0.5}, 0.6);
  ASSERT_EQ(inCorner.size(), 2u);
  EXPECT_NEAR(inCorner[0].second.distance, 0.5, kTight);
  EXPECT_NEAR(inCorner[1].second.distance, 0.4, kTight);
  // Beyond both open edges (y > 1): the floor's edge at (0.6, 1, 0) and the
  // wall's at (1, 1, 0.5) are different points; the wall's is closer but it
  // does not hold the floor's point, so both push.
  const Vec3 x{0.6, 1.3, 0.5};
  const auto beyond = acting(w, x, 0.6);
  std::printf(
      "concave corner: %zu contacts in the corner, %zu beyond the open edges (d %.6f, "
      "%.6f)\n",
      inCorner.size(), beyond.size(), beyond.empty() ? -1.0 : beyond[0].second.distance,
      beyond.size() < 2 ? -1.0 : beyond[1].second.distance);
  ASSERT_EQ(beyond.size(), 2u);
  expectNear(beyond[0].second.point, {0.6, 1, 0}, kTight);
  expectNear(beyond[1].second.point, {1, 1, 0.5}, kTight);
  EXPECT_NEAR(beyond[0].second.distance, std::sqrt(0.09 + 0.25), kTight);
  EXPECT_NEAR(beyond[1].second.distance, std::sqrt(0.16 + 0.09), kTight);
}

KnifeEdge3 bladeSpec(Real faceDeg, Real wedgeDeg) {
  KnifeEdge3 s;
  s.edgeCentre = {0, 0, 0};
  s.halfLength = 5;
  s.up = {0, 1};
  s.faceAngle = faceDeg * kPi / 180;
  s.wedgeAngle = wedgeDeg * kPi / 180;
  s.faceLength = 3;
  return s;
}

TEST(Walls3PushedOnce, SphereAtABladesConvexEdgeGetsOneContactAtTheEdge) {
  std::vector<std::string> problems;
  const Wall3 w = knifeEdgeBlade(bladeSpec(0, 30), "blade", &problems);
  ASSERT_TRUE(problems.empty());
  // The edge's normal cone spans the directions from the contact face's
  // normal (+x, at 0 deg) clockwise to the back face's (at 210 deg): a centre
  // at 280 deg from the edge is closest to the edge itself.
  const Real a = 280 * kPi / 180;
  const Vec3 x{0.9 * std::cos(a), 0.9 * std::sin(a), 1.5};
  const auto contacts = acting(w, x, 1);
  std::printf("blade edge: touching %d faces, %zu contact(s), d %.6f\n", touching(w, x, 1),
              contacts.size(), contacts.empty() ? -1.0 : contacts[0].second.distance);
  EXPECT_EQ(touching(w, x, 1), 2);
  ASSERT_EQ(contacts.size(), 1u);
  expectNear(contacts[0].second.point, {0, 0, 1.5}, kTight);
  EXPECT_NEAR(contacts[0].second.distance, 0.9, kTight);
  expectNear(contacts[0].second.normal, {std::cos(a), std::sin(a), 0}, kTight);
}

TEST(Walls3PushedOnce, FaceOfOneFacetWinsOverTheEdgeOfItsNeighbour) {
  // A roof: facet 0 flat (z = 0, x in [0, 1]), facet 1 sloping down from the
  // ridge x = 1 with slope 1/2, facing up and out.
  Wall3 w;
  const Vec3 flat[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  const Vec3 slope[4] = {{1, 0, 0}, {2, 0, -0.5}, {2, 1, -0.5}, {1, 1, 0}};
  addFacet3(w, flat, {0, 0, 1});
  addFacet3(w, slope, {0.5, 0, 1});
  w = finalized(w);
  const Vec3 x{0.9, 0.5, 0.5};
  const WallPoint3 ridge = closestOnFacet(w, 1, x);
  EXPECT_EQ(ridge.feature, WallFeature::Edge);
  EXPECT_NEAR(ridge.distance, std::sqrt(0.01 + 0.25), kTight);
  const auto contacts = acting(w, x, 0.6);
  std::printf("face vs neighbour's edge: touching %d (face d 0.5, ridge d %.6f), %zu contact(s)\n",
              touching(w, x, 0.6), ridge.distance, contacts.size());
  EXPECT_EQ(touching(w, x, 0.6), 2);
  ASSERT_EQ(contacts.size(), 1u);
  EXPECT_EQ(contacts[0].first, 0u);
  EXPECT_EQ(contacts[0].second.feature, WallFeature::Face);
  EXPECT_NEAR(contacts[0].second.distance, 0.5, kTight);
  // The same on the coplanar pair: over facet 1's interior near the shared edge.
  Wall3 pair;
  addSquare(pair, 0, 0);
  addSquare(pair, 1, 0);
  pair = finalized(pair);
  const auto near = acting(pair, {1.2, 0.5, 0.9}, 1);
  ASSERT_EQ(near.size(), 1u);
  EXPECT_EQ(near[0].first, 1u);
  EXPECT_EQ(near[0].second.feature, WallFeature::Face);
}

TEST(Walls3PushedOnce, SlidingAcrossASharedEdgeOrVertexKeepsTheDistanceContinuous) {
  // Two coplanar squares, and two triangles splitting a square along its
  // diagonal: a sphere slides over the shared edge (and across the shared
  // vertex of the triangles); one contact acts throughout and its normal
  // distance does not jump.
  Wall3 pair;
  addSquare(pair, 0, 0);
  addSquare(pair, 1, 0);
  pair = finalized(pair);
  Wall3 tri;
  const Vec3 t0[3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}};
  const Vec3 t1[3] = {{0, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  addFacet3(tri, t0);
  addFacet3(tri, t1);
  tri = finalized(tri);
  struct Path {
    const Wall3* wall;
    Vec3 from, to;
  };
  const Path paths[] = {{&pair, {0.5, 0.3, 0.8}, {1.5, 0.7, 0.8}},
                        {&tri, {0.8, 0.2, 0.8}, {0.2, 0.8, 0.8}},
                        {&tri, {0.8, 0.3, 0.8}, {0.3, 0.8, 0.8}},
                        {&tri, {-0.3, -0.3, 0.8}, {0.7, 0.7, 0.8}}};  // along the diagonal
  for (const Path& path : paths) {
    Real worstJump = 0, worstOff = 0, prev = -1;
    std::size_t worstCount = 1;
    const int steps = 2000;  // the midpoint (step 1000) lies exactly on the shared edge
    for (int i = 0; i <= steps; ++i) {
      const Real s = Real(i) / steps;
      const Vec3 x = path.from + s * (path.to - path.from);
      const auto contacts = acting(*path.wall, x, 1);
      if (contacts.size() != 1) worstCount = std::max(worstCount, contacts.size());
      if (contacts.size() != 1) {
        ADD_FAILURE() << "at s = " << s << ": " << contacts.size() << " contacts";
        continue;
      }
      const Real d = contacts[0].second.distance;
      // Above the polygon's interior the distance is the height 0.8; the
      // diagonal path starts beyond vertex 0, at distance sqrt(2 t^2 + 0.64).
      const Real t = std::max(Real(0), -x.x);
      const Real closed = std::sqrt(2 * t * t + 0.64);
      worstOff = std::max(worstOff, std::abs(d - closed));
      if (prev >= 0) worstJump = std::max(worstJump, std::abs(d - prev));
      prev = d;
    }
    const Real step = length(path.to - path.from) / steps;
    std::printf(
        "slide: largest |d - closed form| %.3e, largest step in d %.3e (path step %.3e), "
        "most contacts at once %zu\n",
        worstOff, worstJump, step, worstCount);
    EXPECT_LT(worstOff, 1e-12);
    EXPECT_LE(worstJump, step);  // d is 1-Lipschitz in x: no jump
    EXPECT_EQ(worstCount, 1u);
  }
}

TEST(Walls3KnifeEdge, FacesHaveTheAskedAngles) {
  for (const Real faceDeg : {0.0, 7.0, -14.0}) {
    for (const Real wedgeDeg : {30.0, -30.0, 90.0}) {
      std::vector<std::string> problems;
      const KnifeEdge3 spec = bladeSpec(faceDeg, wedgeDeg);
      const Wall3 w = knifeEdgeBlade(spec, "blade", &problems);
      ASSERT_TRUE(problems.empty()) << problems.front();
      ASSERT_EQ(w.facets.size(), 2u);
      const Real phi = faceDeg * kPi / 180, wedge = wedgeDeg * kPi / 180;
      const Real sign = wedge > 0 ? 1 : -1;
      // Face direction: (0, 1) turned by phi; its outward normal turned a
      // right angle away from the body; the back face's turned by phi + wedge.
      const Vec3 u{-std::sin(phi), std::cos(phi), 0};
      const Vec3 b{-std::sin(phi + wedge), std::cos(phi + wedge), 0};
      const Vec3 nu = sign * Vec3{std::cos(phi), std::sin(phi), 0};
      const Vec3 nb = -sign * Vec3{std::cos(phi + wedge), std::sin(phi + wedge), 0};
      expectNear(knifeEdgeFaceDirection(spec, false), u, kTight);
      expectNear(knifeEdgeFaceDirection(spec, true), b, kTight);
      expectNear(w.facets[0].normal, nu, kTight);
      expectNear(w.facets[1].normal, nb, kTight);
      // The normals open pi - wedge; the faces' directions open the wedge.
      const Real normalsAngle = std::acos(dot(w.facets[0].normal, w.facets[1].normal));
      EXPECT_NEAR(normalsAngle, kPi - std::abs(wedge), 1e-12);
      // The edge: both faces hold (0, 0, +-5), parallel to z.
      for (std::uint32_t f = 0; f < 2; ++f) {
        EXPECT_TRUE(facetContains(w, f, {0, 0, 5}));
        EXPECT_TRUE(facetContains(w, f, {0, 0, -5}));
        EXPECT_TRUE(facetContains(w, f, {0, 0, 0.3}));
        EXPECT_NEAR(w.facets[f].normal.z, 0, kTight);
      }
      EXPECT_TRUE(facetContains(w, 0, 3 * u + Vec3{0, 0, 4.9}));
      EXPECT_TRUE(facetContains(w, 1, 3 * b + Vec3{0, 0, -4.9}));
      // The body (the bisector, inside the wedge) is behind both faces.
      const Vec3 inside = 0.5 * (u + b);
      EXPECT_LT(facetHeight(w, 0, inside), 0);
      EXPECT_LT(facetHeight(w, 1, inside), 0);
      std::printf(
          "blade face %+.0f wedge %+.0f: n_face (%.6f, %.6f) n_back (%.6f, %.6f), normals "
          "open %.6f deg (closed %.6f)\n",
          faceDeg, wedgeDeg, w.facets[0].normal.x, w.facets[0].normal.y, w.facets[1].normal.x,
          w.facets[1].normal.y, normalsAngle * 180 / kPi, 180 - std::abs(wedgeDeg));
    }
  }
  std::vector<std::string> problems;
  knifeEdgeBlade(bladeSpec(0, 0), "flat", &problems);
  EXPECT_FALSE(problems.empty());
}

TEST(Walls3Geometry, BadPolygonsAreReported) {
  Wall3 w;
  const Vec3 two[2] = {{0, 0, 0}, {1, 0, 0}};
  const Vec3 dart[4] = {{0, 0, 0}, {2, 0, 0}, {0.5, 0.5, 0}, {0, 2, 0}};
  const Vec3 bent[4] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0.1}, {0, 1, 0}};
  addFacet3(w, two);
  addFacet3(w, dart);
  addFacet3(w, bent);
  const std::vector<std::string> problems = finalizeWall3(w);
  for (const std::string& p : problems) std::printf("problem: %s\n", p.c_str());
  ASSERT_EQ(problems.size(), 3u);
  EXPECT_NE(problems[0].find("facet 0"), std::string::npos);
  EXPECT_NE(problems[1].find("facet 1: not convex"), std::string::npos);
  EXPECT_NE(problems[2].find("facet 2"), std::string::npos);
  Wall3 empty;
  EXPECT_EQ(finalizeWall3(empty).size(), 1u);
}

TEST(Walls3Geometry, OutwardPicksTheSideWhateverTheWinding) {
  Wall3 w;
  const Vec3 clockwise[4] = {{0, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, 0, 0}};
  addFacet3(w, clockwise);               // its own winding faces -z
  addFacet3(w, clockwise, {0, 0, 0.1});  // turned to face +z
  w = finalized(w);
  expectNear(w.facets[0].normal, {0, 0, -1}, kTight);
  expectNear(w.facets[1].normal, {0, 0, 1}, kTight);
  EXPECT_EQ(closestOnFacet(w, 1, {1.5, 0.5, 1}).feature, WallFeature::Edge);
  EXPECT_EQ(closestOnFacet(w, 1, {0.5, 0.5, 1}).feature, WallFeature::Face);
}

TEST(Walls3Candidates, SpheresWithinReachOfEachFacet) {
  Wall3 floor;
  addPlane3(floor, {0, 0, 0}, {0, 0, 1});
  floor = finalized(floor);
  Wall3 roof;
  addSquare(roof, 0, 0);
  addSquare(roof, 1, 0);
  roof.displacement = {0, 0, 10};  // moved up to z = 10
  roof = finalized(roof);
  const std::vector<Wall3> walls = {floor, roof};
  const std::vector<Vec3> centres = {{5, 5, 0.5},        // floor
                                     {5, 5, 1.05},       // floor, within the skin
                                     {5, 5, 1.15},       // nothing
                                     {5, 5, -0.5},       // floor, behind it
                                     {0.5, 0.5, 10.9},   // roof facet 0
                                     {1.0, 0.5, 9.5},    // roof facets 0 and 1 (edge)
                                     {2.5, 0.5, 10.5}};  // beyond the roof's edge: 0.5 + 0.5
  const std::vector<Real> radii(centres.size(), 1.0);
  std::vector<WallCandidate3> out;
  std::vector<std::uint32_t> near;
  findWallCandidates3(walls, centres, radii, 0.1, out, near);
  const std::vector<WallCandidate3> expected = {{0, 0, 0}, {0, 0, 1}, {0, 0, 3}, {1, 0, 4},
                                                {1, 0, 5}, {1, 1, 4}, {1, 1, 5}, {1, 1, 6}};
  std::printf("candidates: %zu (expected %zu)\n", out.size(), expected.size());
  EXPECT_EQ(out, expected);
  WallPoint3 at;
  EXPECT_FALSE(wallContactPoint3(floor, 0, centres[3], at));  // behind: one-sided
  EXPECT_TRUE(wallContactPoint3(roof, 1, centres[6], at));
  EXPECT_NEAR(at.distance, std::sqrt(0.5), kTight);
  expectNear(at.point, {2, 0.5, 10}, kTight);
}

TEST(Walls3Load, OppositeForcesGiveTheCouplesMoment) {
  // Forces F and -F at points p and q: no net force, moment (p - q) x F
  // about any centre.
  const Vec3 f{0.3, -1.2, 2}, p{1, 2, 3}, q{-2, 0.5, 1};
  const Vec3 couple = cross(p - q, f);
  for (const Vec3 centre : {Vec3{}, Vec3{10, -4, 7}}) {
    WallLoad3 load;
    addWallContactForce(load, centre, p, f);
    addWallContactForce(load, centre, q, -f);
    std::printf(
        "couple about (%g, %g, %g): M (%.12f, %.12f, %.12f), closed (%.12f, %.12f, "
        "%.12f)\n",
        centre.x, centre.y, centre.z, load.moment.x, load.moment.y, load.moment.z, couple.x,
        couple.y, couple.z);
    expectNear(load.force, {}, kTight);
    expectNear(load.moment, couple, 1e-12);
  }
  // One force along x at height h above the centre: moment -h F about... y:
  // (0, 0, h) x (F, 0, 0) = (0, h F, 0).
  WallLoad3 one;
  addWallContactForce(one, {1, 1, 1}, {1, 1, 3}, {5, 0, 0});
  expectNear(one.moment, {0, 10, 0}, kTight);
}

TEST(Walls3Motion, TheGeometryFollowsTheDisplacement) {
  Wall3 w;
  addSquare(w, 0, 0);
  w.reference = {0.5, 0.5, 0};
  w.velocity = {0, 0, -0.1};
  w = finalized(w);
  for (int i = 0; i < 100; ++i) advanceWall3(w, 0.01);
  expectNear(w.displacement, {0, 0, -0.1}, 1e-15);
  expectNear(w.momentCentre(), {0.5, 0.5, -0.1}, 1e-15);
  expectNear(w.vertex(2), {1, 1, -0.1}, 1e-15);
  const WallPoint3 p = closestOnFacet(w, 0, {0.5, 0.5, 0.4});
  EXPECT_NEAR(p.height, 0.5, 1e-15);
  expectNear(p.point, {0.5, 0.5, -0.1}, 1e-15);
  EXPECT_TRUE(facetContains(w, 0, {1, 1, -0.1}));
  EXPECT_FALSE(facetContains(w, 0, {1, 1, 0}));
  std::printf("moved wall: displacement z %.15f, height above it %.15f\n", w.displacement.z,
              p.height);
}

}  // namespace
}  // namespace debond
