// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The advancing-front packer described in packing.h: a deterministic RNG
// (xoshiro256** seeded by splitmix64, so the stream is the same on every
// platform), a growable cell grid for the neighbour queries, the candidate
// positions (tangent to two discs, or to one disc and the boundary), the front
// as a heap of discs ordered by distance from the start point, and the final
// clean-up and report.
#include "specimen/packing.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <queue>
#include <stdexcept>
#include <utility>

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
    if (!(table[k].radius >= table[k - 1].radius) || !(table[k].fraction >= table[k - 1].fraction)) {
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
  return out;
}

namespace {

// xoshiro256** (Blackman and Vigna), seeded through splitmix64: the same
// stream on every platform, unlike the standard distributions.
class Rng {
 public:
  explicit Rng(std::uint64_t seed) {
    for (auto& s : m_state) {
      seed += 0x9e3779b97f4a7c15ull;
      std::uint64_t z = seed;
      z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
      z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
      s = z ^ (z >> 31);
    }
  }
  std::uint64_t next() {
    const std::uint64_t result = rotl(m_state[1] * 5, 7) * 9;
    const std::uint64_t t = m_state[1] << 17;
    m_state[2] ^= m_state[0];
    m_state[3] ^= m_state[1];
    m_state[1] ^= m_state[2];
    m_state[0] ^= m_state[3];
    m_state[2] ^= t;
    m_state[3] = rotl(m_state[3], 45);
    return result;
  }
  /// Uniform in [0, 1), 53 bits.
  Real uniform() { return static_cast<Real>(next() >> 11) * 0x1.0p-53; }

 private:
  static std::uint64_t rotl(std::uint64_t x, int k) { return (x << k) | (x >> (64 - k)); }
  std::uint64_t m_state[4] = {};
};

// Uniform grid over a fixed box with a linked list per cell; discs are only
// ever added. Cell size 2 r_max, so a disc's possible contacts lie in the
// 3 x 3 block around its cell.
class DiscGrid {
 public:
  DiscGrid(Box box, Real cell) : m_origin(box.lo), m_cell(cell) {
    m_nx = static_cast<std::int64_t>(box.width() / cell) + 1;
    m_ny = static_cast<std::int64_t>(box.height() / cell) + 1;
    m_head.assign(static_cast<std::size_t>(m_nx * m_ny), -1);
  }
  void insert(std::int32_t index, Vec2 p) {
    const std::size_t c = cellOf(p);
    if (static_cast<std::size_t>(index) >= m_next.size()) m_next.resize(index + 1, -1);
    m_next[index] = m_head[c];
    m_head[c] = index;
  }
  /// Calls f(index) for every disc in the cells overlapping the box p +- reach.
  template <class F>
  void forEachNear(Vec2 p, Real reach, F&& f) const {
    const std::int64_t x0 = clampX((p.x - reach - m_origin.x) / m_cell);
    const std::int64_t x1 = clampX((p.x + reach - m_origin.x) / m_cell);
    const std::int64_t y0 = clampY((p.y - reach - m_origin.y) / m_cell);
    const std::int64_t y1 = clampY((p.y + reach - m_origin.y) / m_cell);
    for (std::int64_t y = y0; y <= y1; ++y) {
      for (std::int64_t x = x0; x <= x1; ++x) {
        for (std::int32_t k = m_head[static_cast<std::size_t>(y * m_nx + x)]; k >= 0;
             k = m_next[static_cast<std::size_t>(k)]) {
          if (!f(k)) return;
        }
      }
    }
  }

 private:
  std::int64_t clampX(Real v) const {
    return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor(v)), 0, m_nx - 1);
  }
  std::int64_t clampY(Real v) const {
    return std::clamp<std::int64_t>(static_cast<std::int64_t>(std::floor(v)), 0, m_ny - 1);
  }
  std::size_t cellOf(Vec2 p) const {
    return static_cast<std::size_t>(clampY((p.y - m_origin.y) / m_cell) * m_nx +
                                    clampX((p.x - m_origin.x) / m_cell));
  }
  Vec2 m_origin;
  Real m_cell;
  std::int64_t m_nx = 0;
  std::int64_t m_ny = 0;
  std::vector<std::int32_t> m_head;
  std::vector<std::int32_t> m_next;
};

// Mutable state of one packing run.
class Packer {
 public:
  Packer(const Region& region, const PackingParams& params)
      : m_region(region),
        m_params(params),
        m_rMin(params.sizes.minRadius()),
        m_rMax(params.sizes.maxRadius()),
        m_start(params.start ? *params.start : region.interiorPoint()),
        m_grid(grownBox(region.bounds(), 2 * m_rMax), 2 * m_rMax),
        m_rng(params.seed) {
    m_overlapSlack = 1e-12 * m_rMin;
  }

  void run();
  std::vector<Vec2> pos;
  std::vector<Real> radius;

 private:
  struct Candidate {
    Vec2 p;
    Real key = 1e300;  // squared distance from the start point
    bool found = false;
  };

  static Box grownBox(Box b, Real m) { return {b.lo - Vec2{m, m}, b.hi + Vec2{m, m}}; }
  Real drawRadius() { return m_params.sizes.sample(m_rng.uniform()); }
  Real keyOf(Vec2 p) const { return lengthSq(p - m_start); }
  bool isFree(Vec2 p, Real r, std::int32_t i, std::int32_t j) const;
  void consider(Candidate& best, Vec2 p, Real r, std::int32_t i, std::int32_t j) const;
  void aroundPair(Candidate& best, std::int32_t i, Real r) const;
  void aroundWall(Candidate& best, std::int32_t i, Real r) const;
  Candidate around(std::int32_t i, Real r) const;
  void add(Vec2 p, Real r);
  bool placeFirstPair();

