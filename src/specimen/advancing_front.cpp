// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The advancing front of packing.h: the candidate positions (tangent to two
// discs, to a disc and the boundary, or to three obstacles), the radius queue
// with its histogram check, and the front itself, a heap of discs ordered by
// distance from the centre. The RNG and the cell grid are in
// packing_support.h.
#include "specimen/advancing_front.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <utility>

#include "specimen/packing_support.h"

namespace debond {

namespace {

using packing_detail::DiscGrid;
using packing_detail::Rng;

// One complete packing at a fixed density knob d in [-1, 1]. Per placement,
// with rate max(d, 0), a three-contact pocket disc is tried first; with rate
// |d|, the queued radius whose position leaves the smallest (d > 0) or largest
// (d < 0) gap to a third obstacle is taken; otherwise the first queued radius
// that fits, in draw order.
class Packer {
 public:
  Packer(const Region& region, const PackingParams& params, Vec2 centre, Real density)
      : m_region(region),
        m_sizes(params.sizes),
        m_rMin(params.sizes.minRadius()),
        m_rMax(params.sizes.maxRadius()),
        m_centre(centre),
        m_pocketRate(std::max<Real>(density, 0)),
        m_choiceRate(std::abs(density)),
        m_tighter(density >= 0),
        m_grid(grownBox(region.bounds(), 2 * m_rMax), 2 * m_rMax),
        m_rng(params.seed),
        m_overlapSlack(1e-12 * m_rMin) {
    for (std::size_t k = 0; k < kQueueLength; ++k) m_queue.push_back(drawRadius());
  }

  void run() {
    for (int restart = 0; restart < kMaxFronts && startFront(); ++restart) advance();
  }

  std::vector<Vec2> pos;
  std::vector<Real> radius;

 private:
  struct Candidate {
    Vec2 p;
    Real key = kFar;  // lower is placed first: minus the distance from the centre (unit: m)
    Real fit = kFar;  // gap left to the nearest third disc or the boundary (unit: m)
    bool found = false;
  };
  using HeapEntry = std::pair<Real, std::int32_t>;
  static constexpr Real kFar = 1e300;
  static constexpr std::size_t kQueueLength = 8;
  static constexpr int kBins = 20;  // equal-probability radius bins of the histogram check
  static constexpr int kMaxFronts = 10000;

  static Box grownBox(Box b, Real m) { return {b.lo - Vec2{m, m}, b.hi + Vec2{m, m}}; }
  Real keyOf(Vec2 p) const { return -length(p - m_centre); }
  int binOf(Real r) const {
    return std::clamp(static_cast<int>(m_sizes.cdf(r) * kBins), 0, kBins - 1);
  }
  // A bin is full once it holds 2 % (plus two discs) more than its share.
  bool isOverfull(Real r) const {
    const Real share = static_cast<Real>(pos.size() + 1) / kBins;
    return m_binCount[static_cast<std::size_t>(binOf(r))] + 1 > 1.02 * share + 2;
  }
  Real drawRadius() {
    Real r = m_sizes.sample(m_rng.uniform());
    for (int t = 0; t < 16 && isOverfull(r); ++t) r = m_sizes.sample(m_rng.uniform());
    return r;
  }
  Real takeRadius(std::size_t k) {
    const Real r = m_queue[k];
    m_queue.erase(m_queue.begin() + static_cast<std::ptrdiff_t>(k));
    m_queue.push_back(drawRadius());
    return r;
  }

  bool isFree(Vec2 p, Real r, std::int32_t i, std::int32_t j, Real* fit) const;
  void consider(Candidate& best, Vec2 p, Real r, std::int32_t i, std::int32_t j) const;
  void aroundPair(Candidate& best, std::int32_t i, Real r) const;
  template <class F>
  void wallPoints(std::int32_t i, Real r, F&& f) const;
  Candidate around(std::int32_t i, Real r) const;
  Candidate pocket(std::int32_t i, Real* r3) const;
  bool placeBeside(std::int32_t i);
  void add(Vec2 p, Real r);
  bool startFront();
  void advance();

