// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The DCB stepping loop and its comparison with beam theory. The loop stops
// on the opening, which the prescribed velocities make exactly linear in
// time, so the number of steps is known once dt is; dt may still change when
// the neighbour lists are rebuilt, so the sampling interval is fixed from the
// first estimate and the stop is tested every step.
#include "dcb/dcb_run.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace debond {

namespace {

/// A sample; `mean` are the forces averaged since the previous sample.
DcbSample sample(World& w, const DcbGeometry& g, const DcbForces& mean) {
  updateStrainEnergy(w);
  DcbSample s;
  const EnergyLedger& e = w.energy;
  s.time = w.time;
  s.step = w.stepCount;
  s.opening = dcbOpening(w, g);
  s.force = mean.mean();
  s.forceUpper = mean.upper;
  s.forceLower = mean.lower;
  s.forceNow = dcbForces(w, g).mean();
  s.crackTip = dcbCrackTip(w, g);
  s.crackLength = s.crackTip - g.loadLine;
  s.kinetic = e.kinetic;
  s.strain = e.strain;
  s.input = e.input();
  s.damping = e.damping;
  s.friction = e.friction;
  s.softening = e.softening;
  s.imbalance = e.imbalance();
  s.interface = dcbInterfaceCounts(w, g);
  return s;
}

}  // namespace

DcbResult runDcb(World& w, const Loading& load, const DcbOptions& options) {
  DcbResult out;
  const auto clock0 = std::chrono::steady_clock::now();
  out.geometry = dcbGeometry(w, load);
  out.errors = out.geometry.errors;
  if (!(options.targetOpening > 0)) out.errors.push_back("the target opening must be > 0");
  if (!out.ok()) return out;
  const DcbGeometry& g = out.geometry;
  out.particleCount = w.particles.size();

  const double steps = double(options.targetOpening / (g.openingRate * w.dt));
  const auto every = std::max<std::int64_t>(1, std::int64_t(steps / std::max(options.samples, 10)));
  std::vector<Real> profileAt = options.profileOpenings;
  std::sort(profileAt.begin(), profileAt.end());
  std::size_t nextProfile = 0;
  auto takeProfile = [&](Real opening) {
    DcbProfile p;
    p.opening = opening;
    p.crackTip = dcbCrackTip(w, g);
    p.force = dcbForces(w, g).mean();
    p.bonds = dcbInterface(w, g);
    out.profiles.push_back(std::move(p));
  };
  out.samples.push_back(sample(w, g, dcbForces(w, g)));
  while (nextProfile < profileAt.size() && profileAt[nextProfile] <= 0)
    takeProfile(0), ++nextProfile;

  // The prescribed velocities, scaled during the smooth start.
  ParticleStore& P = w.particles;
  std::vector<std::pair<std::uint32_t, Real>> driven;
  for (auto* arm : {&g.upperEnd, &g.lowerEnd})
    for (std::uint32_t tag : *arm) driven.push_back({tag, P.fixedVel[P.indexOf(tag)].y});
  const Real t0 = w.time;
  auto setSpeed = [&](Real factor) {
    for (const auto& [tag, vy] : driven) P.fixedVel[P.indexOf(tag)].y = factor * vy;
  };
  if (options.rampTime > 0) {
    setSpeed(0);
    for (const auto& [tag, vy] : driven) P.vel[P.indexOf(tag)].y = 0;
    resetEnergy(w);  // the ledger started with the ends already moving
  }

  Real opening = 0;
  DcbForces impulse;  // (unit: N s) since the last sample
  Real elapsed = 0;   // (unit: s)
  while (opening < options.targetOpening) {
    const Real t = w.time + w.dt - t0;  // the velocity reached at the end of this step
    if (options.rampTime > 0)
      setSpeed(t < options.rampTime ? 0.5 * (1 - std::cos(kPi * t / options.rampTime)) : 1);
    const std::uint32_t status = step(w);
    if (status & kStepFailure) {
      out.status = describeStatus(w, status);
      out.errors.push_back(out.status);
      break;
    }
    opening = dcbOpening(w, g);
    const DcbForces f = dcbForces(w, g);
    impulse.upper += f.upper * w.dt;
    impulse.lower += f.lower * w.dt;
    elapsed += w.dt;
    while (nextProfile < profileAt.size() && opening >= profileAt[nextProfile]) {
      takeProfile(opening);
      ++nextProfile;
    }
    if (w.stepCount % every == 0 || opening >= options.targetOpening) {
      out.samples.push_back(sample(w, g, {impulse.upper / elapsed, impulse.lower / elapsed}));
      impulse = {};
      elapsed = 0;
      const DcbSample& last = out.samples.back();
      if (opening >= options.peakFrom && last.force > out.peakForce) {
        out.peakForce = last.force;
        out.peakOpening = last.opening;
      }
      if (options.onSample)
        options.onSample(out.samples.back(), double(opening / options.targetOpening));
    }
  }
  out.steps = w.stepCount;
  out.timeStep = w.dt;
  out.wallSeconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - clock0).count();
  return out;
}