  const Region& m_region;
  const PackingParams& m_params;
  Real m_rMin;
  Real m_rMax;
  Vec2 m_start;
  DiscGrid m_grid;
  Rng m_rng;
  Real m_overlapSlack;
  using HeapEntry = std::pair<Real, std::int32_t>;
  std::priority_queue<HeapEntry, std::vector<HeapEntry>, std::greater<>> m_front;
};

bool Packer::isFree(Vec2 p, Real r, std::int32_t i, std::int32_t j) const {
  if (!m_region.contains(p, r)) return false;
  bool free = true;
  m_grid.forEachNear(p, r + m_rMax, [&](std::int32_t k) {
    if (k == i || k == j) return true;
    const Real reach = r + radius[k] - m_overlapSlack;
    if (lengthSq(pos[k] - p) < reach * reach) free = false;
    return free;
  });
  return free;
}

void Packer::consider(Candidate& best, Vec2 p, Real r, std::int32_t i, std::int32_t j) const {
  const Real key = keyOf(p);
  if (key >= best.key || !isFree(p, r, i, j)) return;
  best = {p, key, true};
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
    if (d2 >= (di + dj) * (di + dj) || d2 <= (di - dj) * (di - dj)) return true;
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
// is -r, bracketed by sampling and refined by bisection (kept on the inside).
void Packer::aroundWall(Candidate& best, std::int32_t i, Real r) const {
  const Real d = radius[i] + r;
  if (m_region.signedDistance(pos[i], d + r) > -(d + r)) {
    constexpr int kSamples = 32;
    auto f = [&](Real theta) {
      const Vec2 p = pos[i] + d * Vec2{std::cos(theta), std::sin(theta)};
      return m_region.signedDistance(p, 2 * r) + r;
    };
    const Real step = 2 * kPi / kSamples;
    Real t0 = 0;
    Real f0 = f(t0);
    for (int s = 1; s <= kSamples; ++s) {
      const Real t1 = s * step;
      const Real f1 = f(t1);
      if ((f0 <= 0) != (f1 <= 0)) {
        Real in = f0 <= 0 ? t0 : t1;
        Real out = f0 <= 0 ? t1 : t0;
        for (int it = 0; it < 30; ++it) {
          const Real mid = 0.5 * (in + out);
          (f(mid) <= 0 ? in : out) = mid;
        }
        consider(best, pos[i] + d * Vec2{std::cos(in), std::sin(in)}, r, i, -1);
      }
      t0 = t1;
      f0 = f1;
    }
  }
}

Packer::Candidate Packer::around(std::int32_t i, Real r) const {
  Candidate best;
  aroundPair(best, i, r);
  aroundWall(best, i, r);
  return best;
}

void Packer::add(Vec2 p, Real r) {
  const auto index = static_cast<std::int32_t>(pos.size());
  pos.push_back(p);
  radius.push_back(r);
  m_grid.insert(index, p);
  m_front.push({keyOf(p), index});
}

bool Packer::placeFirstPair() {
  const Real r0 = drawRadius();
  if (!m_region.contains(m_start, r0)) return false;
  add(m_start, r0);
  const Real r1 = drawRadius();
  const Real phase = 2 * kPi * m_rng.uniform();
  for (int k = 0; k < 16; ++k) {
    const Real theta = phase + k * kPi / 8;
    const Vec2 p = m_start + (r0 + r1) * Vec2{std::cos(theta), std::sin(theta)};
    if (m_region.contains(p, r1)) {
      add(p, r1);
      return true;
    }
  }
  return true;
}

void Packer::run() {
  if (!placeFirstPair()) return;
  std::vector<HeapEntry> skipped;
  Real r = drawRadius();
  while (!m_front.empty()) {
    bool placed = false;
    skipped.clear();
    while (!m_front.empty()) {
      const HeapEntry top = m_front.top();
      const Candidate c = around(top.second, r);
      if (c.found) {
        add(c.p, r);
        placed = true;
        break;
      }
      m_front.pop();
      // Keep the disc on the front only if a smallest disc still fits by it.
      if (r > m_rMin && around(top.second, m_rMin).found) skipped.push_back(top);
    }
    for (const HeapEntry& e : skipped) m_front.push(e);
    // A radius that fits nowhere (rare, only large radii near the end) is redrawn.
    (void)placed;
    r = drawRadius();
  }
}

}  // namespace

Packing packDiscs(const Region& region, const PackingParams& params) {
  const std::vector<std::string> problems = params.validate();
  if (!problems.empty()) throw std::invalid_argument(problems.front());
  Packer packer(region, params);
  packer.run();
  Packing out;
  out.pos = std::move(packer.pos);
  out.radius = std::move(packer.radius);
  PackingReport& rep = out.report;
  rep.particleCount = out.pos.size();
  rep.regionArea = region.area();
  rep.targetPorosity = params.porosity;
  rep.porosity = porosity(out.radius, rep.regionArea);
  rep.contactTolerance =
      params.contactTolerance > 0 ? params.contactTolerance : 1e-3 * params.sizes.minRadius();
  const auto contacts = findContacts(out.pos, out.radius, rep.contactTolerance);
  rep.contactCount = contacts.size();
  rep.meanCoordination = meanCoordination(out.pos.size(), contacts);
  return out;
}

}  // namespace debond
