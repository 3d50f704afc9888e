// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The packing entry point: size distributions, parameter checks, the
// porosity search over the advancing front's density knob
// (advancing_front.h), the densification of the densest front packing
// (densify.h) with its clean-up, the floater removal, the choice among the
// packings made and the report.
#include "specimen/packing.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>

#include "specimen/advancing_front.h"
#include "specimen/densify.h"
#include "specimen/groups.h"

namespace debond {

SizeDistribution SizeDistribution::uniform(Real rMin, Real rMax) {
  return {{{rMin, 0}, {rMax, 1}}};
}

Real SizeDistribution::meanSquareRadius() const {
  Real sum = 0;
  for (std::size_t k = 1; k < table.size(); ++k) {
    const Real a = table[k - 1].radius;
    const Real b = table[k].radius;
    sum += (table[k].fraction - table[k - 1].fraction) * (a * a + a * b + b * b) / 3;
  }
  return sum;
}

Real SizeDistribution::cdf(Real r) const {
  if (table.empty() || r < table.front().radius) return 0;
  for (std::size_t k = 1; k < table.size(); ++k) {
    if (r < table[k].radius) {
      const Real t = (r - table[k - 1].radius) / (table[k].radius - table[k - 1].radius);
      return table[k - 1].fraction + t * (table[k].fraction - table[k - 1].fraction);
    }
  }
  return 1;
}

Real SizeDistribution::sample(Real u) const {
  if (table.size() == 1) return table.front().radius;
  for (std::size_t k = 1; k < table.size(); ++k) {
    if (u < table[k].fraction || k + 1 == table.size()) {
      const Real f0 = table[k - 1].fraction;
      const Real df = table[k].fraction - f0;
      const Real t = df > 0 ? std::clamp<Real>((u - f0) / df, 0, 1) : 0;
      return table[k - 1].radius + t * (table[k].radius - table[k - 1].radius);
    }
  }
  return table.back().radius;
}

std::vector<std::string> SizeDistribution::validate() const {
  std::vector<std::string> out;
  if (table.empty()) {
    out.push_back("size distribution: the table is empty");
    return out;
  }
  if (!(table.front().radius > 0)) out.push_back("size distribution: radii must be > 0");
  if (table.size() > 1 && (table.front().fraction != 0 || table.back().fraction != 1)) {
    out.push_back("size distribution: cumulative fractions must run from 0 to 1");
  }
  for (std::size_t k = 1; k < table.size(); ++k) {
    if (!(table[k].radius >= table[k - 1].radius) ||
        !(table[k].fraction >= table[k - 1].fraction)) {
      out.push_back("size distribution: radius and fraction must not decrease (row " +
                    std::to_string(k) + ")");
    }
  }
  return out;
}

std::vector<std::string> PackingParams::validate() const {
  std::vector<std::string> out = sizes.validate();
  if (!(porosity >= 0.05 && porosity <= 0.4)) {
    out.push_back("packing: porosity must be in [0.05, 0.4]");
  }
  if (!(porosityTolerance > 0)) out.push_back("packing: porosityTolerance must be > 0");
  if (!(contactTolerance >= 0)) out.push_back("packing: contactTolerance must be >= 0");
  if (density && !(*density >= -1 && *density <= 1)) {
    out.push_back("packing: density must be in [-1, 1]");
  }
  if (maxAttempts < 1) out.push_back("packing: maxAttempts must be >= 1");
  return out;
}

namespace {

// Mean coordination below which a densified packing is pressed (densify.h).
constexpr Real kPressCoordination = 3.6;
// The second growth with a quarter of the removal margin is tried where the
// first misses the tolerance by less than this (it gains about 0.002 at
// most; a narrow strip, 0.013 off, would gain nothing measurable).
constexpr Real kRetryReach = 0.004;

// Remove interior discs with fewer than 2 contacts and any disc without one,
// until none is left; returns how many were removed.
std::size_t removeFloaters(const Region& region, Real interiorDepth, Real tolerance,
                           std::vector<Vec2>& pos, std::vector<Real>& radius) {
  std::size_t removed = 0;
  for (int pass = 0; pass < 64; ++pass) {
    const auto contacts = findContacts(pos, radius, tolerance);
    const auto count = contactCounts(pos.size(), contacts);
    std::size_t kept = 0;
    for (std::size_t p = 0; p < pos.size(); ++p) {
      const bool interior = region.signedDistance(pos[p], interiorDepth) < -interiorDepth;
      if (count[p] == 0 || (interior && count[p] < 2)) continue;
      pos[kept] = pos[p];
      radius[kept] = radius[p];
      ++kept;
    }
    if (kept == pos.size()) break;
    removed += pos.size() - kept;
    pos.resize(kept);
    radius.resize(kept);
  }
  return removed;
}

}  // namespace

PackingReport measurePacking(const Region& region, const PackingParams& params,
                             const std::vector<Vec2>& pos, const std::vector<Real>& radius) {
  PackingReport rep;
  const Real rMin = params.sizes.minRadius();
  const Real depth = 2 * params.sizes.maxRadius();
  rep.particleCount = pos.size();
  rep.regionArea = region.area();
  rep.targetPorosity = params.porosity;
  rep.porosity = porosity(radius, rep.regionArea);
  rep.contactTolerance = params.contactTolerance > 0 ? params.contactTolerance : 1e-3 * rMin;
  const auto contacts = findContacts(pos, radius, rep.contactTolerance);
  const auto count = contactCounts(pos.size(), contacts);
  rep.contactCount = contacts.size();
  rep.meanCoordination = meanCoordination(pos.size(), contacts);
  std::vector<std::uint8_t> interior(pos.size(), 0);
  std::size_t interiorContacts = 0;
  rep.minInteriorContacts = std::numeric_limits<std::uint32_t>::max();
  for (std::size_t p = 0; p < pos.size(); ++p) {
    rep.maxCrossing = std::max(rep.maxCrossing, region.crossing(pos[p], radius[p]));
    if (region.signedDistance(pos[p], depth) >= -depth) continue;
    interior[p] = 1;
    ++rep.interiorCount;
    interiorContacts += count[p];
    rep.minInteriorContacts = std::min(rep.minInteriorContacts, count[p]);
  }
  if (rep.interiorCount == 0) rep.minInteriorContacts = 0;
  // The bulk is measured deeper than the interior, past the layering that the
  // boundary induces (about three layers), and with areas assigned by centre.
  const Real bulkDepth = 3 * depth;
  Real bulkSolidDeep = 0;
  for (std::size_t p = 0; p < pos.size(); ++p) {
    if (interior[p] && region.signedDistance(pos[p], bulkDepth) < -bulkDepth) {
      bulkSolidDeep += kPi * radius[p] * radius[p];
    }
  }
  rep.bulkArea = region.areaDeeperThan(bulkDepth);
  rep.bulkPorosity = rep.bulkArea > 0 ? 1 - bulkSolidDeep / rep.bulkArea : 0;
  rep.interiorCoordination =
      rep.interiorCount ? static_cast<Real>(interiorContacts) / rep.interiorCount : 0;
  for (const ContactPair& c : contacts) {
    if (c.gap < 0) {
      rep.maxOverlapRatio =
          std::max(rep.maxOverlapRatio, -c.gap / std::min(radius[c.i], radius[c.j]));
    }
  }
  rep.anisotropy = fabricTensor(pos, contacts, interior).anisotropy;
  if (!radius.empty()) {
    std::vector<Real> sorted = radius;
    std::sort(sorted.begin(), sorted.end());
    const auto n = static_cast<Real>(sorted.size());
    Real sum = 0;
    // Kolmogorov distance against a continuous distribution; for a single
    // radius (a step) it is whether every disc has that radius.
    const bool single = params.sizes.table.size() == 1;
    for (std::size_t k = 0; k < sorted.size(); ++k) {
      sum += sorted[k];
      if (single) {
        if (sorted[k] != params.sizes.minRadius()) rep.sizeDeviation = 1;
        continue;
      }
      const Real f = params.sizes.cdf(sorted[k]);
      rep.sizeDeviation =
          std::max({rep.sizeDeviation, std::abs(k / n - f), std::abs((k + 1) / n - f)});
    }
    rep.radiusMean = sum / n;
    rep.radiusMin = sorted.front();
    rep.radiusMax = sorted.back();
  }
  auto fmt = [](Real v) { return std::to_string(v); };
  if (std::abs(rep.porosity - params.porosity) > params.porosityTolerance) {
    rep.problems.push_back("porosity " + fmt(rep.porosity) + " is not within " +
                           fmt(params.porosityTolerance) + " of the target " +
                           fmt(params.porosity) + " (bulk porosity " + fmt(rep.bulkPorosity) + ")");
  }
  if (rep.meanCoordination < 3.5) {
    rep.problems.push_back("mean coordination number " + fmt(rep.meanCoordination) + " < 3.5");
  }
  if (rep.interiorCount > 0 && rep.minInteriorContacts < 2) {
    rep.problems.push_back("an interior particle has fewer than 2 contacts");
  }
  if (rep.maxOverlapRatio > 1e-6) {
    rep.problems.push_back("locked-in overlap " + fmt(rep.maxOverlapRatio) + " R");
  }
  if (rep.maxCrossing > 1e-9 * rMin) {
    rep.problems.push_back("a particle crosses the boundary by " + fmt(rep.maxCrossing) + " m");
  }
  return rep;
}

Packing packDiscs(const Region& region, const PackingParams& params) {
  const std::vector<std::string> problems = params.validate();
  if (!problems.empty()) throw std::invalid_argument(problems.front());
  const Vec2 centre = params.centre ? *params.centre : region.interiorPoint();
  const Real area = region.area();
  const Real tolerance =
      params.contactTolerance > 0 ? params.contactTolerance : 1e-3 * params.sizes.minRadius();
  struct Attempt {
    Real density = 0;
    Real porosity = 0;
    std::size_t removed = 0;
    bool densified = false;
    bool pressed = false;
    std::size_t inserted = 0, removedAtJamming = 0, steps = 0, holesFilled = 0, settled = 0;
    Packing packing;
  };
  std::vector<Attempt> attempts;
  attempts.reserve(static_cast<std::size_t>(params.maxAttempts) + 2);
  const Real interiorDepth = 2 * params.sizes.maxRadius();
  auto clean = [&](Attempt& a) {
    a.removed = removeFloaters(region, interiorDepth, tolerance, a.packing.pos, a.packing.radius);
    a.porosity = porosity(a.packing.radius, area);
  };
  auto pack = [&](Real density) -> const Attempt& {
    FrontPacking front = packFront(region, params, centre, density);
    Attempt a;
    a.density = density;
    a.packing.pos = std::move(front.pos);
    a.packing.radius = std::move(front.radius);
    clean(a);
    attempts.push_back(std::move(a));
    return attempts.back();
  };
  // Porosity falls as the knob rises (roughly linearly). Try the densest
  // first; a target it misses by more than the tolerance is reached by
  // densifying it (densify.h); a looser one is bracketed and refined by
  // regula falsi. Keep the attempt closest to the target among those that
  // meet the criteria.
  const Real target = params.porosity;
  const Real good = 0.25 * params.porosityTolerance;
  std::string densifyNote;
  if (params.density) {
    pack(*params.density);
  } else {
    const Real densest = pack(1).porosity;
    if (target < densest - params.porosityTolerance) {
      // Densify the densest front packing (with `margin`, the extra solid
      // removed where the growth jams, densify.h); false if it jammed for good.
      auto densifyFront = [&](Real margin) {
        const Packing& front = attempts.front().packing;
        DensePacking dense =
            densify(region, params, front.pos, front.radius, (1 - target) * area, margin);
        if (!dense.reached) {
          densifyNote = "the densification jammed before the nominal radii (after removing " +
                        std::to_string(dense.removed) + " discs); the front packing is kept";
          return false;
        }
        Attempt a;
        a.density = 1;
        a.densified = true;
        a.inserted = dense.added;
        a.removedAtJamming = dense.removed;
        a.steps = dense.iterations;
        a.packing.pos = std::move(dense.pos);
        a.packing.radius = std::move(dense.radius);
        // Rattlers come to rest against their cages, floaters go, the holes
        // left get a disc each, and those come to rest too.
        auto settle = [&] {
          return settleLooseDiscs(region, tolerance, interiorDepth, 0.5 * params.sizes.minRadius(),
                                  a.packing.pos, a.packing.radius);
        };
        auto finish = [&] {
          a.settled += settle();
          const std::size_t floaters =
              removeFloaters(region, interiorDepth, tolerance, a.packing.pos, a.packing.radius);
          a.holesFilled += fillHoles(region, params, a.packing.pos, a.packing.radius);
          a.settled += settle();
          clean(a);
          a.removed += floaters;
        };
        finish();
        // Large packings keep gaps below jamming far from the boundary,
        // where the growth's load cannot gather them (mean coordination
        // 3.2 at 100 000 discs): below a mean coordination of
        // kPressCoordination the packing is pressed together (an affine
        // contraction, densify.h) and finished again. Packings that meet it
        // are left as they are.
        auto coordination = [&] {
          return meanCoordination(a.packing.pos.size(),
                                  findContacts(a.packing.pos, a.packing.radius, tolerance));
        };
        const Real unpressed = a.removedAtJamming == 0 ? coordination() : kPressCoordination;
        if (unpressed < kPressCoordination) {
          // Not where the growth jammed (jammed, it has no gaps to close),
          // and kept only if it helps.
          Attempt copy = a;
          if (press(region, params, a.packing.pos, a.packing.radius, a.steps)) {
            a.pressed = true;
            finish();
          }
          if (!a.pressed || coordination() <= unpressed) {
            copy.steps = a.steps;
            a = std::move(copy);
          }
        }
        attempts.push_back(std::move(a));
        return true;
      };
      // Where the growth jammed and the result misses the target by little,
      // the removal may have taken too much: once more with a quarter of the
      // margin, kept only if that meets the target (else the first stands).
      auto misses = [&] {
        return std::abs(attempts.back().porosity - target) > params.porosityTolerance;
      };
      if (densifyFront(kRemovalMargin) && misses() && attempts.back().removedAtJamming > 0 &&
          std::abs(attempts.back().porosity - target) < params.porosityTolerance + kRetryReach) {
        const std::string note = densifyNote;
        if (!densifyFront(0.25 * kRemovalMargin))
          densifyNote = note;
        else if (misses())
          attempts.pop_back();
      }
    } else if (target > densest + good && params.maxAttempts > 1) {
      const Attempt& plain = pack(0);
      Real dA = plain.density, pA = plain.porosity;
      Real dB = 1, pB = densest;
      if (target > pA + good && params.maxAttempts > 2) {
        const Attempt& loose = pack(-1);
        dB = dA, pB = pA;
        dA = loose.density, pA = loose.porosity;
      }
      while (static_cast<int>(attempts.size()) < params.maxAttempts && pA > target + good &&
             pB < target - good && pA > pB) {
        const Real d = dA + (target - pA) * (dB - dA) / (pB - pA);
        const Attempt& a = pack(d);
        if (std::abs(a.porosity - target) <= good) break;
        (a.porosity > target ? dA : dB) = d;
        (a.porosity > target ? pA : pB) = a.porosity;
      }
    }
  }
  for (Attempt& a : attempts) {
    a.packing.report = measurePacking(region, params, a.packing.pos, a.packing.radius);
  }
  const auto best =
      std::min_element(attempts.begin(), attempts.end(), [&](const Attempt& a, const Attempt& b) {
        if (a.packing.report.ok() != b.packing.report.ok()) return a.packing.report.ok();
        return std::abs(a.porosity - target) < std::abs(b.porosity - target);
      });
  Packing out = std::move(best->packing);
  out.report.floatersRemoved = best->removed;
  out.report.density = best->density;
  out.report.densified = best->densified;
  out.report.pressed = best->pressed;
  out.report.attempts = static_cast<int>(attempts.size());
  out.report.inserted = best->inserted;
  out.report.removedAtJamming = best->removedAtJamming;
  out.report.relaxationSteps = best->steps;
  out.report.holesFilled = best->holesFilled;
  out.report.settled = best->settled;
  for (const Attempt& a : attempts) {
    if (a.densified && &a != &*best) {
      densifyNote = "the densified packing (porosity " + std::to_string(a.porosity) +
                    ") is not kept: " +
                    (a.packing.report.problems.empty() ? std::string("the front is closer")
                                                       : a.packing.report.problems.front());
    }
  }
  out.report.densifyNote = densifyNote;
  if (!out.report.problems.empty() && best->density == 1 && out.report.porosity > target &&
      out.report.problems.front().starts_with("porosity")) {
    out.report.problems.front() += best->densified ? ": the densest this method packs here (jammed)"
                                                   : ": the densest this method packs here";
  }
  return out;
}

}  // namespace debond
