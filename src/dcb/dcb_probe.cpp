// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// DCB measurements. The interface is scanned bond by bond at each sample
// (O(bonds), a few thousand per sample at most): cheap next to the steps
// between samples, and free of any bookkeeping that could drift from the
// bond stores.
#include "dcb/dcb_probe.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace debond {

namespace {

/// Contact point x_c = x_i + (R_i - U^n / 2) n (docs/models.md section 1).
Vec2 contactPoint(Vec2 xi, Vec2 xj, Real ri, Real rj) {
  const Vec2 d = xj - xi;
  const Real L = length(d);
  const Real overlap = ri + rj - L;
  return xi + (ri - 0.5 * overlap) * (L > 0 ? (1 / L) * d : Vec2{});
}

bool joinsArms(const ParticleStore& P, const DcbGeometry& g, std::uint32_t i, std::uint32_t j) {
  const std::int32_t a = P.group[i], b = P.group[j];
  return (a == g.upperGroup && b == g.lowerGroup) || (a == g.lowerGroup && b == g.upperGroup);
}

/// Calls fn(i, j, state, x) for every bond of every model that joins the
/// arms, x being its contact point in the initial configuration (unit: m).
template <class Fn>
void forEachInterfaceBond(const World& w, const DcbGeometry& g, Fn&& fn) {
  const ParticleStore& P = w.particles;
  forEachStore(w.bonds, [&](const auto& store) {
    for (std::size_t b = 0; b < store.size(); ++b) {
      const std::uint32_t i = store.i[b], j = store.j[b];
      if (!joinsArms(P, g, i, j)) continue;
      const Vec2 xi = g.start[store.tagI[b]], xj = g.start[store.tagJ[b]];
      fn(i, j, store.state[b], contactPoint(xi, xj, P.radius[i], P.radius[j]).x);
    }
  });
}

}  // namespace

DcbGeometry dcbGeometry(const World& w, const Loading& load) {
  DcbGeometry g;
  const ParticleStore& P = w.particles;
  g.start.resize(P.size());
  for (std::size_t p = 0; p < P.size(); ++p) g.start[P.tag[p]] = P.pos[p];
  Real vUp = 0, vDown = 0, xSum = 0;
  for (std::uint32_t tag : load.driven) {
    const std::uint32_t p = P.indexOf(tag);
    if (!(P.fixity[p] & kFixVy)) continue;
    const Real vy = P.fixedVel[p].y;
    if (vy == 0) continue;
    auto& arm = vy > 0 ? g.upperEnd : g.lowerEnd;
    std::int32_t& group = vy > 0 ? g.upperGroup : g.lowerGroup;
    if (group >= 0 && group != P.group[p])
      g.errors.push_back(fmt::format("the particles pulled {} belong to more than one group",
                                     vy > 0 ? "up" : "down"));
    group = P.group[p];
    arm.push_back(tag);
    (vy > 0 ? vUp : vDown) = vy;
    xSum += P.pos[p].x;
  }
  if (g.upperEnd.empty() || g.lowerEnd.empty()) {
    g.errors.push_back("a DCB needs particles pulled up (+y) and particles pulled down (-y)");
    return g;
  }
  if (g.upperGroup == g.lowerGroup) g.errors.push_back("the two pulled ends are in the same group");
  g.loadLine = xSum / Real(g.upperEnd.size() + g.lowerEnd.size());
  g.openingRate = vUp - vDown;
  Real yLo = std::numeric_limits<Real>::infinity(), yHi = -yLo;
  Real xLo = yLo, xHi = -yLo;
  for (std::size_t p = 0; p < P.size(); ++p) {
    xLo = std::min(xLo, P.pos[p].x - P.radius[p]);
    xHi = std::max(xHi, P.pos[p].x + P.radius[p]);
    if (P.group[p] != g.upperGroup) continue;
    yLo = std::min(yLo, P.pos[p].y - P.radius[p]);
    yHi = std::max(yHi, P.pos[p].y + P.radius[p]);
  }
  g.armThickness = yHi - yLo;
  g.length = xHi - xLo;
  forEachInterfaceBond(
      w, g, [&](std::uint32_t, std::uint32_t, const BondState&, Real) { ++g.interfaceBonds; });
  if (g.interfaceBonds == 0)
    g.errors.push_back("no bonds join the two arms: there is no interface");
  g.initialTip = dcbCrackTip(w, g);
  return g;
}

Real dcbOpening(const World& w, const DcbGeometry& g) {
  const ParticleStore& P = w.particles;
  auto meanDy = [&](const std::vector<std::uint32_t>& arm) {
    Real s = 0;
    for (std::uint32_t tag : arm) s += P.pos[P.indexOf(tag)].y - g.start[tag].y;
    return arm.empty() ? 0 : s / Real(arm.size());
  };
  return meanDy(g.upperEnd) - meanDy(g.lowerEnd);
}

DcbForces dcbForces(const World& w, const DcbGeometry& g) {
  // P.force is the force the rest of the specimen puts on a particle; the
  // reaction that keeps its prescribed velocity is minus that.
  const ParticleStore& P = w.particles;
  DcbForces f;
  for (std::uint32_t tag : g.upperEnd) f.upper -= P.force[P.indexOf(tag)].y;
  for (std::uint32_t tag : g.lowerEnd) f.lower += P.force[P.indexOf(tag)].y;
  return f;
}

Real dcbCrackTip(const World& w, const DcbGeometry& g) {
  Real tip = std::numeric_limits<Real>::quiet_NaN();
  forEachInterfaceBond(w, g, [&](std::uint32_t, std::uint32_t, const BondState& s, Real x) {
    if (s.status == BondStatus::Broken) return;
    if (std::isnan(tip) || x < tip) tip = x;
  });
  return tip;
}

std::vector<InterfaceBondSample> dcbInterface(const World& w, const DcbGeometry& g) {
  std::vector<InterfaceBondSample> out;
  out.reserve(g.interfaceBonds);
  forEachInterfaceBond(w, g, [&](std::uint32_t i, std::uint32_t j, const BondState& s, Real x) {
    const Real area = (w.particles.radius[i] + w.particles.radius[j]) * w.settings.thickness;
    out.push_back({x, s.normal, s.shear, s.plasticDisp, area, s.status});
  });
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.x < b.x; });
  return out;
}

std::array<std::uint64_t, 3> dcbInterfaceCounts(const World& w, const DcbGeometry& g) {
  std::array<std::uint64_t, 3> n{0, 0, 0};
  forEachInterfaceBond(w, g, [&](std::uint32_t, std::uint32_t, const BondState& s, Real) {
    ++n[static_cast<std::size_t>(s.status)];
  });
  return n;
}

}  // namespace debond
