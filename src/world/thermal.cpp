// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The thermal stage and the radial interface pressure of thermal.h.
#include "world/thermal.h"

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <vector>

#include "world/world3.h"

namespace debond {

Real applyThermalIncrement(World3& w, std::span<const Real> alphaOfGroup, Real dT) {
  ParticleStore3& P = w.particles;
  std::vector<Real> dR(P.size(), 0);
  Real largest = 0;
  for (std::size_t p = 0; p < P.size(); ++p) {
    const auto g = static_cast<std::size_t>(P.group[p]);
    const Real alpha = g < alphaOfGroup.size() ? alphaOfGroup[g] : 0;
    dR[p] = alpha * P.radius[p] * dT;
    largest = std::max(largest, std::abs(alpha * dT));
    P.radius[p] += dR[p];
  }
  // Every bond law here accumulates its normal force from dUn (none reads
  // the gap), so the radius change reaches a bond only through this.
  forEachStore(w.bonds, [&](auto& store) {
    for (std::size_t b = 0; b < store.size(); ++b) {
      BondState3& s = store.state[b];
      if (s.status == BondStatus::Broken) continue;
      s.normal += store.coeffs[b].kn * (dR[store.i[b]] + dR[store.j[b]]);
    }
  });
  // The radii grew into the Verlet skin: new neighbour lists.
  w.needsRebuild = true;
  return largest;
}

ThermalStageResult runThermalStage(World3& w, const ThermalStageSettings& s,
                                   std::span<const Real> alphaOfGroup) {
  ThermalStageResult r;
  ParticleStore3& P = w.particles;
  // Walls and prescribed velocities at rest for the stage, the prescribed
  // values kept by tag (a neighbour rebuild may re-sort the spheres).
  const std::size_t tags = P.tagToIndex.size();
  std::vector<Vec3> wallVelocity, fixedVel(tags), fixedSpin(tags);
  std::vector<Real> radius0(tags);
  for (Wall3& wall : w.walls) {
    wallVelocity.push_back(wall.velocity);
    wall.velocity = {};
  }
  for (std::size_t p = 0; p < P.size(); ++p) {
    fixedVel[P.tag[p]] = P.fixedVel[p];
    fixedSpin[P.tag[p]] = P.fixedSpin[p];
    radius0[P.tag[p]] = P.radius[p];
    P.fixedVel[p] = {};
    P.fixedSpin[p] = {};
  }
  const Real startTime = w.time;
  const std::int64_t increments = std::max<std::int64_t>(s.increments, 1);
  const Real dT = s.deltaT / Real(increments);
  constexpr std::int64_t kCheckEvery = 100;
  for (std::int64_t k = 0; k < increments && !(r.status & kStepFailure); ++k) {
    applyThermalIncrement(w, alphaOfGroup, dT);
    ++r.increments;
    // The increment's strain energy is the ledger's new start (no work term
    // books it), so that the blow-up test compares against it.
    resetEnergy(w);
    for (std::int64_t n = 0; n < s.relaxSteps; ++n) {
      const std::uint32_t st = step(w);
      r.status |= st;
      ++r.steps;
      if (st & kStepFailure) break;
      if (s.kineticRatio > 0 && (n + 1) % kCheckEvery == 0) {
        updateStrainEnergy(w);
        if (w.energy.kinetic <= s.kineticRatio * w.energy.strain) break;
      }
    }
  }
  for (std::size_t k = 0; k < w.walls.size(); ++k) w.walls[k].velocity = wallVelocity[k];
  for (std::size_t p = 0; p < P.size(); ++p) {
    P.fixedVel[p] = fixedVel[P.tag[p]];
    P.fixedSpin[p] = fixedSpin[P.tag[p]];
    r.largestRadiusChange =
        std::max(r.largestRadiusChange, std::abs(P.radius[p] / radius0[P.tag[p]] - 1));
  }
  w.time = startTime;
  resetEnergy(w);
  r.kinetic = w.energy.kinetic;
  r.strain = w.energy.strain;
  return r;
}

}  // namespace debond

namespace debond {

RadialPressure radialInterfacePressure(const World3& w, std::int32_t inner, std::int32_t outer,
                                       Vec3 axisPoint, Vec3 axisDir, Real sMin, Real sMax,
                                       Real radius) {
  RadialPressure out;
  const Real axisLength = length(axisDir);
  if (!(axisLength > 0) || !(sMax > sMin)) return out;
  const Vec3 e = (1 / axisLength) * axisDir;
  const ParticleStore3& P = w.particles;
  Real radialForce = 0, radiusSum = 0;
  std::size_t counted = 0;
  // One interaction between spheres i and j with force fj on j: counted when
  // it joins the two groups and its contact point lies in the axial range.
  auto add = [&](std::uint32_t i, std::uint32_t j, Vec3 fj) {
    const std::int32_t gi = P.group[i], gj = P.group[j];
    const bool iInner = gi == inner && gj == outer;
    const bool jInner = gj == inner && gi == outer;
    if (!iInner && !jInner) return false;
    const Vec3 d = P.pos[j] - P.pos[i];
    const Real dist = length(d);
    if (!(dist > 0)) return false;
    const Vec3 n = (1 / dist) * d;
    const Real overlap = P.radius[i] + P.radius[j] - dist;
    const Vec3 xc = P.pos[i] + (P.radius[i] - 0.5 * overlap) * n;
    const Vec3 rel = xc - axisPoint;
    const Real s = dot(rel, e);
    if (s < sMin || s > sMax) return false;
    const Vec3 radial = rel - s * e;
    const Real r = length(radial);
    if (!(r > 0)) return false;
    const Vec3 onInner = iInner ? -1 * fj : fj;
    radialForce -= dot(onInner, (1 / r) * radial);
    radiusSum += r;
    ++counted;
    return true;
  };
  forEachStore(w.bonds, [&](const auto& store) {
    for (std::size_t b = 0; b < store.size(); ++b) {
      const BondState3& st = store.state[b];
      if (st.status == BondStatus::Broken) continue;
      const std::uint32_t i = store.i[b], j = store.j[b];
      const Vec3 d = P.pos[j] - P.pos[i];
      const Real dist = length(d);
      if (!(dist > 0)) continue;
      if (add(i, j, (st.normal / dist) * d + st.shear)) ++out.bonds;
    }
  });
  for (std::size_t c = 0; c < w.contacts.size(); ++c) {
    const auto [i, j] = w.contacts.pair[c];
    const Vec3 d = P.pos[j] - P.pos[i];
    const Real dist = length(d);
    const Real overlap = P.radius[i] + P.radius[j] - dist;
    if (!(overlap > 0) || !(dist > 0)) continue;
    if (add(i, j, (w.contacts.kn[c] * overlap / dist) * d + w.contacts.shear[c])) ++out.contacts;
  }
  if (counted == 0) return out;
  out.radialForce = radialForce;
  out.meanContactRadius = radiusSum / Real(counted);
  out.radius = radius > 0 ? radius : out.meanContactRadius;
  out.pressure = radialForce / (2 * kPi * out.radius * (sMax - sMin));
  return out;
}

}  // namespace debond