DcbComparison compareWithBeamTheory(const DcbResult& run, const DcbBeamTheory& theory,
                                    Real quasiStaticFrom, Real propagationStart,
                                    Real propagationBin) {
  DcbComparison c;
  const DcbGeometry& g = run.geometry;
  const auto& S = run.samples;
  c.initialCrack = g.initialTip - g.loadLine;
  const Real a0 = c.initialCrack;
  c.complianceSimple = theory.compliance(a0);
  c.complianceCorrected = theory.correctedCompliance(a0);
  c.peakForce = run.peakForce;
  c.peakOpening = run.peakOpening;
  c.peakSimple = theory.criticalForce(a0);
  c.peakCorrected = theory.correctedCriticalForce(a0);
  c.quasiStaticFrom = quasiStaticFrom;
  c.propagationStart = propagationStart;
  c.propagationBin = propagationBin;
  if (S.empty()) return c;

  // Elastic branch: the samples in the middle of [0, opening at the first
  // interface yield], fitted by P = k delta + c0 (the intercept takes up what
  // is left of the start-up transient).
  Real firstYield = S.back().opening;
  for (const auto& s : S)
    if (s.interface[1] + s.interface[2] > 0) {
      firstYield = s.opening;
      break;
    }
  Real n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const auto& s : S) {
    if (s.opening < 0.3 * firstYield || s.opening > 0.9 * firstYield) continue;
    n += 1;
    sx += s.opening;
    sy += s.force;
    sxx += s.opening * s.opening;
    sxy += s.opening * s.force;
  }
  c.elasticSamples = int(n);
  if (n > 2) {
    const Real k = (n * sxy - sx * sy) / (n * sxx - sx * sx);
    c.compliance = 1 / k;
    c.fitIntercept = (sy - k * sx) / n;
  }

  // Propagation branch, from the first sample with the crack grown enough.
  Real sumDem = 0, sumTheory = 0, binDem = 0, binTheory = 0, binStart = 0;
  bool on = false;
  auto closeBin = [&] {
    if (binTheory > 0) {
      c.propagationMaxError = std::max(c.propagationMaxError, std::abs(binDem / binTheory - 1));
      ++c.propagationBins;
    }
    binDem = binTheory = 0;
  };
  for (const auto& s : S) {
    on = on || (s.crackLength >= a0 + propagationStart && s.opening > 0);
    if (!on) continue;
    if (c.propagationSamples == 0) c.propagationFrom = binStart = s.opening;
    if (s.opening >= binStart + propagationBin) {
      closeBin();
      binStart = s.opening;
    }
    const Real theoryForce = theory.propagationForce(s.opening);
    sumDem += s.force;
    sumTheory += theoryForce;
    binDem += s.force;
    binTheory += theoryForce;
    c.propagationRawMaxError =
        std::max(c.propagationRawMaxError, std::abs(s.force / theoryForce - 1));
    ++c.propagationSamples;
  }
  closeBin();
  if (sumTheory > 0) c.propagationMeanError = sumDem / sumTheory - 1;
  const DcbSample& last = S.back();
  c.finalCrackLength = last.crackLength;
  c.finalCrackLengthTheory =
      last.opening > theory.criticalOpening(a0) ? theory.propagationCrackLength(last.opening) : a0;
  const Real grown = last.crackLength - a0;
  c.dissipatedPerArea = grown > 0 ? last.softening / (grown * theory.width) : 0;
  for (const auto& s : S) {
    if (!(s.opening >= quasiStaticFrom && s.strain > 0)) continue;
    c.maxKineticOverStrain = std::max(c.maxKineticOverStrain, s.kinetic / s.strain);
    if (s.kinetic <= 0.01 * s.strain && s.force > c.quasiStaticPeakForce) {
      c.quasiStaticPeakForce = s.force;
      c.quasiStaticPeakOpening = s.opening;
    }
  }
  c.endImbalanceOverInput = last.input > 0 ? std::abs(last.imbalance) / last.input : 0;
  return c;
}

}  // namespace debond
