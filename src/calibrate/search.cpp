// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The calibration search of search.h: two one-dimensional root searches
// (nu over ln kratio, then for softening bonds q over ln rho), each paired
// with a proportional update that the scalings of search.h make exact.
// Every step is taken from measured points only; nothing is extrapolated
// into the report.
#include "calibrate/search.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "calibrate/tension3.h"

namespace debond {

namespace {

constexpr Real kNaN = std::numeric_limits<Real>::quiet_NaN();

/// A measured point of a monotonic function y(x).
struct Point {
  Real x = 0, y = 0;
};

/// Next x for y(x) = target, y increasing in x, within [lo, hi] and at most
/// `maxStep` from the nearest point: regula falsi between the closest
/// points that straddle the target, else a secant through the two points
/// nearest the target (a slope of the wrong sign, from noise, or none, is replaced
/// by `slopeGuess`), else a step with `slopeGuess` from the only point.
Real nextX(std::vector<Point> pts, Real target, Real slopeGuess, Real lo, Real hi, Real maxStep) {
  std::sort(pts.begin(), pts.end(), [](Point a, Point b) { return a.x < b.x; });
  const Point* below = nullptr;
  const Point* above = nullptr;
  for (const Point& p : pts) {
    if (p.y <= target && (!below || p.x > below->x)) below = &p;
    if (p.y > target && (!above || p.x < above->x)) above = &p;
  }
  Real x;
  if (below && above && below->x < above->x) {
    x = below->x + (target - below->y) * (above->x - below->x) / (above->y - below->y);
    return std::clamp(x, lo, hi);
  }
  // Nearest the target first; of equally near points (a flat y, as nu of a
  // simple cubic lattice), the one farthest along the way to the target, so
  // that the search keeps moving towards the end of the range.
  std::vector<Point> near = pts;
  std::sort(near.begin(), near.end(), [target](Point a, Point b) {
    const Real da = std::abs(a.y - target), db = std::abs(b.y - target);
    if (da != db) return da < db;
    return a.y < target ? a.x > b.x : a.x < b.x;
  });
  const Point& p0 = near[0];
  Real slope = slopeGuess;
  if (near.size() >= 2 && std::abs(near[1].x - p0.x) > 1e-12) {
    const Real s = (near[1].y - p0.y) / (near[1].x - p0.x);
    if (s > 0) slope = s;
  }
  const Real step = std::clamp((target - p0.y) / slope, -maxStep, maxStep);
  return std::clamp(p0.x + step, lo, hi);
}

/// y at x by linear interpolation between the two nearest points in x
/// (extrapolated from the two nearest beyond the ends; constant with one).
Real interpolate(std::vector<Point> pts, Real x) {
  if (pts.size() == 1) return pts[0].y;
  std::sort(pts.begin(), pts.end(),
            [x](Point a, Point b) { return std::abs(a.x - x) < std::abs(b.x - x); });
  const Point a = pts[0];
  for (std::size_t k = 1; k < pts.size(); ++k) {
    const Point b = pts[k];
    if (std::abs(b.x - a.x) < 1e-12) continue;
    return a.y + (x - a.x) * (b.y - a.y) / (b.x - a.x);
  }
  return a.y;
}

TargetCheck check(std::string name, Real target, Real achieved, Real tolerance, bool relative) {
  TargetCheck c;
  c.name = std::move(name);
  c.target = target;
  c.achieved = achieved;
  c.relative = relative;
  c.tolerance = tolerance;
  c.error = relative ? (achieved - target) / target : achieved - target;
  c.met = std::isfinite(achieved) && std::abs(c.error) <= tolerance;
  if (!std::isfinite(achieved)) c.note = "not reached by the test";
  return c;
}

/// Squared tolerance-normalised error of the reachable targets (ranking).
Real score(const std::vector<TargetCheck>& checks) {
  Real s = 0;
  for (const auto& c : checks) {
    if (!c.reachable) continue;
    const Real e = std::isfinite(c.error) ? c.error / c.tolerance : 1e6;
    s += e * e;
  }
  return s;
}

std::vector<TargetCheck> checksOf(const CalibrationTargets& t, const TensionResult& r,
                                  bool strength) {
  std::vector<TargetCheck> c;
  c.push_back(check("modulus", t.modulus, r.modulus, t.modulusTolerance, true));
  c.push_back(check("poisson", t.poisson, r.poisson, t.poissonTolerance, false));
  if (strength) {
    c.push_back(check("yield_stress", t.yieldStress, r.hasYield ? r.yieldStress : kNaN,
                      t.yieldTolerance, true));
    c.push_back(check("plateau_strain", t.plateauStrain, r.hasPlateauEnd ? r.plateauStrain : kNaN,
                      t.plateauTolerance, true));
  }
  return c;
}

/// True when two parameter sets would run the same test.
bool sameParams(const MicroParams& a, const MicroParams& b) {
  auto same = [](Real x, Real y) {
    return std::abs(x - y) <= 1e-12 * std::max(std::abs(x), std::abs(y));
  };
  return same(a.bondModulus, b.bondModulus) && same(a.stiffnessRatio, b.stiffnessRatio) &&
         same(a.tensile, b.tensile) && same(a.shear, b.shear) &&
         same(a.maxPlasticDisp, b.maxPlasticDisp);
}

}  // namespace

CalibrationOutcome calibrate(const CalibrationTargets& t,
                             const std::function<void(const CalibrationTest&)>& onTest) {
  CalibrationOutcome out;
  const auto t0 = std::chrono::steady_clock::now();
  const bool soft = t.softening();
  MicroParams p = t.start;
  int used = 0;
  // Each phase's best test (by score) and its checks.
  struct Best {
    int test = -1;
    Real score = std::numeric_limits<Real>::infinity();
    std::vector<TargetCheck> checks;
    TensionResult result;
  } best;

  // One virtual test, recorded (without its samples) and reported.
  auto runTest = [&](const char* phase, bool toFailure) {
    // The sphere world's test reduces to the same result (nu the mean of y and z).
    TensionResult r =
        t.specimen.dimension == 3
            ? TensionResult(runTension3(tensionScenario(t, p), tensionOptions(t, toFailure)))
            : runTension(tensionScenario(t, p), tensionOptions(t, toFailure));
    ++used;
    CalibrationTest test{used, phase, p, r};
    test.result.samples.clear();
    out.tests.push_back(std::move(test));
    if (onTest) onTest(out.tests.back());
    if (!r.ok() || !std::isfinite(r.modulus) || !(r.modulus > 0))
      out.errors.push_back(fmt::format("test {} ({}): {}", used, phase,
                                       r.ok() ? "no positive modulus measured" : r.errors.front()));
    return r;
  };
  auto keepIfBest = [&](const std::vector<TargetCheck>& c, const TensionResult& r) {
    const Real s = score(c);
    if (s < best.score) {
      best = {used, s, c, r};
      out.params = p;
    }
  };

  // Phase 1: E and nu from elastic tests.
  const int phase1Budget = soft ? std::max(2, t.maxTests / 2) : t.maxTests;
  const Real lnLo = std::log(t.stiffnessRatioMin), lnHi = std::log(t.stiffnessRatioMax);
  std::vector<Point> nuPts, ePts;  // (ln kratio, nu), (ln kratio, ln(E/Eb))
  bool nuReachable = true;
  std::string nuNote;
  for (int k = 0; k < phase1Budget && used < t.maxTests; ++k) {
    TensionResult r = runTest("elastic", false);
    if (!out.errors.empty()) break;
    const Real x = std::log(p.stiffnessRatio);
    nuPts.push_back({x, r.poisson});
    ePts.push_back({x, std::log(r.modulus / p.bondModulus)});
    std::vector<TargetCheck> c = checksOf(t, r, false);
    // Out of reach: tested at an end of the kratio range and still short.
    const bool atHi = x >= lnHi - 1e-9, atLo = x <= lnLo + 1e-9;
    if ((atHi && r.poisson < t.poisson - t.poissonTolerance) ||
        (atLo && r.poisson > t.poisson + t.poissonTolerance)) {
      nuReachable = false;
      nuNote = fmt::format(
          "out of reach: nu = {:.4f} at kratio = {:g}, the {} end of the search range; {}",
          r.poisson, p.stiffnessRatio, atHi ? "upper" : "lower",
          t.specimen.dimension == 3
              ? "3D sphere packings with normal and shear springs bound nu (1/4 for an affine "
                "deformation, 0 for a simple cubic lattice)"
              : "2D disc packings bound nu (1/3 for a hexagonal lattice)");
    }
    c[1].reachable = nuReachable;
    if (!nuReachable) c[1].note = nuNote;
    const bool eMet = c[0].met, nuMet = c[1].met || !nuReachable;
    keepIfBest(c, r);
    if (eMet && nuMet) break;
    Real xNext = x;
    if (!nuMet) xNext = nextX(nuPts, t.poisson, 0.1, lnLo, lnHi, 1.5);
    p.stiffnessRatio = std::exp(xNext);
    p.bondModulus = t.modulus / std::exp(interpolate(ePts, xNext));
    if (sameParams(p, out.tests.back().params)) break;  // nothing left to change
  }
  p = out.params;  // continue from the best elastic parameters

  // Phase 2 (softening): yield stress and plateau end from tests to failure.
  if (soft && out.errors.empty() && best.test > 0) {
    best = {};
    const Real shearRatio = p.shear / p.tensile;
    std::vector<Point> qPts, yPts;  // (ln rho, ln q), (ln rho, ln(Y / sigma_c))
    while (used < t.maxTests) {
      TensionResult r = runTest("strength", true);
      if (!out.errors.empty()) break;
      std::vector<TargetCheck> c = checksOf(t, r, true);
      c[1].reachable = nuReachable;
      if (!nuReachable) c[1].note = nuNote;
      keepIfBest(c, r);
      bool allMet = true;
      for (const auto& q : c) allMet = allMet && (q.met || !q.reachable);
      if (allMet) break;

      // Where the curve stands: yield (or, if it broke first, the peak).
      const Real x = std::log(p.maxPlasticDisp / p.tensile);
      const Real yield = r.hasYield ? r.yieldStress : r.peakStress;
      const Real yieldStrain = r.hasYield ? r.yieldStrain : r.peakStrain;
      const Real plateau = r.hasPlateauEnd ? r.plateauStrain : t.maxStrain;
      const Real q = std::max((plateau - yieldStrain) / yieldStrain, Real(1e-3));
      qPts.push_back({x, std::log(q)});
      yPts.push_back({x, std::log(yield / p.tensile)});
      // The yield strain the target stress would have on this curve's
      // elastic line, and the plateau ratio the target asks for there.
      const Real yieldStrainTarget = yieldStrain + (t.yieldStress - yield) / r.gripModulus;
      const Real qTarget =
          std::max((t.plateauStrain - yieldStrainTarget) / yieldStrainTarget, Real(1e-3));
      const Real xNext = c[3].met ? x : nextX(qPts, std::log(qTarget), 1.0, x - 5, x + 5, 2.3);
      p.tensile = t.yieldStress / std::exp(interpolate(yPts, xNext));
      p.shear = shearRatio * p.tensile;
      p.maxPlasticDisp = std::exp(xNext) * p.tensile;
      // The elastic window of a test to failure spans larger strains than an
      // elastic test (contacts that close as the specimen narrows stiffen it a
      // little): keep E and nu on target with the phase-1 curves, shifted by
      // what this test measured at its kratio.
      const Real kNow = std::log(p.stiffnessRatio);
      Real kNext = kNow;
      if (!c[1].met && nuReachable) {
        const Real shift = r.poisson - interpolate(nuPts, kNow);
        kNext = nextX(nuPts, t.poisson - shift, 0.1, lnLo, lnHi, 1.5);
      }
      if (!c[0].met || kNext != kNow) {
        const Real shift = std::log(r.modulus / p.bondModulus) - interpolate(ePts, kNow);
        p.bondModulus = t.modulus / std::exp(interpolate(ePts, kNext) + shift);
        p.stiffnessRatio = std::exp(kNext);
      }
      if (sameParams(p, out.tests.back().params)) {
        out.errors.push_back(fmt::format(
            "test {}: the search cannot improve on these parameters (targets and tolerances "
            "may be inconsistent)",
            used));
        break;
      }
    }
  }
  out.checks = best.checks;
  out.final = std::move(best.result);
  out.finalTest = best.test;
  out.wallSeconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace debond
