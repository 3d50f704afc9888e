// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Blade shape and placement: a coarse scan from far left, then bisection
// for the position where the blade first comes within `clearance` of a disc.
#include "setup/blade.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace debond {

BladeGeometry bladeShape(const BladeDef& def, Vec2 tip, Real faceLength) {
  BladeGeometry g;
  const Real lean = def.style == "inclined" ? 1 : -1;  // + leans over the droplet (+x)
  g.faceDirection = {lean * std::sin(def.faceAngle), std::cos(def.faceAngle)};
  // The back face: the face direction turned away from the droplet (+ angle
  // is anticlockwise, towards -x) by the wedge angle.
  const Real c = std::cos(def.wedgeAngle), s = std::sin(def.wedgeAngle);
  const Vec2 u = g.faceDirection;
  const Vec2 back{c * u.x - s * u.y, s * u.x + c * u.y};
  g.tip = tip;
  g.points = {tip + faceLength * back, tip, tip + faceLength * u};
  return g;
}

namespace {

/// Smallest gap between the blade polyline and any disc surface (unit: m).
Real clearanceOf(const ParticleStore& P, const std::vector<Vec2>& pts) {
  Real gap = std::numeric_limits<Real>::infinity();
  for (std::size_t p = 0; p < P.size(); ++p)
    for (std::size_t k = 0; k + 1 < pts.size(); ++k) {
      Real t;
      const Vec2 c = closestOnSegment(pts[k], pts[k + 1], P.pos[p], t);
      gap = std::min(gap, length(P.pos[p] - c) - P.radius[p]);
    }
  return gap;
}

}  // namespace

BladeGeometry placeBlade(const World& w, const BladeDef& def) {
  const ParticleStore& P = w.particles;
  std::int32_t fibre = -1;
  for (std::int32_t g = 0; g < w.groupCount(); ++g)
    if (w.groupNames[std::size_t(g)] == "fibre") fibre = g;
  BladeGeometry none;
  if (fibre < 0) {
    none.error = "the blade needs a group named 'fibre' (its tip stands above the fibre surface)";
    return none;
  }
  Real fibreTop = -std::numeric_limits<Real>::infinity();
  Real top = fibreTop, left = std::numeric_limits<Real>::infinity();
  for (std::size_t p = 0; p < P.size(); ++p) {
    top = std::max(top, P.pos[p].y + P.radius[p]);
    if (P.group[p] == fibre)
      fibreTop = std::max(fibreTop, P.pos[p].y + P.radius[p]);
    else
      left = std::min(left, P.pos[p].x - P.radius[p]);
  }
  if (!std::isfinite(left)) {
    none.error = "the blade needs particles outside the fibre (the droplet) to push";
    return none;
  }
  const Real tipY = fibreTop + def.tipGap;
  const Real faceLength = def.height > 0 ? def.height : (top - tipY) * 1.15 + 2 * def.tipGap;
  auto shapeAt = [&](Real x) { return bladeShape(def, {x, tipY}, faceLength); };
  // Scan from well left of the droplet until the blade is within clearance.
  const Real step = 0.2 * def.clearance + 0.05e-6;
  Real xClear = left - faceLength - 4 * def.tipGap;
  if (clearanceOf(P, shapeAt(xClear).points) < def.clearance) {
    none.error = "the blade cannot be placed clear of the specimen";
    return none;
  }
  Real xHit = xClear;
  while (clearanceOf(P, shapeAt(xHit).points) >= def.clearance) {
    xClear = xHit;
    xHit += step;
    if (xHit > left + faceLength * 4) {
      none.error = "the blade never reaches the droplet";
      return none;
    }
  }
  for (int it = 0; it < 40; ++it) {
    const Real mid = 0.5 * (xClear + xHit);
    (clearanceOf(P, shapeAt(mid).points) >= def.clearance ? xClear : xHit) = mid;
  }
  return shapeAt(xClear);
}

}  // namespace debond
