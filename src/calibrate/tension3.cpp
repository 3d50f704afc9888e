// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The virtual tension test of a sphere world (tension3.h), in the steps of
// tension.cpp: grips and middle third found once, the world stepped with a
// sample every few hundred steps (the grips' speed ramped as in 2D), and
// the record reduced by analyseTension. The grip forces are the interaction
// forces the integrator leaves in ParticleStore3::force.
#include "calibrate/tension3.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "calibrate/tension_loop.h"

namespace debond {

namespace {

constexpr Real kNaN = std::numeric_limits<Real>::quiet_NaN();

/// What stopped the sphere world, in words.
std::string describeStatus3(const World3& w, std::uint32_t status) {
  std::string msg;
  if (status & kStepNaN) msg += "a position or velocity became NaN or infinite; ";
  if (status & kStepEnergyBlowUp)
    msg += fmt::format("kinetic energy {:.3e} J exceeds {} x the work put in; ", w.energy.kinetic,
                       w.settings.blowUpRatio);
  if (status & kStepDtUnstable) msg += "the interactions stiffened beyond the fixed time step; ";
  if (status & kStepRunaway) msg += "a sphere ran far outside the specimen; ";
  if (msg.empty()) msg = "the step failed; ";
  return fmt::format("{}at step {} (t = {:.6e} s)", msg, w.stepCount, w.time);
}

}  // namespace

Real crossSection3(const Region3Def& r) {
  using S = Region3Def::Shape;
  if (r.shape == S::Box) return (r.max.y - r.min.y) * (r.max.z - r.min.z);
  if (r.shape == S::Cylinder) {
    const Vec3 axis = r.end - r.start;
    if (axis.y == 0 && axis.z == 0 && axis.x != 0) return kPi * r.radius * r.radius;
  }
  return 0;
}

TensionGeometry3 tensionGeometry3(const World3& w, Real area) {
  TensionGeometry3 g;
  const ParticleStore3& P = w.particles;
  g.start.resize(P.size());
  for (std::size_t p = 0; p < P.size(); ++p) g.start[P.tag[p]] = P.pos[p];
  if (P.size() == 0) {
    g.errors.push_back("the specimen has no particles");
    return g;
  }
  Real xMin = P.pos[0].x, xMax = xMin;
  Real yLo = P.pos[0].y - P.radius[0], yHi = P.pos[0].y + P.radius[0];
  Real zLo = P.pos[0].z - P.radius[0], zHi = P.pos[0].z + P.radius[0];
  for (std::size_t p = 0; p < P.size(); ++p) {
    xMin = std::min(xMin, P.pos[p].x);
    xMax = std::max(xMax, P.pos[p].x);
    yLo = std::min(yLo, P.pos[p].y - P.radius[p]);
    yHi = std::max(yHi, P.pos[p].y + P.radius[p]);
    zLo = std::min(zLo, P.pos[p].z - P.radius[p]);
    zHi = std::max(zHi, P.pos[p].z + P.radius[p]);
  }
  g.area = area > 0 ? area : (yHi - yLo) * (zHi - zLo);

  // Grips: every sphere whose vx is prescribed, split by x.
  const Real xMid = 0.5 * (xMin + xMax);
  Real vLeft = 0, vRight = 0, innerLeft = -std::numeric_limits<Real>::infinity(),
       innerRight = std::numeric_limits<Real>::infinity();
  for (std::size_t p = 0; p < P.size(); ++p) {
    if (!(P.fixity[p] & kFixVx)) continue;
    if (P.pos[p].x < xMid) {
      g.leftGrip.push_back(P.tag[p]);
      vLeft += P.fixedVel[p].x;
      innerLeft = std::max(innerLeft, P.pos[p].x);
    } else {
      g.rightGrip.push_back(P.tag[p]);
      vRight += P.fixedVel[p].x;
      innerRight = std::min(innerRight, P.pos[p].x);
    }
  }
  std::sort(g.leftGrip.begin(), g.leftGrip.end());
  std::sort(g.rightGrip.begin(), g.rightGrip.end());
  if (g.leftGrip.empty() || g.rightGrip.empty()) {
    g.errors.push_back(
        "a tension specimen needs a grip at each end: spheres with a fixed vx (a [[boundary]] "
        "with fix = [\"vx\"]) on both sides of the specimen's centre");
    return g;
  }
  vLeft /= Real(g.leftGrip.size());
  vRight /= Real(g.rightGrip.size());
  g.separationRate = vRight - vLeft;
  g.gaugeLength = innerRight - innerLeft;
  if (!(g.gaugeLength > 0)) g.errors.push_back("the grips overlap: no gauge length between them");
  if (!(g.separationRate > 0))
    g.errors.push_back(fmt::format(
        "the grips do not move apart (v_right - v_left = {:.3g} m/s): give the right grip a "
        "larger x velocity than the left one",
        g.separationRate));

  // The middle third of the gauge, grips excluded.
  const Real a = innerLeft + g.gaugeLength / 3, b = innerRight - g.gaugeLength / 3;
  for (std::size_t p = 0; p < P.size(); ++p)
    if (!(P.fixity[p] & kFixVx) && P.pos[p].x >= a && P.pos[p].x <= b) g.middle.push_back(P.tag[p]);
  std::sort(g.middle.begin(), g.middle.end());
  if (g.middle.size() < 4)
    g.errors.push_back("the middle third of the gauge holds fewer than 4 spheres");
  return g;
}

TensionSample3 measureTension3(World3& w, const TensionGeometry3& g) {
  TensionSample3 s;
  const ParticleStore3& P = w.particles;
  s.time = w.time;
  s.step = w.stepCount;
  s.strain = tension_detail::readGrips(P, g.leftGrip, g.rightGrip, g.start, s) / g.gaugeLength;
  s.stress = 0.5 * (s.forceLeft + s.forceRight) / g.area;

  // Affine fit of the middle third's displacements: u = u0 + G (x0 - mean x0),
  // G's rows from the normal equations S G_c = b_c, S = sum d d^T, b_c = sum u_c d.
  Vec3 m0{}, mu{};
  for (std::uint32_t tag : g.middle) {
    m0 += g.start[tag];
    mu += P.pos[P.indexOf(tag)] - g.start[tag];
  }
  const Real n = Real(g.middle.size());
  m0 = m0 * (1 / n), mu = mu * (1 / n);
  Real S[3][3] = {}, B[3][3] = {};  // B[c][k] = sum u_c d_k
  for (std::uint32_t tag : g.middle) {
    const Vec3 d = g.start[tag] - m0, u = P.pos[P.indexOf(tag)] - g.start[tag] - mu;
    const Real dv[3] = {d.x, d.y, d.z}, uv[3] = {u.x, u.y, u.z};
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) S[i][k] += dv[i] * dv[k], B[i][k] += uv[i] * dv[k];
  }
  // Inverse of S by cofactors (S is symmetric).
  const Real c00 = S[1][1] * S[2][2] - S[1][2] * S[2][1];
  const Real c01 = S[1][2] * S[2][0] - S[1][0] * S[2][2];
  const Real c02 = S[1][0] * S[2][1] - S[1][1] * S[2][0];
  const Real det = S[0][0] * c00 + S[0][1] * c01 + S[0][2] * c02;
  if (det > 0) {
    const Real inv[3][3] = {{c00 / det, (S[0][2] * S[2][1] - S[0][1] * S[2][2]) / det,
                             (S[0][1] * S[1][2] - S[0][2] * S[1][1]) / det},
                            {c01 / det, (S[0][0] * S[2][2] - S[0][2] * S[2][0]) / det,
                             (S[0][2] * S[1][0] - S[0][0] * S[1][2]) / det},
                            {c02 / det, (S[0][1] * S[2][0] - S[0][0] * S[2][1]) / det,
                             (S[0][0] * S[1][1] - S[0][1] * S[1][0]) / det}};
    // G[c][c] = sum_k B[c][k] inv[k][c]
    auto diag = [&](int c) {
      return B[c][0] * inv[0][c] + B[c][1] * inv[1][c] + B[c][2] * inv[2][c];
    };
    s.axialStrainMiddle = diag(0);
    s.lateralStrain = diag(1);
    s.lateralStrainZ = diag(2);
  }
  updateStrainEnergy(w);
  s.kineticOverStrain = w.energy.strain > 0 ? w.energy.kinetic / w.energy.strain : 0;
  s.yielded = w.bondCounts.total(BondStatus::Yielded);
  s.broken = w.bondCounts.total(BondStatus::Broken);
  s.energy = w.energy;
  return s;
}

