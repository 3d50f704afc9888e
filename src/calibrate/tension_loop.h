// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The part of the virtual tension test that discs and spheres share: pulling
// the grips apart (with the optional half-cosine speed ramp), sampling, and
// the stops (target strain, maximum strain, failure); and the target strain
// a scenario's [stop] implies. tension.cpp and tension3.cpp measure and
// reduce; this header drives.
#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "calibrate/tension.h"
#include "scenario/scenario_def.h"

namespace debond::tension_detail {

/// What the pulling loop gives: the samples, why it stopped ("completed",
/// "failed", the maximum strain, or the step failure), and the errors.
template <class Sample>
struct PullRecord {
  std::vector<Sample> samples;
  std::string status = "completed";
  std::vector<std::string> errors;
};

/// The grips' part of a sample: the tension on each grip (the specimen pulls
/// the left grip towards +x and the right one towards -x) into `forceLeft`
/// and `forceRight`, and the change of the separation of the grips' mean x
/// since `start` (by tag), which it returns (unit: m).
template <class Store, class Vec, class Sample>
Real readGrips(const Store& P, const std::vector<std::uint32_t>& leftGrip,
               const std::vector<std::uint32_t>& rightGrip, const std::vector<Vec>& start,
               Sample& s) {
  Real xl = 0, xr = 0, x0l = 0, x0r = 0;
  for (std::uint32_t tag : leftGrip) {
    const std::uint32_t p = P.indexOf(tag);
    s.forceLeft += P.force[p].x;
    xl += P.pos[p].x;
    x0l += start[tag].x;
  }
  for (std::uint32_t tag : rightGrip) {
    const std::uint32_t p = P.indexOf(tag);
    s.forceRight -= P.force[p].x;
    xr += P.pos[p].x;
    x0r += start[tag].x;
  }
  const Real nl = Real(leftGrip.size()), nr = Real(rightGrip.size());
  return (xr - x0r) / nr - (xl - x0l) / nl;
}

/// Pull the grips (tags `grips`, their prescribed vx as set up) of `w` apart.
/// `measure(w)` gives a sample, `describe(w, bits)` puts a step failure in
/// words.
template <class W, class Measure, class Describe>
auto pullApart(W& w, const std::vector<std::uint32_t>& grips, Real gaugeLength, Real separationRate,
               const TensionOptions& opt, Measure measure, Describe describe) {
  using Sample = decltype(measure(w));
  PullRecord<Sample> out;
  const Real horizon = opt.targetStrain > 0 ? opt.targetStrain : opt.maxStrain;
  const Real duration = horizon * gaugeLength / separationRate;  // (unit: s)
  const auto every = std::max<std::int64_t>(
      1, std::int64_t(std::ceil(duration / w.dt / Real(std::max(opt.samples, 10)))));
  auto& P = w.particles;
  std::vector<Real> gripSpeed;
  for (std::uint32_t tag : grips) gripSpeed.push_back(P.fixedVel[P.indexOf(tag)].x);
  const Real rampTime = opt.rampStrain * gaugeLength / separationRate;  // (unit: s)
  auto setGripSpeed = [&](Real factor) {
    for (std::size_t k = 0; k < grips.size(); ++k) {
      const std::uint32_t p = P.indexOf(grips[k]);
      P.fixedVel[p].x = factor * gripSpeed[k];
      P.vel[p].x = P.fixedVel[p].x;
    }
  };
  const Real t0sim = w.time;
  std::vector<Sample>& rec = out.samples;
  if (rampTime > 0) setGripSpeed(0);
  rec.push_back(measure(w));
  Real peak = 0, peakStrain = 0;
  while (true) {
    std::uint32_t bits = 0;
    if (rampTime > 0 && w.time - t0sim < rampTime) {
      for (std::int64_t k = 0; k < every && !(bits & kStepFailure); ++k) {
        const Real t = std::min(Real(1), (w.time - t0sim + 0.5 * w.dt) / rampTime);
        setGripSpeed(0.5 * (1 - std::cos(kPi * t)));
        bits |= step(w);
      }
      if (w.time - t0sim >= rampTime) setGripSpeed(1);
    } else {
      bits = run(w, every);
    }
    if (bits & kStepFailure) {
      out.status = describe(w, bits);
      out.errors.push_back(out.status);
      break;
    }
    rec.push_back(measure(w));
    const Sample& s = rec.back();
    if (opt.onSample) opt.onSample(s);
    if (s.stress > peak) peak = s.stress, peakStrain = s.strain;
    if (opt.targetStrain > 0 && s.strain >= opt.targetStrain) break;
    if (s.strain >= opt.maxStrain) {
      out.status = fmt::format("stopped at the maximum strain {:.4g}", opt.maxStrain);
      break;
    }
    if (opt.stopAtFailure && peak > 0 && s.stress < opt.criteria.failureFraction * peak &&
        s.strain > peakStrain) {
      out.status = "failed";
      break;
    }
  }
  return out;
}

/// The grip strain a scenario's [stop] implies (0 when it names none): a
/// displacement is the mean travel of the driven particles, a time or a step
/// count is turned into the strain reached by then.
template <class W>
Real targetStrainFromStop(const ScenarioDef& def, const W& w,
                          const std::vector<std::uint32_t>& driven, Real gaugeLength,
                          Real separationRate) {
  Real speed = 0;
  for (std::uint32_t tag : driven)
    speed += std::abs(w.particles.fixedVel[w.particles.indexOf(tag)].x);
  speed = driven.empty() ? 0 : speed / Real(driven.size());
  Real time = 0;
  if (def.stop.displacement > 0 && speed > 0)
    time = def.stop.displacement / speed;
  else if (def.stop.time > 0)
    time = def.stop.time;
  else if (def.stop.steps > 0)
    time = Real(def.stop.steps) * w.dt;
  return time > 0 ? time * separationRate / gaugeLength : 0;
}

}  // namespace debond::tension_detail
