// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The virtual tension test (tension.h): grips and middle third found once,
// the world stepped with a sample every few hundred steps, and the record
// reduced by least-squares fits. The grip forces are the interaction forces
// the integrator leaves in ParticleStore::force (before damping, which fixed
// components never get), so no extra pass over the interactions is needed.
#include "calibrate/tension.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "calibrate/tension_loop.h"

namespace debond {

namespace {

constexpr Real kNaN = std::numeric_limits<Real>::quiet_NaN();

/// Least-squares line y = a + b x.
struct LineFit {
  Real slope = kNaN, intercept = kNaN, r2 = 0;
};

LineFit fitLine(const std::vector<Real>& x, const std::vector<Real>& y) {
  LineFit f;
  const std::size_t n = x.size();
  if (n < 2) return f;
  Real mx = 0, my = 0;
  for (std::size_t k = 0; k < n; ++k) mx += x[k], my += y[k];
  mx /= Real(n);
  my /= Real(n);
  Real sxx = 0, sxy = 0, syy = 0;
  for (std::size_t k = 0; k < n; ++k) {
    sxx += (x[k] - mx) * (x[k] - mx);
    sxy += (x[k] - mx) * (y[k] - my);
    syy += (y[k] - my) * (y[k] - my);
  }
  if (!(sxx > 0)) return f;
  f.slope = sxy / sxx;
  f.intercept = my - f.slope * mx;
  f.r2 = syy > 0 ? sxy * sxy / (sxx * syy) : 1;
  return f;
}

/// Grip strain where the curve first falls below `level` after sample `from`,
/// interpolated linearly between samples; NaN when it never does.
Real strainWhereBelow(const std::vector<TensionSample>& s, std::size_t from, Real level) {
  for (std::size_t k = from + 1; k < s.size(); ++k) {
    if (s[k].stress >= level) continue;
    const TensionSample& a = s[k - 1];
    const TensionSample& b = s[k];
    const Real t = a.stress > b.stress ? (a.stress - level) / (a.stress - b.stress) : 1;
    return a.strain + std::clamp(t, Real(0), Real(1)) * (b.strain - a.strain);
  }
  return kNaN;
}

}  // namespace

TensionGeometry tensionGeometry(const World& w, const Loading& load, Real width) {
  TensionGeometry g;
  g.thickness = w.settings.thickness;
  const ParticleStore& P = w.particles;
  g.start.resize(P.size());
  for (std::size_t p = 0; p < P.size(); ++p) g.start[P.tag[p]] = P.pos[p];
  if (P.size() == 0) {
    g.errors.push_back("the specimen has no particles");
    return g;
  }
  Real xMin = P.pos[0].x, xMax = P.pos[0].x, yLo = P.pos[0].y - P.radius[0],
       yHi = P.pos[0].y + P.radius[0];
  for (std::size_t p = 0; p < P.size(); ++p) {
    xMin = std::min(xMin, P.pos[p].x);
    xMax = std::max(xMax, P.pos[p].x);
    yLo = std::min(yLo, P.pos[p].y - P.radius[p]);
    yHi = std::max(yHi, P.pos[p].y + P.radius[p]);
  }
  g.width = width > 0 ? width : yHi - yLo;

  // Grips: every particle whose vx is prescribed, split by x.
  std::vector<std::uint32_t> grip = load.driven;
  grip.insert(grip.end(), load.held.begin(), load.held.end());
  std::sort(grip.begin(), grip.end());
  grip.erase(std::unique(grip.begin(), grip.end()), grip.end());
  const Real xMid = 0.5 * (xMin + xMax);
  Real vLeft = 0, vRight = 0, innerLeft = -std::numeric_limits<Real>::infinity(),
       innerRight = std::numeric_limits<Real>::infinity();
  for (std::uint32_t tag : grip) {
    const std::uint32_t p = P.indexOf(tag);
    if (!(P.fixity[p] & kFixVx)) continue;
    if (P.pos[p].x < xMid) {
      g.leftGrip.push_back(tag);
      vLeft += P.fixedVel[p].x;
      innerLeft = std::max(innerLeft, P.pos[p].x);
    } else {
      g.rightGrip.push_back(tag);
      vRight += P.fixedVel[p].x;
      innerRight = std::min(innerRight, P.pos[p].x);
    }
  }
  if (g.leftGrip.empty() || g.rightGrip.empty()) {
    g.errors.push_back(
        "a tension specimen needs a grip at each end: particles with a fixed vx (a [[boundary]] "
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
  if (g.middle.size() < 3)
    g.errors.push_back("the middle third of the gauge holds fewer than 3 particles");
  return g;
}

TensionSample measureTension(World& w, const TensionGeometry& g) {
  TensionSample s;
  const ParticleStore& P = w.particles;
  s.time = w.time;
  s.step = w.stepCount;
  const Real separationChange = tension_detail::readGrips(P, g.leftGrip, g.rightGrip, g.start, s);
  s.strain = separationChange / g.gaugeLength;
  s.stress = 0.5 * (s.forceLeft + s.forceRight) / (g.width * g.thickness);

  // Affine fit of the middle third's displacements: u = u0 + G (x0 - mean x0).
  Real mx = 0, my = 0, mux = 0, muy = 0;
  for (std::uint32_t tag : g.middle) {
    const Vec2 x0 = g.start[tag], u = P.pos[P.indexOf(tag)] - x0;
    mx += x0.x, my += x0.y, mux += u.x, muy += u.y;
  }
  const Real n = Real(g.middle.size());
  mx /= n, my /= n, mux /= n, muy /= n;
  Real sxx = 0, sxy = 0, syy = 0, uxx = 0, uxy = 0, uyx = 0, uyy = 0;
  for (std::uint32_t tag : g.middle) {
    const Vec2 x0 = g.start[tag], u = P.pos[P.indexOf(tag)] - x0;
    const Real dx = x0.x - mx, dy = x0.y - my, ux = u.x - mux, uy = u.y - muy;
    sxx += dx * dx, sxy += dx * dy, syy += dy * dy;
    uxx += ux * dx, uxy += ux * dy, uyx += uy * dx, uyy += uy * dy;
  }
  const Real det = sxx * syy - sxy * sxy;
  if (det > 0) {
    s.axialStrainMiddle = (uxx * syy - uxy * sxy) / det;
    s.lateralStrain = (uyy * sxx - uyx * sxy) / det;
  }
  updateStrainEnergy(w);
  s.kineticOverStrain = w.energy.strain > 0 ? w.energy.kinetic / w.energy.strain : 0;
  s.yielded = w.bondCounts.total(BondStatus::Yielded);
  s.broken = w.bondCounts.total(BondStatus::Broken);
  s.energy = w.energy;
  return s;
}

TensionResult analyseTension(const std::vector<TensionSample>& s, const TensionWindow& window,
                             const TensionCriteria& criteria) {
  TensionResult r;
  r.modulus = r.gripModulus = r.poisson = kNaN;
  r.yieldStress = r.yieldStrain = r.plateauStrain = r.failureStrain = kNaN;
  if (s.size() < 3) {
    r.errors.push_back("fewer than 3 samples");
    return r;
  }
  std::size_t peak = 0;
  for (std::size_t k = 1; k < s.size(); ++k)
    if (s[k].stress > s[peak].stress) peak = k;
  r.peakStress = s[peak].stress;
  r.peakStrain = s[peak].strain;
  if (!(r.peakStress > 0)) {
    r.errors.push_back("the specimen carried no tension");
    return r;
  }

  // Elastic window.
  std::vector<Real> stress, strain, axial, lateral;
  std::size_t last = 0;
  for (std::size_t k = 0; k < s.size(); ++k) {
    const bool in = window.basis == TensionWindow::Basis::PeakStress
                        ? k <= peak && s[k].stress >= window.lo * r.peakStress &&
                              s[k].stress <= window.hi * r.peakStress
                        : s[k].strain >= window.lo && s[k].strain <= window.hi;
    if (!in) continue;
    stress.push_back(s[k].stress);
    strain.push_back(s[k].strain);
    axial.push_back(s[k].axialStrainMiddle);
    lateral.push_back(s[k].lateralStrain);
    last = k;
  }
  r.windowSamples = int(stress.size());
  if (stress.size() < 3) {
    r.errors.push_back(
        fmt::format("only {} samples in the elastic window; sample more densely", stress.size()));
    return r;
  }
  r.windowLo = *std::min_element(strain.begin(), strain.end());
  r.windowHi = *std::max_element(strain.begin(), strain.end());
  const LineFit e = fitLine(axial, stress);
  const LineFit eg = fitLine(strain, stress);
  const LineFit nu = fitLine(axial, lateral);
  r.modulus = e.slope;
  r.linearity = e.r2;
  r.gripModulus = eg.slope;
  r.poisson = -nu.slope;

  // 0.2 % offset yield on the stress-grip strain curve: the first crossing,
  // after the window, of sigma = Eg (eps - eps0 - offset), eps0 the fit's
  // strain at zero stress.
  if (eg.slope > 0) {
    const Real eps0 = -eg.intercept / eg.slope;
    auto excess = [&](const TensionSample& q) {
      return q.stress - eg.slope * (q.strain - eps0 - criteria.yieldOffset);
    };
    for (std::size_t k = last + 1; k < s.size(); ++k) {
      if (excess(s[k]) > 0) continue;
      const Real fa = excess(s[k - 1]), fb = excess(s[k]);
      const Real t = fa > fb ? fa / (fa - fb) : 1;
      r.hasYield = true;
      r.yieldStrain = s[k - 1].strain + t * (s[k].strain - s[k - 1].strain);
      r.yieldStress = s[k - 1].stress + t * (s[k].stress - s[k - 1].stress);
      break;
    }
  }
  r.plateauStrain = strainWhereBelow(s, peak, criteria.plateauFraction * r.peakStress);
  r.hasPlateauEnd = std::isfinite(r.plateauStrain);
  r.failureStrain = strainWhereBelow(s, peak, criteria.failureFraction * r.peakStress);
  r.failed = std::isfinite(r.failureStrain);
  return r;
}

TensionResult runTension(World& w, const TensionGeometry& g, const TensionOptions& opt) {
  TensionResult r;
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
      [&](World& ww) { return measureTension(ww, g); },
      [](const World& ww, std::uint32_t bits) { return describeStatus(ww, bits); });
  TensionResult analysed = analyseTension(pulled.samples, opt.window, opt.criteria);
  analysed.samples = std::move(pulled.samples);
  analysed.status = pulled.status;
  analysed.errors.insert(analysed.errors.begin(), pulled.errors.begin(), pulled.errors.end());
  analysed.particleCount = w.particles.size();
  analysed.steps = w.stepCount;
  analysed.timeStep = w.dt;
  analysed.gaugeLength = g.gaugeLength;
  analysed.width = g.width;
  analysed.wallSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return analysed;
}

TensionResult runTension(const ScenarioDef& def, const TensionOptions& options,
                         BuildResult& built) {
  built = buildWorld(def);
  TensionResult r;
  if (!built.errors.empty()) {
    r.errors = built.errors;
    return r;
  }
  TensionOptions opt = options;
  // Stress width: the specimen rectangle's height, else the particles' extent.
  if (opt.width <= 0 && def.specimen.region.shape == RegionDef::Shape::Rectangle)
    opt.width = def.specimen.region.max.y - def.specimen.region.min.y;
  const TensionGeometry g = tensionGeometry(built.world, built.loading, opt.width);
  if (!g.errors.empty()) {
    r.errors = g.errors;
    return r;
  }
  // Without a target strain the scenario's [stop] sets it.
  if (opt.targetStrain <= 0)
    opt.targetStrain = tension_detail::targetStrainFromStop(def, built.world, built.loading.driven,
                                                            g.gaugeLength, g.separationRate);
  if (def.stop.forceDropFraction > 0) opt.criteria.failureFraction = def.stop.forceDropFraction;
  TensionResult out = runTension(built.world, g, opt);
  out.porosity = built.packing.porosity;
  out.coordination = built.packing.meanCoordination;
  return out;
}

TensionResult runTension(const ScenarioDef& def, const TensionOptions& options) {
  BuildResult built;
  return runTension(def, options, built);
}

}  // namespace debond
