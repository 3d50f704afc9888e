// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The arm tension test. The arm's specimen is the DCB specimen's region
// intersected with the arm group's region (written A - (A - B), the two
// operations regions have), so the lattice has the same origin and the arm
// the same particles as in the DCB.
#include "dcb/arm_tension.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "setup/build_world.h"

namespace debond {

namespace {

RegionDef difference(RegionDef a, RegionDef b) {
  RegionDef d;
  d.shape = RegionDef::Shape::Difference;
  d.parts = {std::move(a), std::move(b)};
  return d;
}

RegionDef rectangle(Vec2 lo, Vec2 hi) {
  RegionDef r;
  r.shape = RegionDef::Shape::Rectangle;
  r.min = lo;
  r.max = hi;
  return r;
}

/// The arm alone, held at its left end and pulled at its right end.
ScenarioDef armScenario(const ScenarioDef& dcb, const GroupDef& group, Real pullSpeed,
                        std::vector<std::string>& errors) {
  ScenarioDef d = dcb;
  d.name = dcb.name + "-arm";
  d.specimen.region =
      difference(dcb.specimen.region, difference(dcb.specimen.region, *group.region));
  GroupDef only = group;
  only.region.reset();
  d.groups = {only};
  d.bonds.clear();
  for (const BondDef& b : dcb.bonds) {
    const auto inArm = [&](const std::string& g) { return g == group.name || g == "*"; };
    if (inArm(b.groupA) && inArm(b.groupB)) d.bonds.push_back(b);
  }
  if (d.bonds.empty())
    errors.push_back(fmt::format("no bond rule joins group '{}' to itself", group.name));
  const Box box = toRegion(d.specimen.region).bounds();
  Box arm = toRegion(*group.region).bounds();
  arm.lo = {std::max(arm.lo.x, box.lo.x), std::max(arm.lo.y, box.lo.y)};
  arm.hi = {std::min(arm.hi.x, box.hi.x), std::min(arm.hi.y, box.hi.y)};
  // One column of discs at each end: their centres lie within a diameter.
  const Real diameter = 2 * (dcb.specimen.kind == SpecimenDef::Kind::Random ? dcb.specimen.radiusMax
                                                                            : dcb.specimen.radius);
  if (!(diameter > 0)) errors.push_back("the arm tension test needs a lattice or random specimen");
  const Real pad = diameter;
  BoundaryDef held;
  held.name = "held_end";
  held.select.region =
      rectangle({arm.lo.x - pad, arm.lo.y - pad}, {arm.lo.x + diameter, arm.hi.y + pad});
  held.fixVx = held.fixVy = true;
  BoundaryDef pulled;
  pulled.name = "pulled_end";
  pulled.select.region =
      rectangle({arm.hi.x - diameter, arm.lo.y - pad}, {arm.hi.x + pad, arm.hi.y + pad});
  pulled.fixVx = true;
  pulled.velocity = {pullSpeed, 0};
  d.boundaries = {held, pulled};
  d.walls.clear();
  d.blade.enabled = false;
  // A static measurement: damping only makes the motion die out sooner, so
  // the arm test uses PFC's local damping whatever the DCB run uses.
  d.localDamping = 0.7;
  d.viscousDamping = 0;
  return d;
}

}  // namespace

ArmTensionResult measureArmModulus(const ScenarioDef& dcb, const std::string& groupName,
                                   const ArmTensionOptions& options) {
  ArmTensionResult out;
  const auto clock0 = std::chrono::steady_clock::now();
  const auto group = std::find_if(dcb.groups.begin(), dcb.groups.end(),
                                  [&](const GroupDef& g) { return g.name == groupName; });
  if (group == dcb.groups.end() || !group->region) {
    out.errors.push_back(
        fmt::format("the arm group '{}' is not a [[group]] with a region", groupName));
    return out;
  }
  // Build once at unit speed to learn the geometry and the time step, then
  // scale the prescribed velocity to reach the strain in the ramp time.
  ScenarioDef def = armScenario(dcb, *group, 1, out.errors);
  if (!out.ok()) return out;
  BuildResult built = buildWorld(def);
  for (auto& e : built.errors) out.errors.push_back("arm tension test: " + e);
  if (!out.ok()) return out;
  World& w = built.world;
  ParticleStore& P = w.particles;
  std::vector<std::uint32_t> held, pulled;
  for (std::size_t p = 0; p < P.size(); ++p) {
    if (!(P.fixity[p] & kFixVx)) continue;
    (P.fixedVel[p].x > 0 ? pulled : held).push_back(P.tag[p]);
  }
  if (held.empty() || pulled.empty()) {
    out.errors.push_back("arm tension test: the arm has no end columns to grip");
    return out;
  }
  // Grips and initial positions by tag (indices may be re-sorted).
  std::vector<Vec2> start(P.size());
  for (std::size_t p = 0; p < P.size(); ++p) start[P.tag[p]] = P.pos[p];
  auto meanX = [&](const std::vector<std::uint32_t>& tags, bool initial) {
    Real s = 0;
    for (auto t : tags) s += initial ? start[t].x : P.pos[P.indexOf(t)].x;
    return s / Real(tags.size());
  };
  out.gaugeLength = meanX(pulled, true) - meanX(held, true);
  Real yLo = std::numeric_limits<Real>::infinity(), yHi = -yLo, rMin = yLo;
  for (std::size_t p = 0; p < P.size(); ++p) {
    yLo = std::min(yLo, P.pos[p].y - P.radius[p]);
    yHi = std::max(yHi, P.pos[p].y + P.radius[p]);
    rMin = std::min(rMin, P.radius[p]);
  }
  out.armThickness = yHi - yLo;
  out.particleCount = P.size();

  const Real columns = out.gaugeLength / (2 * rMin);
  const auto rampSteps =
      std::int64_t(std::ceil(options.rampLength * columns * w.dtEstimate / w.dt));
  const Real speed = options.strain * out.gaugeLength / (Real(rampSteps) * w.dt);
  for (auto t : pulled) P.fixedVel[P.indexOf(t)].x = P.vel[P.indexOf(t)].x = speed;
  std::uint32_t status = run(w, rampSteps);
  for (auto t : pulled) P.fixedVel[P.indexOf(t)].x = P.vel[P.indexOf(t)].x = 0;
  status |= run(w, rampSteps);
  out.steps = w.stepCount;
  out.timeStep = w.dt;
  if (status & kStepFailure) {
    out.errors.push_back("arm tension test: " + describeStatus(w, status));
    return out;
  }

  // Stress from the two grip reactions; strain from the middle third.
  Real tension = 0;
  for (auto t : pulled) tension -= P.force[P.indexOf(t)].x;
  for (auto t : held) tension += P.force[P.indexOf(t)].x;
  out.stress = 0.5 * tension / (out.armThickness * w.settings.thickness);
  const Real x0 = meanX(held, true), third = out.gaugeLength / 3;
  Real n = 0, sx = 0, su = 0, sxx = 0, sxu = 0;
  for (std::size_t p = 0; p < P.size(); ++p) {
    const Real x = start[P.tag[p]].x - x0;
    if (x < third || x > 2 * third) continue;
    const Real u = P.pos[p].x - start[P.tag[p]].x;
    n += 1;
    sx += x;
    su += u;
    sxx += x * x;
    sxu += x * u;
  }
  out.strain = n > 1 ? (n * sxu - sx * su) / (n * sxx - sx * sx) : 0;
  out.gripStrain = (meanX(pulled, false) - meanX(held, false)) / out.gaugeLength - 1;
  updateStrainEnergy(w);
  out.kineticOverStrain = w.energy.strain > 0 ? w.energy.kinetic / w.energy.strain : 0;
  if (!(out.strain > 0) || !(out.stress > 0))
    out.errors.push_back(
        fmt::format("arm tension test: no tension measured (stress {:.3g} Pa, strain {:.3g})",
                    out.stress, out.strain));
  else {
    out.modulus = out.stress / out.strain;
    out.gripModulus = out.stress / out.gripStrain;
  }
  out.wallSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - clock0).count();
  return out;
}

}  // namespace debond