  const Region& m_region;
  const SizeDistribution& m_sizes;
  Real m_rMin;
  Real m_rMax;
  Vec2 m_centre;
  Real m_pocketRate;
  Real m_choiceRate;
  bool m_tighter;
  DiscGrid m_grid;
  Rng m_rng;
  Real m_overlapSlack;      // tolerated overlap from round-off (unit: m)
  Real m_pocketCredit = 0;  // accumulators that spread the rates evenly
  Real m_choiceCredit = 0;
  std::vector<Real> m_queue;  // radii drawn but not yet placed, in draw order (unit: m)
  std::vector<std::uint32_t> m_binCount = std::vector<std::uint32_t>(kBins, 0);
  std::vector<Vec2> m_samples;  // points where a front could still start
  bool m_sampled = false;
  std::priority_queue<HeapEntry, std::vector<HeapEntry>, std::greater<>> m_front;
};

// Free = inside the region and overlapping no disc other than i and j. The fit
// is the smallest gap to any other disc or to the boundary, capped at r_max.
bool Packer::isFree(Vec2 p, Real r, std::int32_t i, std::int32_t j, Real* fit) const {
  const Real s = m_region.signedDistance(p, r + m_rMax);
  if (s > -r) return false;
  Real gap = std::min(-s - r, m_rMax);
  bool free = true;
  m_grid.forEachNear(p, r + 2 * m_rMax, [&](std::int32_t k) {
    if (k == i || k == j) return true;
    const Real reach = r + radius[k];
    const Real d2 = lengthSq(pos[k] - p);
    if (d2 < (reach - m_overlapSlack) * (reach - m_overlapSlack)) {
      free = false;
    } else if (d2 < (reach + gap) * (reach + gap)) {
      gap = std::max<Real>(std::sqrt(d2) - reach, 0);
    }
    return free;
  });
  if (fit) *fit = gap;
  return free;
}

void Packer::consider(Candidate& best, Vec2 p, Real r, std::int32_t i, std::int32_t j) const {
  const Real key = keyOf(p);
  Real fit = 0;
  if (key < best.key && isFree(p, r, i, j, &fit)) best = {p, key, fit, true};
}

// Positions of a disc of radius r tangent to disc i and to a neighbour j: the
// intersections of the circles of radii r_i + r and r_j + r about them.
void Packer::aroundPair(Candidate& best, std::int32_t i, Real r) const {
  const Vec2 pi = pos[i];
  const Real di = radius[i] + r;
  m_grid.forEachNear(pi, di + r + m_rMax, [&](std::int32_t j) {
    if (j == i) return true;
    const Real dj = radius[j] + r;
    const Vec2 e = pos[j] - pi;
    const Real d2 = lengthSq(e);
    if (d2 >= (di + dj) * (di + dj)) return true;
    const Real d = std::sqrt(d2);
    const Real a = (di * di - dj * dj + d2) / (2 * d);
    const Real h = std::sqrt(std::max<Real>(di * di - a * a, 0));
    const Vec2 u = (1 / d) * e;
    const Vec2 mid = pi + a * u;
    consider(best, mid + h * perp(u), r, i, j);
    consider(best, mid - h * perp(u), r, i, j);
    return true;
  });
}

// Positions of a disc of radius r tangent to disc i and to the boundary: the
// points of the circle of radius r_i + r about disc i where the signed distance
// is -r, bracketed on 32 samples and refined by bisection (kept inside).
template <class F>
void Packer::wallPoints(std::int32_t i, Real r, F&& f) const {
  const Real d = radius[i] + r;
  if (m_region.signedDistance(pos[i], d + r) <= -(d + r)) return;
  constexpr int kSamples = 32;
  auto g = [&](Real theta) {
    return m_region.signedDistance(pos[i] + d * Vec2{std::cos(theta), std::sin(theta)}, 2 * r) + r;
  };
  packing_detail::forEachSignChangeOnCircle(g, kSamples, 30, [&](Real theta) {
    f(pos[i] + d * Vec2{std::cos(theta), std::sin(theta)});
  });
}

Packer::Candidate Packer::around(std::int32_t i, Real r) const {
  Candidate best;
  aroundPair(best, i, r);
  wallPoints(i, r, [&](Vec2 p) { consider(best, p, r, i, -1); });
  return best;
}

// Three-contact positions beside i: for each neighbour j and side, the
// largest radius in [r_min, r_max] whose disc tangent to i and j is still free
// touches a third obstacle (a disc or the boundary); bisection on the radius.
// Pockets too wide (free at r_max) or too narrow (blocked at r_min) are skipped.
Packer::Candidate Packer::pocket(std::int32_t i, Real* r3) const {
  Candidate best;
  const Vec2 pi = pos[i];
  m_grid.forEachNear(pi, radius[i] + 3 * m_rMax, [&](std::int32_t j) {
    if (j == i) return true;
    const Vec2 e = pos[j] - pi;
    const Real d2 = lengthSq(e);
    const Real d = std::sqrt(d2);
    if (d >= radius[i] + radius[j] + 2 * m_rMax) return true;
    const Vec2 u = (1 / d) * e;
    for (int side = -1; side <= 1; side += 2) {
      auto at = [&](Real r) {
        const Real di = radius[i] + r;
        const Real dj = radius[j] + r;
        const Real a = (di * di - dj * dj + d2) / (2 * d);
        const Real h = std::sqrt(std::max<Real>(di * di - a * a, 0));
        return pi + a * u + (side * h) * perp(u);
      };
      Real lo = std::max(m_rMin, 0.5 * (d - radius[i] - radius[j]) * (1 + 1e-12));
      Real hi = m_rMax;
      if (lo >= hi || !isFree(at(lo), lo, i, j, nullptr) || isFree(at(hi), hi, i, j, nullptr)) {
        continue;
      }
      for (int it = 0; it < 28; ++it) {
        const Real mid = 0.5 * (lo + hi);
        (isFree(at(mid), mid, i, j, nullptr) ? lo : hi) = mid;
      }
      const Real key = keyOf(at(lo));
      if (key < best.key && !isOverfull(lo)) {
        best = {at(lo), key, 0, true};
        *r3 = lo;
      }
    }
    return true;
  });
  return best;
}

// One disc beside front disc i, if any fits; see the class comment.
bool Packer::placeBeside(std::int32_t i) {
  m_pocketCredit = std::min<Real>(m_pocketCredit + m_pocketRate, 1);
  if (m_pocketCredit >= 1) {
    Real r3 = 0;
    const Candidate c = pocket(i, &r3);
    if (c.found) {
      m_pocketCredit -= 1;
      add(c.p, r3);
      return true;
    }
  }
  m_choiceCredit += m_choiceRate;
  const bool choose = m_choiceCredit >= 1;
  if (choose) m_choiceCredit -= 1;
  Candidate chosen;
  std::size_t chosenK = 0;
  for (std::size_t k = 0; k < m_queue.size(); ++k) {
    const Candidate c = around(i, m_queue[k]);
    if (!c.found) continue;
    if (!chosen.found || (m_tighter ? c.fit < chosen.fit : c.fit > chosen.fit)) {
      chosen = c;
      chosenK = k;
    }
    if (!choose) break;
  }
  if (!chosen.found) return false;
  add(chosen.p, takeRadius(chosenK));
  return true;
}

void Packer::add(Vec2 p, Real r) {
  const auto index = static_cast<std::int32_t>(pos.size());
  pos.push_back(p);
  radius.push_back(r);
  ++m_binCount[static_cast<std::size_t>(binOf(r))];
  m_grid.insert(index, p);
  m_front.push({keyOf(p), index});
}

// A front starts at the free sample point farthest from the centre, pushed
// outwards until the disc touches the boundary or a disc, with a second disc
// beside it. Samples (spacing r_min) that no longer fit a smallest disc are
// dropped for good: discs are only ever added.
bool Packer::startFront() {
  if (!m_sampled) {
    m_sampled = true;
    const Box box = m_region.bounds();
    for (Real y = box.lo.y + 0.5 * m_rMin; y < box.hi.y; y += m_rMin) {
      for (Real x = box.lo.x + 0.5 * m_rMin; x < box.hi.x; x += m_rMin) {
        if (m_region.contains({x, y}, m_rMin)) m_samples.push_back({x, y});
      }
    }
  }
  std::erase_if(m_samples, [&](Vec2 q) { return !isFree(q, m_rMin, -1, -1, nullptr); });
  const auto smallest =
      static_cast<std::size_t>(std::min_element(m_queue.begin(), m_queue.end()) - m_queue.begin());
  const Real r0 = m_queue[smallest];
  Vec2 best;
  Real bestKey = kFar;
  for (Vec2 q : m_samples) {
    if (keyOf(q) < bestKey && isFree(q, r0, -1, -1, nullptr)) {
      bestKey = keyOf(q);
      best = q;
    }
  }
  if (bestKey == kFar) return false;
  const Real away = length(best - m_centre);
  const Vec2 u = away > 0 ? (1 / away) * (best - m_centre) : Vec2{1, 0};
  Real lo = 0;
  Real hi = 4 * m_rMax;
  if (isFree(best + hi * u, r0, -1, -1, nullptr)) {
    lo = hi;
  } else {
    for (int it = 0; it < 40; ++it) {
      const Real mid = 0.5 * (lo + hi);
      (isFree(best + mid * u, r0, -1, -1, nullptr) ? lo : hi) = mid;
    }
  }
  add(best + lo * u, takeRadius(smallest));
  const auto first = static_cast<std::int32_t>(pos.size()) - 1;
  for (std::size_t k = 0; k < m_queue.size(); ++k) {
    const Candidate c = around(first, m_queue[k]);
    if (c.found) {
      add(c.p, takeRadius(k));
      return true;
    }
    for (int a = 0; a < 16; ++a) {  // nothing to be tangent to but the first disc
      const Real theta = a * kPi / 8;
      const Vec2 p =
          pos[first] + (radius[first] + m_queue[k]) * Vec2{std::cos(theta), std::sin(theta)};
      if (isFree(p, m_queue[k], first, -1, nullptr)) {
        add(p, takeRadius(k));
        return true;
      }
    }
  }
  return true;
}

// Place discs beside the front until no front disc has room for a smallest one.
void Packer::advance() {
  std::vector<HeapEntry> skipped;
  int idleRounds = 0;
  while (!m_front.empty()) {
    skipped.clear();
    bool placed = false;
    while (!m_front.empty()) {
      const HeapEntry top = m_front.top();
      if (placeBeside(top.second)) {
        placed = true;
        break;
      }
      m_front.pop();
      // Nothing queued fits: i stays on the front only if a smallest disc would.
      if (around(top.second, m_rMin).found) skipped.push_back(top);
    }
    for (const HeapEntry& e : skipped) m_front.push(e);
    if (placed) {
      idleRounds = 0;
    } else if (!m_front.empty()) {
      // No queued radius fits anywhere on the front: redraw the largest. Room
      // that only an (almost) exactly smallest disc fits is given up on.
      const auto largest = std::max_element(m_queue.begin(), m_queue.end()) - m_queue.begin();
      takeRadius(static_cast<std::size_t>(largest));
      if (++idleRounds > 64) m_front = {};
    }
  }
}

}  // namespace

FrontPacking packFront(const Region& region, const PackingParams& params, Vec2 centre,
                       Real density) {
  Packer packer(region, params, centre, density);
  packer.run();
  return {std::move(packer.pos), std::move(packer.radius)};
}

}  // namespace debond
