// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Internal to the specimen layer: what the two packing stages (the advancing
// front, advancing_front.h, and the densification, densify.h) share: a
// deterministic RNG (xoshiro256** seeded by splitmix64, the same stream on
// every platform) and an add-only cell grid for neighbour queries.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "core/vec2.h"
#include "specimen/region.h"

namespace debond::packing_detail {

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

/// Calls visit(theta) for each angle where g(theta) changes sign around the
/// circle: bracketed on `samples` equal steps of [0, 2 pi], refined by
/// `bisections` halvings and returned on the side where g <= 0. Used to place
/// a disc tangent to a neighbour and to the boundary (g: signed distance
/// along the circle of possible centres).
template <class G, class F>
void forEachSignChangeOnCircle(G&& g, int samples, int bisections, F&& visit) {
  Real t0 = 0;
  Real g0 = g(t0);
  for (int s = 1; s <= samples; ++s) {
    const Real t1 = 2 * kPi * s / samples;
    const Real g1 = g(t1);
    if ((g0 <= 0) != (g1 <= 0)) {
      Real in = g0 <= 0 ? t0 : t1;
      Real out = g0 <= 0 ? t1 : t0;
      for (int it = 0; it < bisections; ++it) {
        const Real mid = 0.5 * (in + out);
        (g(mid) <= 0 ? in : out) = mid;
      }
      visit(in);
    }
    t0 = t1;
    g0 = g1;
  }
}

}  // namespace debond::packing_detail
