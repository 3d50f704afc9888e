// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// 3D regions (region3.h).
#include "specimen/region3.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include "specimen/region.h"

namespace debond {

namespace {

constexpr Real kInf = std::numeric_limits<Real>::infinity();

// Root of sum_i (r_i z_i / (s + r_i))^2 - 1 with r_2 = 1, by bisection
// (Eberly, "Distance from a point to an ellipse, an ellipsoid, or a
// hyperellipsoid", GetRoot for three dimensions).
Real ellipsoidRoot(Real r0, Real r1, Real z0, Real z1, Real z2, Real g) {
  const Real n0 = r0 * z0;
  const Real n1 = r1 * z1;
  Real s0 = z2 - 1;
  Real s1 = g < 0 ? 0 : std::sqrt(n0 * n0 + n1 * n1 + z2 * z2) - 1;
  Real s = 0;
  for (int i = 0; i < 1100; ++i) {
    s = 0.5 * (s0 + s1);
    // Points near the surface have their root near 0: stop at a resolution
    // of rounding relative to 1 (the distance then errs by ~1e-16 e2), not
    // at the subnormal spacing a plain bisection would reach.
    if (s == s0 || s == s1 || s1 - s0 <= 4e-16 * std::max<Real>(1, std::abs(s))) break;
    const Real q0 = n0 / (s + r0);
    const Real q1 = n1 / (s + r1);
    const Real q2 = z2 / (s + 1);
    const Real gs = q0 * q0 + q1 * q1 + q2 * q2 - 1;
    if (gs > 0) {
      s0 = s;
    } else if (gs < 0) {
      s1 = s;
    } else {
      break;
    }
  }
  return s;
}

// Unsigned distance from (y0, y1, y2) >= 0 to the ellipsoid with semi-axes
// e0 >= e1 >= e2 > 0 (Eberly, DistancePointEllipsoid).
Real ellipsoidDistanceOctant(Real e0, Real e1, Real e2, Real y0, Real y1, Real y2) {
  auto ellipse = [](Real a, Real b, Real u, Real v) {
    return std::abs(ellipseSignedDistance({u, v}, {0, 0}, {a, b}));
  };
  if (y2 > 0) {
    if (y1 > 0) {
      if (y0 > 0) {
        const Real z0 = y0 / e0;
        const Real z1 = y1 / e1;
        const Real z2 = y2 / e2;
        const Real g = z0 * z0 + z1 * z1 + z2 * z2 - 1;
        if (g == 0) return 0;
        const Real r0 = (e0 / e2) * (e0 / e2);
        const Real r1 = (e1 / e2) * (e1 / e2);
        const Real s = ellipsoidRoot(r0, r1, z0, z1, z2, g);
        const Real x0 = r0 * y0 / (s + r0);
        const Real x1 = r1 * y1 / (s + r1);
        const Real x2 = y2 / (s + 1);
        return std::sqrt((x0 - y0) * (x0 - y0) + (x1 - y1) * (x1 - y1) + (x2 - y2) * (x2 - y2));
      }
      return ellipse(e1, e2, y1, y2);
    }
    if (y0 > 0) return ellipse(e0, e2, y0, y2);
    return std::abs(y2 - e2);
  }
  const Real denom0 = e0 * e0 - e2 * e2;
  const Real denom1 = e1 * e1 - e2 * e2;
  const Real numer0 = e0 * y0;
  const Real numer1 = e1 * y1;
  if (numer0 < denom0 && numer1 < denom1) {
    const Real xde0 = numer0 / denom0;
    const Real xde1 = numer1 / denom1;
    const Real discr = 1 - xde0 * xde0 - xde1 * xde1;
    if (discr > 0) {
      const Real x0 = e0 * xde0;
      const Real x1 = e1 * xde1;
      const Real x2 = e2 * std::sqrt(discr);
      return std::sqrt((x0 - y0) * (x0 - y0) + (x1 - y1) * (x1 - y1) + x2 * x2);
    }
  }
  return ellipse(e0, e1, y0, y1);
}

Box3 unboundedBox() { return {{-kInf, -kInf, -kInf}, {kInf, kInf, kInf}}; }

}  // namespace

bool Box3::isFinite() const {
  return std::isfinite(lo.x) && std::isfinite(lo.y) && std::isfinite(lo.z) && std::isfinite(hi.x) &&
         std::isfinite(hi.y) && std::isfinite(hi.z);
}

Real ellipsoidSignedDistance(Vec3 p, Vec3 c, Vec3 e) {
  std::array<std::pair<Real, Real>, 3> axes = {
      {{e.x, std::abs(p.x - c.x)}, {e.y, std::abs(p.y - c.y)}, {e.z, std::abs(p.z - c.z)}}};
  std::sort(axes.begin(), axes.end(),
            [](const auto& u, const auto& v) { return u.first > v.first; });
  Real g = -1;
  for (const auto& [ei, yi] : axes) g += (yi / ei) * (yi / ei);
  const Real d = ellipsoidDistanceOctant(axes[0].first, axes[1].first, axes[2].first,
                                         axes[0].second, axes[1].second, axes[2].second);
  return g < 0 ? -d : d;
}

Region3 Region3::box(Vec3 lo, Vec3 hi) {
  Region3 r;
  Node n;
  n.kind = Kind::Box;
  n.a = {std::min(lo.x, hi.x), std::min(lo.y, hi.y), std::min(lo.z, hi.z)};
  n.b = {std::max(lo.x, hi.x), std::max(lo.y, hi.y), std::max(lo.z, hi.z)};
  r.m_nodes.push_back(n);
  return r;
}

Region3 Region3::cylinder(Vec3 p0, Vec3 p1, Real radius) {
  if (!(length(p1 - p0) > 0) || !(radius > 0)) {
    throw std::invalid_argument("cylinder: the end points must differ and the radius be > 0");
  }
  Region3 r;
  Node n;
  n.kind = Kind::Cylinder;
  n.a = p0;
  n.b = p1;
  n.radius = radius;
  r.m_nodes.push_back(n);
  return r;
}

Region3 Region3::cylinder(Axis3 axis, Vec3 centre, Real length, Real radius) {
  Vec3 half;
  (axis == Axis3::X ? half.x : (axis == Axis3::Y ? half.y : half.z)) = 0.5 * length;
  return cylinder(centre - half, centre + half, radius);
}

Region3 Region3::ellipsoid(Vec3 centre, Vec3 semiAxes) {
  if (!(semiAxes.x > 0 && semiAxes.y > 0 && semiAxes.z > 0)) {
    throw std::invalid_argument("ellipsoid: the semi-axes must be > 0");
  }
  Region3 r;
  Node n;
  n.kind = Kind::Ellipsoid;
  n.a = centre;
  n.b = semiAxes;
  r.m_nodes.push_back(n);
  return r;
}

Region3 Region3::halfSpace(Vec3 point, Vec3 normal) {
  const Real len = length(normal);
  if (!(len > 0)) throw std::invalid_argument("halfSpace: the normal must be non-zero");
  Region3 r;
  Node n;
  n.kind = Kind::HalfSpace;
  n.a = point;
  n.b = (1 / len) * normal;
  r.m_nodes.push_back(n);
  return r;
}

Region3 Region3::halfSpace(Axis3 axis, Real cut, bool keepAbove) {
  Vec3 point;
  Vec3 normal;
  const Real s = keepAbove ? -1 : 1;
  if (axis == Axis3::X) {
    point.x = cut;
    normal.x = s;
  } else if (axis == Axis3::Y) {
    point.y = cut;
    normal.y = s;
  } else {
    point.z = cut;
    normal.z = s;
  }
  return halfSpace(point, normal);
}

Region3 Region3::combine(const Region3& a, const Region3& b, Kind kind) {
  if (a.empty() || b.empty()) throw std::invalid_argument("region: operand is empty");
  Region3 r;
  r.m_nodes = a.m_nodes;
  const auto offset = static_cast<std::int32_t>(a.m_nodes.size());
  for (Node n : b.m_nodes) {
    if (n.left >= 0) n.left += offset;
    if (n.right >= 0) n.right += offset;
    r.m_nodes.push_back(n);
  }
  Node op;
  op.kind = kind;
  op.left = offset - 1;
  op.right = static_cast<std::int32_t>(r.m_nodes.size()) - 1;
  r.m_nodes.push_back(op);
  return r;
}

Region3 Region3::intersect(const Region3& other) const {
  return combine(*this, other, Kind::Intersection);
}
Region3 Region3::unite(const Region3& other) const { return combine(*this, other, Kind::Union); }
Region3 Region3::subtract(const Region3& other) const {
  return combine(*this, other, Kind::Difference);
}

Real Region3::signedDistance(Vec3 p, Real limit) const {
  if (m_nodes.empty()) return kInf;
  return distanceAt(root(), p, limit);
}

Real Region3::distanceAt(std::int32_t node, Vec3 p, Real limit) const {
  const Node& n = m_nodes[static_cast<std::size_t>(node)];
  switch (n.kind) {
    case Kind::Box: {
      const Vec3 c = 0.5 * (n.a + n.b);
      const Vec3 h = 0.5 * (n.b - n.a);
      const Vec3 q{std::abs(p.x - c.x) - h.x, std::abs(p.y - c.y) - h.y, std::abs(p.z - c.z) - h.z};
      const Vec3 out{std::max<Real>(q.x, 0), std::max<Real>(q.y, 0), std::max<Real>(q.z, 0)};
      return length(out) + std::min<Real>(std::max({q.x, q.y, q.z}), 0);
    }
    case Kind::Cylinder: {
      const Vec3 axis = n.b - n.a;
      const Real len = length(axis);
      const Vec3 u = (1 / len) * axis;
      const Vec3 d = p - n.a;
      const Real t = dot(d, u);
      const Real radial = length(d - t * u) - n.radius;
      const Real along = std::abs(t - 0.5 * len) - 0.5 * len;
      const Real ro = std::max<Real>(radial, 0);
      const Real ao = std::max<Real>(along, 0);
      return std::sqrt(ro * ro + ao * ao) + std::min<Real>(std::max(radial, along), 0);
    }
    case Kind::Ellipsoid: {
      const Vec3 q{(p.x - n.a.x) / n.b.x, (p.y - n.a.y) / n.b.y, (p.z - n.a.z) / n.b.z};
      const Real eMin = std::min({n.b.x, n.b.y, n.b.z});
      const Real bound = eMin * (length(q) - 1);
      if (std::abs(bound) >= limit) return bound;
      return ellipsoidSignedDistance(p, n.a, n.b);
    }
    case Kind::HalfSpace:
      return dot(p - n.a, n.b);
    case Kind::Intersection:
      return std::max(distanceAt(n.left, p, limit), distanceAt(n.right, p, limit));
    case Kind::Union:
      return std::min(distanceAt(n.left, p, limit), distanceAt(n.right, p, limit));
    case Kind::Difference:
      return std::max(distanceAt(n.left, p, limit), -distanceAt(n.right, p, limit));
  }
  return kInf;
}

bool Region3::insideAt(std::int32_t node, Vec3 p) const {
  const Node& n = m_nodes[static_cast<std::size_t>(node)];
  switch (n.kind) {
    case Kind::Box:
      return p.x >= n.a.x && p.x <= n.b.x && p.y >= n.a.y && p.y <= n.b.y && p.z >= n.a.z &&
             p.z <= n.b.z;
    case Kind::Ellipsoid: {
      const Vec3 q{(p.x - n.a.x) / n.b.x, (p.y - n.a.y) / n.b.y, (p.z - n.a.z) / n.b.z};
      return lengthSq(q) <= 1;
    }
    case Kind::Cylinder:
    case Kind::HalfSpace:
      return distanceAt(node, p, kNoLimit) <= 0;
    case Kind::Intersection:
      return insideAt(n.left, p) && insideAt(n.right, p);
    case Kind::Union:
      return insideAt(n.left, p) || insideAt(n.right, p);
    case Kind::Difference:
      return insideAt(n.left, p) && !insideAt(n.right, p);
  }
  return false;
}

Vec3 Region3::gradient(Vec3 p, Real h) const {
  auto diff = [&](Vec3 e) { return signedDistance(p + e) - signedDistance(p - e); };
  const Vec3 g{diff({h, 0, 0}), diff({0, h, 0}), diff({0, 0, h})};
  const Real len = length(g);
  return len > 0 ? (1 / len) * g : Vec3{};
}

Box3 Region3::boundsAt(std::int32_t node) const {
  const Node& n = m_nodes[static_cast<std::size_t>(node)];
  switch (n.kind) {
    case Kind::Box:
      return {n.a, n.b};
    case Kind::Cylinder: {
      const Vec3 axis = n.b - n.a;
      const Vec3 u = (1 / length(axis)) * axis;
      // A disc of radius r normal to u reaches r sqrt(1 - u_i^2) along axis i.
      const Vec3 ext{n.radius * std::sqrt(std::max<Real>(0, 1 - u.x * u.x)),
                     n.radius * std::sqrt(std::max<Real>(0, 1 - u.y * u.y)),
                     n.radius * std::sqrt(std::max<Real>(0, 1 - u.z * u.z))};
      return {Vec3{std::min(n.a.x, n.b.x), std::min(n.a.y, n.b.y), std::min(n.a.z, n.b.z)} - ext,
              Vec3{std::max(n.a.x, n.b.x), std::max(n.a.y, n.b.y), std::max(n.a.z, n.b.z)} + ext};
    }
    case Kind::Ellipsoid:
      return {n.a - n.b, n.a + n.b};
    case Kind::HalfSpace: {
      Box3 b = unboundedBox();
      // An axis-aligned half-space bounds one side.
      const int nonZero = (n.b.x != 0) + (n.b.y != 0) + (n.b.z != 0);
      if (nonZero == 1) {
        if (n.b.x > 0) b.hi.x = n.a.x;
        if (n.b.x < 0) b.lo.x = n.a.x;
        if (n.b.y > 0) b.hi.y = n.a.y;
        if (n.b.y < 0) b.lo.y = n.a.y;
        if (n.b.z > 0) b.hi.z = n.a.z;
        if (n.b.z < 0) b.lo.z = n.a.z;
      }
      return b;
    }
    case Kind::Intersection: {
      const Box3 l = boundsAt(n.left);
      const Box3 r = boundsAt(n.right);
      return {{std::max(l.lo.x, r.lo.x), std::max(l.lo.y, r.lo.y), std::max(l.lo.z, r.lo.z)},
              {std::min(l.hi.x, r.hi.x), std::min(l.hi.y, r.hi.y), std::min(l.hi.z, r.hi.z)}};
    }
    case Kind::Union: {
      const Box3 l = boundsAt(n.left);
      const Box3 r = boundsAt(n.right);
      return {{std::min(l.lo.x, r.lo.x), std::min(l.lo.y, r.lo.y), std::min(l.lo.z, r.lo.z)},
              {std::max(l.hi.x, r.hi.x), std::max(l.hi.y, r.hi.y), std::max(l.hi.z, r.hi.z)}};
    }
    case Kind::Difference:
      return boundsAt(n.left);
  }
  return unboundedBox();
}

Real Region3::volume(int cells) const {
  if (m_nodes.empty()) return 0;
  const Node& n = m_nodes.back();
  switch (n.kind) {
    case Kind::Box:
      return Box3{n.a, n.b}.volume();
    case Kind::Cylinder:
      return kPi * n.radius * n.radius * length(n.b - n.a);
    case Kind::Ellipsoid:
      return 4.0 / 3.0 * kPi * n.b.x * n.b.y * n.b.z;
    default:
      break;
  }
  const Box3 b = bounds();
  if (!b.isFinite() || b.isEmpty()) return 0;
  const Vec3 s = b.size();
  const Real h = std::max({s.x, s.y, s.z}) / std::max(cells, 1);
  const auto count = [h](Real len) { return std::max<long>(1, std::lround(std::ceil(len / h))); };
  const long nx = count(s.x);
  const long ny = count(s.y);
  const long nz = count(s.z);
  const Real hx = s.x / static_cast<Real>(nx);
  const Real hy = s.y / static_cast<Real>(ny);
  const Real hz = s.z / static_cast<Real>(nz);
  long inside = 0;
  for (long k = 0; k < nz; ++k) {
    for (long j = 0; j < ny; ++j) {
      for (long i = 0; i < nx; ++i) {
        const Vec3 p{b.lo.x + (static_cast<Real>(i) + 0.5) * hx,
                     b.lo.y + (static_cast<Real>(j) + 0.5) * hy,
                     b.lo.z + (static_cast<Real>(k) + 0.5) * hz};
        inside += contains(p) ? 1 : 0;
      }
    }
  }
  return static_cast<Real>(inside) * hx * hy * hz;
}

}  // namespace debond
