// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
#include "walls/wall_geometry3.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "core/assert.h"

namespace debond {

namespace {

constexpr Real kInf = std::numeric_limits<Real>::infinity();

Vec3 normalised(Vec3 v) {
  const Real len = length(v);
  return len > 0 ? (1 / len) * v : Vec3{};
}

Vec3 componentMin(Vec3 a, Vec3 b) {
  return {std::min(a.x, b.x), std::min(a.y, b.y), std::min(a.z, b.z)};
}
Vec3 componentMax(Vec3 a, Vec3 b) {
  return {std::max(a.x, b.x), std::max(a.y, b.y), std::max(a.z, b.z)};
}

/// Newell's normal of a polygon: twice its area times its unit normal.
Vec3 newellNormal(std::span<const Vec3> v) {
  Vec3 n;
  for (std::size_t k = 0; k < v.size(); ++k) n += cross(v[k], v[(k + 1) % v.size()]);
  return n;
}

std::span<const Vec3> facetVertices(const Wall3& w, const Facet3& f) {
  return {w.vertices.data() + f.first, f.count};
}
std::span<const Vec3> facetInward(const Wall3& w, const Facet3& f) {
  return {w.edgeInward.data() + f.first, f.count};
}

/// Whether q (reference geometry) lies on facet f within the wall's tolerance.
bool containsReference(const Wall3& w, const Facet3& f, Vec3 q) {
  const Real tol = w.tolerance;
  if (std::abs(dot(f.normal, q - f.origin)) > tol) return false;
  if (f.kind == FacetKind::Plane) return true;
  const std::span<const Vec3> v = facetVertices(w, f), m = facetInward(w, f);
  for (std::size_t k = 0; k < v.size(); ++k)
    if (dot(m[k], q - v[k]) < -tol) return false;
  return true;
}

bool boxesTouch(const Facet3& a, const Facet3& b, Real tol) {
  return a.boxLo.x <= b.boxHi.x + tol && b.boxLo.x <= a.boxHi.x + tol &&
         a.boxLo.y <= b.boxHi.y + tol && b.boxLo.y <= a.boxHi.y + tol &&
         a.boxLo.z <= b.boxHi.z + tol && b.boxLo.z <= a.boxHi.z + tol;
}

/// Whether facets a and b touch: a vertex of one lies on the other.
bool facetsTouch(const Wall3& w, const Facet3& a, const Facet3& b) {
  if (a.kind == FacetKind::Plane && b.kind == FacetKind::Plane) return false;
  if (!boxesTouch(a, b, w.tolerance)) return false;
  for (const Vec3 v : facetVertices(w, a))
    if (containsReference(w, b, v)) return true;
  for (const Vec3 v : facetVertices(w, b))
    if (containsReference(w, a, v)) return true;
  return false;
}

std::uint32_t pushPolygon(Wall3& w, std::span<const Vec3> vertices, Vec3 n) {
  Facet3 f;
  f.kind = FacetKind::Polygon;
  f.first = std::uint32_t(w.vertices.size());
  f.count = std::uint32_t(vertices.size());
  f.normal = n;
  f.origin = vertices.empty() ? Vec3{} : vertices[0];
  for (std::size_t k = 0; k < vertices.size(); ++k) {
    w.vertices.push_back(vertices[k]);
    const Vec3 edge = vertices[(k + 1) % vertices.size()] - vertices[k];
    w.edgeInward.push_back(normalised(cross(n, edge)));
  }
  w.facets.push_back(f);
  w.finalized = false;
  return std::uint32_t(w.facets.size() - 1);
}

}  // namespace

// ---- Building -------------------------------------------------------------

std::uint32_t addFacet3(Wall3& wall, std::span<const Vec3> vertices) {
  return pushPolygon(wall, vertices, normalised(newellNormal(vertices)));
}

std::uint32_t addFacet3(Wall3& wall, std::span<const Vec3> vertices, Vec3 outward) {
  const Vec3 n = newellNormal(vertices);
  if (dot(n, outward) >= 0) return pushPolygon(wall, vertices, normalised(n));
  std::vector<Vec3> reversed(vertices.rbegin(), vertices.rend());
  return pushPolygon(wall, reversed, normalised(-n));
}

std::uint32_t addRectangle3(Wall3& wall, Vec3 centre, Vec3 outward, Vec3 halfA, Vec3 halfB) {
  const Vec3 corners[4] = {centre - halfA - halfB, centre + halfA - halfB, centre + halfA + halfB,
                           centre - halfA + halfB};
  return addFacet3(wall, corners, outward);
}

std::uint32_t addPlane3(Wall3& wall, Vec3 point, Vec3 outward) {
  Facet3 f;
  f.kind = FacetKind::Plane;
  f.first = std::uint32_t(wall.vertices.size());
  f.count = 0;
  f.normal = normalised(outward);
  f.origin = point;
  wall.facets.push_back(f);
  wall.finalized = false;
  return std::uint32_t(wall.facets.size() - 1);
}

std::vector<std::string> finalizeWall3(Wall3& w) {
  std::vector<std::string> problems;
  if (w.facets.empty()) problems.push_back("the wall has no facet");
  // Tolerance: relative to the wall's size and its distance from the origin
  // (the round-off of its coordinates).
  Real scale = 0;
  w.boxLo = {kInf, kInf, kInf};
  w.boxHi = {-kInf, -kInf, -kInf};
  for (Facet3& f : w.facets) {
    if (f.kind == FacetKind::Plane) {
      f.boxLo = {-kInf, -kInf, -kInf};
      f.boxHi = {kInf, kInf, kInf};
      scale = std::max({scale, std::abs(f.origin.x), std::abs(f.origin.y), std::abs(f.origin.z)});
    } else {
      f.boxLo = {kInf, kInf, kInf};
      f.boxHi = {-kInf, -kInf, -kInf};
      for (const Vec3 v : facetVertices(w, f)) {
        f.boxLo = componentMin(f.boxLo, v);
        f.boxHi = componentMax(f.boxHi, v);
        scale = std::max({scale, std::abs(v.x), std::abs(v.y), std::abs(v.z)});
      }
      if (f.count > 0) {
        const Vec3 size = f.boxHi - f.boxLo;
        scale = std::max({scale, size.x, size.y, size.z});
      }
    }
    w.boxLo = componentMin(w.boxLo, f.boxLo);
    w.boxHi = componentMax(w.boxHi, f.boxHi);
  }
  w.tolerance = 1e-9 * scale;
  const Real tol = w.tolerance;

  for (std::size_t i = 0; i < w.facets.size(); ++i) {
    const Facet3& f = w.facets[i];
    if (f.kind == FacetKind::Plane) {
      if (!(lengthSq(f.normal) > 0))
        problems.push_back(fmt::format("facet {}: plane with a zero normal", i));
      continue;
    }
    const std::span<const Vec3> v = facetVertices(w, f), m = facetInward(w, f);
    if (v.size() < 3) {
      problems.push_back(
          fmt::format("facet {}: {} vertices, a polygon needs at least 3", i, v.size()));
      continue;
    }
    if (!(lengthSq(f.normal) > 0)) {
      problems.push_back(fmt::format("facet {}: the polygon has no area", i));
      continue;
    }
    bool sound = true;
    for (std::size_t k = 0; k < v.size() && sound; ++k) {
      if (!(length(v[(k + 1) % v.size()] - v[k]) > tol)) {
        problems.push_back(
            fmt::format("facet {}: vertices {} and {} coincide", i, k, (k + 1) % v.size()));
        sound = false;
      } else if (std::abs(dot(f.normal, v[k] - f.origin)) > tol) {
        problems.push_back(fmt::format("facet {}: vertex {} is off the polygon's plane", i, k));
        sound = false;
      }
    }
    for (std::size_t k = 0; k < v.size() && sound; ++k)
      for (std::size_t j = 0; j < v.size() && sound; ++j)
        if (dot(m[k], v[j] - v[k]) < -tol) {
          problems.push_back(
              fmt::format("facet {}: not convex (vertex {} is outside edge {})", i, j, k));
          sound = false;
        }
  }

  w.neighbours.clear();
  for (std::size_t i = 0; i < w.facets.size(); ++i) {
    Facet3& f = w.facets[i];
    f.neighbourFirst = std::uint32_t(w.neighbours.size());
    for (std::size_t j = 0; j < w.facets.size(); ++j)
      if (j != i && facetsTouch(w, f, w.facets[j])) w.neighbours.push_back(std::uint32_t(j));
    f.neighbourCount = std::uint32_t(w.neighbours.size()) - f.neighbourFirst;
  }
  w.finalized = true;
  return problems;
}

Vec3 knifeEdgeFaceDirection(const KnifeEdge3& s, bool back) {
  const Real angle = s.faceAngle + (back ? s.wedgeAngle : 0);
  const Real c = std::cos(angle), sn = std::sin(angle);
  return {c * s.up.x - sn * s.up.y, sn * s.up.x + c * s.up.y, 0};
}

Wall3 knifeEdgeBlade(const KnifeEdge3& s, std::string name, std::vector<std::string>* problems) {
  Wall3 w;
  w.name = std::move(name);
  w.reference = s.edgeCentre;
  const Vec3 z{0, 0, 1};
  const Vec3 e0 = s.edgeCentre - s.halfLength * z, e1 = s.edgeCentre + s.halfLength * z;
  const Vec3 u = knifeEdgeFaceDirection(s, false), b = knifeEdgeFaceDirection(s, true);
  // The body lies between u and b (b is u turned by the wedge angle about
  // +z): the contact face's outward normal is u turned away from b by a
  // right angle, the back face's is b turned away from u.
  const Real turn = s.wedgeAngle >= 0 ? 1 : -1;
  const Vec3 nu = turn * Vec3{u.y, -u.x, 0};
  const Vec3 nb = turn * Vec3{-b.y, b.x, 0};
  const Vec3 face[4] = {e0, e1, e1 + s.faceLength * u, e0 + s.faceLength * u};
  const Vec3 backFace[4] = {e0, e1, e1 + s.faceLength * b, e0 + s.faceLength * b};
  addFacet3(w, face, nu);
  addFacet3(w, backFace, nb);
  std::vector<std::string> found = finalizeWall3(w);
  if (!(std::abs(s.wedgeAngle) > 0 && std::abs(s.wedgeAngle) < kPi))
    found.push_back("the wedge angle must be in (0, pi) in magnitude");
  if (problems) *problems = std::move(found);
  return w;
}

// ---- Closest points -------------------------------------------------------

namespace {

void finish(WallPoint3& r, Vec3 x, Vec3 facetNormal) {
  const Vec3 d = x - r.point;
  r.distance = length(d);
  r.normal = r.distance > 0 ? (1 / r.distance) * d : facetNormal;
}

}  // namespace

WallPoint3 closestOnPlane(Vec3 origin, Vec3 normal, Vec3 x) {
  WallPoint3 r;
  r.height = dot(normal, x - origin);
  r.point = x - r.height * normal;
  r.feature = WallFeature::Face;
  r.index = 0;
  finish(r, x, normal);
  return r;
}

WallPoint3 closestOnPolygon(std::span<const Vec3> v, std::span<const Vec3> inward, Vec3 normal,
                            Vec3 x, Real tolerance) {
  DEBOND_ASSERT(!v.empty() && v.size() == inward.size(), "a polygon has vertices");
  WallPoint3 r;
  r.height = dot(normal, x - v[0]);
  const Vec3 p = x - r.height * normal;  // x projected onto the plane
  r.point = p;
  r.feature = WallFeature::Face;
  r.index = 0;
  const std::size_t n = v.size();
  Real best = kInf;
  for (std::size_t k = 0; k < n; ++k) {
    if (dot(inward[k], p - v[k]) > tolerance) continue;  // well inside edge k
    // On or beyond edge k's line: the closest point of the segment. For a
    // convex polygon the nearest of these segments holds the closest point.
    const Vec3 a = v[k], e = v[(k + 1) % n] - a;
    const Real len2 = lengthSq(e);
    const Real t = len2 > 0 ? std::clamp(dot(p - a, e) / len2, Real(0), Real(1)) : 0;
    const Vec3 q = a + t * e;
    const Real d2 = lengthSq(p - q);
    if (d2 < best) {
      best = d2;
      r.point = q;
      if (t <= 0) {
        r.feature = WallFeature::Vertex;
        r.index = std::uint32_t(k);
      } else if (t >= 1) {
        r.feature = WallFeature::Vertex;
        r.index = std::uint32_t((k + 1) % n);
      } else {
        r.feature = WallFeature::Edge;
        r.index = std::uint32_t(k);
      }
    }
  }
  finish(r, x, normal);
  return r;
}

WallPoint3 closestOnFacet(const Wall3& wall, std::uint32_t facet, Vec3 x) {
  const Facet3& f = wall.facets[facet];
  const Vec3 xr = x - wall.displacement;
  WallPoint3 r = f.kind == FacetKind::Plane
                     ? closestOnPlane(f.origin, f.normal, xr)
                     : closestOnPolygon(facetVertices(wall, f), facetInward(wall, f), f.normal, xr,
                                        wall.tolerance);
  r.point += wall.displacement;
  return r;
}

Real facetHeight(const Wall3& wall, std::uint32_t facet, Vec3 x) {
  const Facet3& f = wall.facets[facet];
  return dot(f.normal, x - wall.displacement - f.origin);
}

bool facetContains(const Wall3& wall, std::uint32_t facet, Vec3 q) {
  return containsReference(wall, wall.facets[facet], q - wall.displacement);
}

// ---- Candidates and the pushed-once rule ---------------------------------

void findWallCandidates3(std::span<const Wall3> walls, std::span<const Vec3> centres,
                         std::span<const Real> radii, Real skin, std::vector<WallCandidate3>& out,
                         std::vector<std::uint32_t>& near) {
  out.clear();
  Real maxRadius = 0;
  for (const Real r : radii) maxRadius = std::max(maxRadius, r);
  const Real grow = maxRadius + skin;
  auto inside = [](Vec3 x, Vec3 lo, Vec3 hi, Real g) {
    return x.x >= lo.x - g && x.x <= hi.x + g && x.y >= lo.y - g && x.y <= hi.y + g &&
           x.z >= lo.z - g && x.z <= hi.z + g;
  };
  for (std::uint32_t wi = 0; wi < walls.size(); ++wi) {
    const Wall3& w = walls[wi];
    DEBOND_ASSERT(w.finalized, "finalizeWall3 after the last facet");
    near.clear();
    for (std::uint32_t s = 0; s < centres.size(); ++s)
      if (inside(centres[s] - w.displacement, w.boxLo, w.boxHi, grow)) near.push_back(s);
    for (std::uint32_t fi = 0; fi < w.facets.size(); ++fi) {
      const Facet3& f = w.facets[fi];
      for (const std::uint32_t s : near) {
        const Real reach = radii[s] + skin;
        if (!inside(centres[s] - w.displacement, f.boxLo, f.boxHi, reach)) continue;
        if (closestOnFacet(w, fi, centres[s]).distance < reach) out.push_back({wi, fi, s});
      }
    }
  }
}

bool wallContactPoint3(const Wall3& wall, std::uint32_t facet, Vec3 x, WallPoint3& at) {
  DEBOND_ASSERT(wall.finalized, "finalizeWall3 after the last facet");
  at = closestOnFacet(wall, facet, x);
  if (!(at.height > 0)) return false;  // one-sided: behind the facet's plane
  if (at.feature == WallFeature::Face) return true;
  const Facet3& f = wall.facets[facet];
  const Real tol = wall.tolerance;
  for (std::uint32_t k = 0; k < f.neighbourCount; ++k) {
    const std::uint32_t g = wall.neighbours[f.neighbourFirst + k];
    const WallPoint3 o = closestOnFacet(wall, g, x);
    if (!(o.height > 0)) continue;
    const bool carries = o.feature == WallFeature::Face || o.distance < at.distance - tol ||
                         (o.distance <= at.distance + tol && g < facet);
    if (carries && facetContains(wall, g, at.point)) return false;
  }
  return true;
}

}  // namespace debond
