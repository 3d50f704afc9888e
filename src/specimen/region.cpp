// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Region evaluation: signed distances of the primitives (the ellipse by
// Eberly's robust bisection), the min/max rules of constructive geometry for
// unions and differences, bounding boxes, exact primitive areas and a
// quadtree quadrature for the areas of composed regions.
#include "specimen/region.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace debond {

namespace {

// Root of g(s) = (r0 z0 / (s + r0))^2 + (z1 / (s + 1))^2 - 1 by bisection
// (Eberly 2013, "Distance from a point to an ellipse, an ellipsoid, or a
// hyperellipsoid", section 2.3). The bracket is [z1 - 1, |(r0 z0, z1)| - 1].
Real ellipseRoot(Real r0, Real z0, Real z1, Real g) {
  const Real n0 = r0 * z0;
  Real s0 = z1 - 1;
  Real s1 = g < 0 ? 0 : std::hypot(n0, z1) - 1;
  Real s = 0;
  for (int it = 0; it < 160; ++it) {
    s = 0.5 * (s0 + s1);
    if (s == s0 || s == s1 || s1 - s0 <= 1e-15 * (1 + std::abs(s))) break;
    const Real ratio0 = n0 / (s + r0);
    const Real ratio1 = z1 / (s + 1);
    const Real gs = ratio0 * ratio0 + ratio1 * ratio1 - 1;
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

// Unsigned distance from (y0, y1), both >= 0, to the ellipse with semi-axes
// e0 >= e1 > 0 (Eberly's DistancePointEllipse).
Real ellipseDistanceQuadrant(Real e0, Real e1, Real y0, Real y1) {
  if (y1 > 0) {
    if (y0 > 0) {
      const Real z0 = y0 / e0;
      const Real z1 = y1 / e1;
      const Real g = z0 * z0 + z1 * z1 - 1;
      if (g == 0) return 0;
      const Real r0 = (e0 / e1) * (e0 / e1);
      const Real s = ellipseRoot(r0, z0, z1, g);
      const Real x0 = r0 * y0 / (s + r0);
      const Real x1 = y1 / (s + 1);
      return std::hypot(x0 - y0, x1 - y1);
    }
    return std::abs(y1 - e1);
  }
  const Real numer0 = e0 * y0;
  const Real denom0 = e0 * e0 - e1 * e1;
  if (numer0 < denom0) {
    const Real xde0 = numer0 / denom0;
    const Real x0 = e0 * xde0;
    const Real x1 = e1 * std::sqrt(std::max<Real>(0, 1 - xde0 * xde0));
    return std::hypot(x0 - y0, x1);
  }
  return std::abs(y0 - e0);
}

// Area of the part of the unit disc with coordinate >= u.
Real unitDiscCapArea(Real u) {
  u = std::clamp<Real>(u, -1, 1);
  return std::acos(u) - u * std::sqrt(1 - u * u);
}

bool boxesDisjoint(const Box& a, const Box& b) {
  return a.hi.x <= b.lo.x || b.hi.x <= a.lo.x || a.hi.y <= b.lo.y || b.hi.y <= a.lo.y;
}

}  // namespace

Real ellipseSignedDistance(Vec2 p, Vec2 c, Vec2 e) {
  Real y0 = std::abs(p.x - c.x);
  Real y1 = std::abs(p.y - c.y);
  Real e0 = e.x;
  Real e1 = e.y;
  if (e0 < e1) {
    std::swap(e0, e1);
    std::swap(y0, y1);
  }
  const Real g = (y0 / e0) * (y0 / e0) + (y1 / e1) * (y1 / e1) - 1;
  const Real d = ellipseDistanceQuadrant(e0, e1, y0, y1);
  return g < 0 ? -d : d;
}

Region Region::rectangle(Vec2 lo, Vec2 hi) {
  Region r;
  Node n;
  n.kind = Kind::Rectangle;
  n.a = {std::min(lo.x, hi.x), std::min(lo.y, hi.y)};
  n.b = {std::max(lo.x, hi.x), std::max(lo.y, hi.y)};
  r.m_nodes.push_back(n);
  return r;
}

Region Region::ellipse(Vec2 centre, Vec2 semiAxes) {
  Region r;
  Node n;
  n.kind = Kind::Ellipse;
  n.a = centre;
  n.b = semiAxes;
  r.m_nodes.push_back(n);
  return r;
}

Region Region::halfEllipse(Vec2 centre, Vec2 semiAxes, Axis axis, Real cut, Keep keep) {
  Region r;
  Node n;
  n.kind = Kind::HalfEllipse;
  n.a = centre;
  n.b = semiAxes;
  n.cut = cut;
  n.cutAxis = axis;
  n.keep = keep;
  r.m_nodes.push_back(n);
  return r;
}

Region Region::combine(const Region& a, const Region& b, Kind kind) {
  Region r;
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

Region Region::unite(const Region& other) const { return combine(*this, other, Kind::Union); }
Region Region::subtract(const Region& other) const {
  return combine(*this, other, Kind::Difference);
}

Real Region::signedDistance(Vec2 p, Real limit) const {
  return m_nodes.empty() ? kNoLimit : distanceAt(root(), p, limit);
}

Real Region::crossing(Vec2 p, Real r) const { return std::max<Real>(0, signedDistance(p) + r); }

Real Region::distanceAt(std::int32_t index, Vec2 p, Real limit) const {
  const Node& n = m_nodes[static_cast<std::size_t>(index)];
  switch (n.kind) {
    case Kind::Rectangle: {
      // Exact box distance: outside part plus (negative) inside part.
      const Real qx = std::max(n.a.x - p.x, p.x - n.b.x);
      const Real qy = std::max(n.a.y - p.y, p.y - n.b.y);
      const Real outside = std::hypot(std::max<Real>(qx, 0), std::max<Real>(qy, 0));
      return outside + std::min<Real>(std::max(qx, qy), 0);
    }
    case Kind::Ellipse:
    case Kind::HalfEllipse: {
      // Cheap bound first: p lies on the ellipse scaled by rho, and convexity
      // gives |distance| >= |1 - rho| * min(semi-axes).
      const Real ux = (p.x - n.a.x) / n.b.x;
      const Real uy = (p.y - n.a.y) / n.b.y;
      const Real rho = std::sqrt(ux * ux + uy * uy);
      const Real bound = std::abs(1 - rho) * std::min(n.b.x, n.b.y);
      Real d = bound >= limit ? (rho < 1 ? -bound : bound) : ellipseSignedDistance(p, n.a, n.b);
      if (n.kind == Kind::HalfEllipse) {
        const Real coord = n.cutAxis == Axis::X ? p.x : p.y;
        const Real plane = n.keep == Keep::Above ? n.cut - coord : coord - n.cut;
        d = std::max(d, plane);  // intersection of ellipse and half-plane
      }
      return d;
    }
    case Kind::Union:
      return std::min(distanceAt(n.left, p, limit), distanceAt(n.right, p, limit));
    case Kind::Difference:
      return std::max(distanceAt(n.left, p, limit), -distanceAt(n.right, p, limit));
  }
  return kNoLimit;
}

Box Region::bounds() const { return m_nodes.empty() ? Box{} : boundsAt(root()); }

Box Region::boundsAt(std::int32_t index) const {
  const Node& n = m_nodes[static_cast<std::size_t>(index)];
  switch (n.kind) {
    case Kind::Rectangle:
      return {n.a, n.b};
    case Kind::Ellipse:
      return {n.a - n.b, n.a + n.b};
    case Kind::HalfEllipse: {
      Box box{n.a - n.b, n.a + n.b};
      Real& lo = n.cutAxis == Axis::X ? box.lo.x : box.lo.y;
      Real& hi = n.cutAxis == Axis::X ? box.hi.x : box.hi.y;
      if (n.keep == Keep::Above) {
        lo = std::max(lo, n.cut);
      } else {
        hi = std::min(hi, n.cut);
      }
      return box;
    }
    case Kind::Union: {
      const Box l = boundsAt(n.left);
      const Box r = boundsAt(n.right);
      if (l.isEmpty()) return r;
      if (r.isEmpty()) return l;
      return {{std::min(l.lo.x, r.lo.x), std::min(l.lo.y, r.lo.y)},
              {std::max(l.hi.x, r.hi.x), std::max(l.hi.y, r.hi.y)}};
    }
    case Kind::Difference:
      return boundsAt(n.left);
  }
  return {};
}

Real Region::area() const { return m_nodes.empty() ? 0 : areaAt(root()); }

Real Region::areaAt(std::int32_t index) const {
  const Node& n = m_nodes[static_cast<std::size_t>(index)];
  switch (n.kind) {
    case Kind::Rectangle:
      return (n.b.x - n.a.x) * (n.b.y - n.a.y);
    case Kind::Ellipse:
      return kPi * n.b.x * n.b.y;
    case Kind::HalfEllipse: {
      // Scale the ellipse to the unit disc: the kept part is a cap.
      const bool alongX = n.cutAxis == Axis::X;
      const Real u = (n.cut - (alongX ? n.a.x : n.a.y)) / (alongX ? n.b.x : n.b.y);
      const Real cap = n.keep == Keep::Above ? unitDiscCapArea(u) : unitDiscCapArea(-u);
      return n.b.x * n.b.y * cap;
    }
    case Kind::Union:
      if (boxesDisjoint(boundsAt(n.left), boundsAt(n.right))) {
        return areaAt(n.left) + areaAt(n.right);
      }
      break;
    case Kind::Difference:
      if (boxesDisjoint(boundsAt(n.left), boundsAt(n.right))) return areaAt(n.left);
      break;
  }
  return quadratureArea(index, 0);
}

Real Region::areaDeeperThan(Real depth) const {
  if (m_nodes.empty()) return 0;
  return depth > 0 ? quadratureArea(root(), depth) : area();
}

// Quadtree quadrature of {p : d(p) < -depth}: a cell whose centre is farther
// from that set's boundary than its half-diagonal is wholly inside or outside
// (|distance| is a lower bound); at the finest level the inside fraction of a
// cut cell is estimated from the distance of its centre as 1/2 - d/h (exact for
// a straight axis-aligned boundary).
Real Region::quadratureArea(std::int32_t index, Real depth) const {
  const Box box = boundsAt(index);
  const Real side = std::max(box.width(), box.height());
  if (!(side > 0)) return 0;
  constexpr int kMaxDepth = 13;
  Real total = 0;
  struct Cell {
    Vec2 centre;
    Real half;
    int depth;
  };
  std::vector<Cell> stack;
  stack.push_back({box.lo + Vec2{side / 2, side / 2}, side / 2, 0});
  while (!stack.empty()) {
    const Cell c = stack.back();
    stack.pop_back();
    const Real halfDiag = c.half * std::sqrt(Real(2));
    const Real d = distanceAt(index, c.centre, halfDiag + depth) + depth;
    const Real cellArea = 4 * c.half * c.half;
    if (d <= -halfDiag) {
      total += cellArea;
    } else if (d >= halfDiag) {
      continue;
    } else if (c.depth == kMaxDepth) {
      total += cellArea * std::clamp<Real>(0.5 - d / (2 * c.half), 0, 1);
    } else {
      const Real q = c.half / 2;
      for (int k = 0; k < 4; ++k) {
        const Vec2 offset{(k & 1) ? q : -q, (k & 2) ? q : -q};
        stack.push_back({c.centre + offset, q, c.depth + 1});
      }
    }
  }
  return total;
}

Vec2 Region::interiorPoint() const {
  const Box box = bounds();
  constexpr int kSamples = 64;
  Vec2 best = {0.5 * (box.lo.x + box.hi.x), 0.5 * (box.lo.y + box.hi.y)};
  Real bestDistance = signedDistance(best);
  for (int iy = 0; iy < kSamples; ++iy) {
    for (int ix = 0; ix < kSamples; ++ix) {
      const Vec2 p{box.lo.x + (ix + 0.5) * box.width() / kSamples,
                   box.lo.y + (iy + 0.5) * box.height() / kSamples};
      const Real d = signedDistance(p);
      if (d < bestDistance) {
        bestDistance = d;
        best = p;
      }
    }
  }
  return best;
}

}  // namespace debond