TensionResult3 analyseTension3(const std::vector<TensionSample3>& samples,
                               const TensionWindow& window, const TensionCriteria& criteria) {
  std::vector<TensionSample> s(samples.begin(), samples.end());  // lateral = G_yy
  TensionResult3 r;
  static_cast<TensionResult&>(r) = analyseTension(s, window, criteria);
  r.poissonY = r.poisson;
  for (std::size_t k = 0; k < s.size(); ++k) s[k].lateralStrain = samples[k].lateralStrainZ;
  r.poissonZ = analyseTension(s, window, criteria).poisson;
  r.poisson = std::isfinite(r.poissonY) && std::isfinite(r.poissonZ)
                  ? 0.5 * (r.poissonY + r.poissonZ)
                  : kNaN;
  return r;
}

TensionResult3 runTension3(World3& w, const TensionGeometry3& g, const TensionOptions& opt) {
  TensionResult3 r;
  const auto t0 = std::chrono::steady_clock::now();
  if (!g.errors.empty()) {
    r.errors = g.errors;
    return r;
  }
  const Real horizon = opt.targetStrain > 0 ? opt.targetStrain : opt.maxStrain;
  if (!(horizon > 0) || !(w.dt > 0)) {
    r.errors.push_back("give a target strain or a maximum strain > 0 (and initialize the world)");
    return r;
  }
  std::vector<std::uint32_t> grips = g.leftGrip;
  grips.insert(grips.end(), g.rightGrip.begin(), g.rightGrip.end());
  auto pulled = tension_detail::pullApart(
      w, grips, g.gaugeLength, g.separationRate, opt,
      [&](World3& ww) { return measureTension3(ww, g); }, describeStatus3);
  const std::vector<TensionSample3>& rec = pulled.samples;
  const std::string status = pulled.status;
  const std::vector<std::string> runErrors = pulled.errors;
  r = analyseTension3(rec, opt.window, opt.criteria);
  r.samples.assign(rec.begin(), rec.end());
  r.lateralStrainZ.clear();
  for (const TensionSample3& s : rec) r.lateralStrainZ.push_back(s.lateralStrainZ);
  r.status = status;
  r.errors.insert(r.errors.begin(), runErrors.begin(), runErrors.end());
  r.particleCount = w.particles.size();
  r.steps = w.stepCount;
  r.timeStep = w.dt;
  r.gaugeLength = g.gaugeLength;
  r.area = g.area;
  r.width = std::sqrt(g.area);
  r.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

TensionResult3 runTension3(const ScenarioDef& def, const TensionOptions& options,
                           BuildResult3& built) {
  built = buildWorld3(def);
  TensionResult3 r;
  if (!built.errors.empty()) {
    r.errors = built.errors;
    return r;
  }
  const bool lattice = def.specimen.kind != SpecimenDef::Kind::File;
  const TensionGeometry3 g =
      tensionGeometry3(built.world, lattice ? crossSection3(def.specimen.region3) : 0);
  if (!g.errors.empty()) {
    r.errors = g.errors;
    return r;
  }
  TensionOptions opt = options;
  // Without a target strain the scenario's [stop] sets it, as in 2D.
  if (opt.targetStrain <= 0)
    opt.targetStrain = tension_detail::targetStrainFromStop(def, built.world, built.loading.driven,
                                                            g.gaugeLength, g.separationRate);
  if (def.stop.forceDropFraction > 0) opt.criteria.failureFraction = def.stop.forceDropFraction;
  TensionResult3 out = runTension3(built.world, g, opt);
  out.porosity = built.packing.stats.porosity;
  out.coordination = built.packing.stats.meanCoordination;
  return out;
}

TensionResult3 runTension3(const ScenarioDef& def, const TensionOptions& options) {
  BuildResult3 built;
  return runTension3(def, options, built);
}

}  // namespace debond
