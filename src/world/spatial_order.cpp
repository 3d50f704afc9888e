// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Cache-friendly ordering: the particles re-sorted along a Hilbert curve, so
// that discs close in space are close in memory, and every store that holds
// particle indices renumbered with them. Bonds and contacts are then sorted
// by their endpoints, so that the law loops read the particle arrays nearly
// in order. Everything that must survive (shear histories, bond states, the
// wall contacts' histories) moves with its pair; tags do not change.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "core/permute.h"
#include "world/world.h"

namespace debond {

namespace {

constexpr std::uint32_t kCurveSide = 1u << 16;

/// Position of cell (x, y) along the Hilbert curve filling a kCurveSide
/// square (x, y < kCurveSide).
std::uint64_t hilbertIndex(std::uint32_t x, std::uint32_t y) {
  std::uint64_t d = 0;
  for (std::uint32_t s = kCurveSide / 2; s > 0; s /= 2) {
    const std::uint32_t rx = (x & s) ? 1 : 0;
    const std::uint32_t ry = (y & s) ? 1 : 0;
    d += std::uint64_t(s) * s * ((3 * rx) ^ ry);
    if (ry == 0) {  // rotate the quadrant so the curve stays continuous
      if (rx == 1) {
        x = kCurveSide - 1 - x;
        y = kCurveSide - 1 - y;
      }
      std::swap(x, y);
    }
  }
  return d;
}

/// The permutation that sorts `key` (ties by index): new k holds old perm[k].
std::vector<std::uint32_t> sortingPermutation(const std::vector<std::uint64_t>& key) {
  std::vector<std::uint32_t> perm(key.size());
  for (std::size_t k = 0; k < perm.size(); ++k) perm[k] = static_cast<std::uint32_t>(k);
  std::sort(perm.begin(), perm.end(), [&](std::uint32_t a, std::uint32_t b) {
    return key[a] != key[b] ? key[a] < key[b] : a < b;
  });
  return perm;
}

std::uint64_t pairKey(std::uint32_t i, std::uint32_t j) { return (std::uint64_t(i) << 32) | j; }

}  // namespace

Real orderScatter(const World& w) {
  const std::size_t n = w.particles.size();
  std::vector<std::uint32_t> gaps;
  auto add = [&](std::uint32_t i, std::uint32_t j) { gaps.push_back(i > j ? i - j : j - i); };
  forEachStore(w.bonds, [&](const auto& store) {
    for (std::size_t b = 0; b < store.size(); ++b) add(store.i[b], store.j[b]);
  });
  for (const IndexPair& p : w.contacts.pair) add(p.i, p.j);
  if (gaps.empty() || n == 0) return 0;
  const auto mid = gaps.begin() + std::ptrdiff_t(gaps.size() / 2);
  std::nth_element(gaps.begin(), mid, gaps.end());
  return Real(*mid) / Real(n);
}

void sortAlongCurve(World& w) {
  ParticleStore& P = w.particles;
  const std::size_t n = P.size();
  if (n < 2) return;

  // 1. Particles: Hilbert index of each centre in the bounding square.
  Vec2 lo = P.pos[0], hi = P.pos[0];
  for (const Vec2& x : P.pos) {
    lo = {std::min(lo.x, x.x), std::min(lo.y, x.y)};
    hi = {std::max(hi.x, x.x), std::max(hi.y, x.y)};
  }
  const Real side = std::max(hi.x - lo.x, hi.y - lo.y);
  const Real scale = side > 0 ? (kCurveSide - 1) / side : 0;
  std::vector<std::uint64_t> key(n);
  for (std::size_t p = 0; p < n; ++p) {
    const auto cx = static_cast<std::uint32_t>((P.pos[p].x - lo.x) * scale);
    const auto cy = static_cast<std::uint32_t>((P.pos[p].y - lo.y) * scale);
    key[p] = hilbertIndex(std::min(cx, kCurveSide - 1), std::min(cy, kCurveSide - 1));
  }
  const std::vector<std::uint32_t> perm = sortingPermutation(key);
  std::vector<std::uint32_t> newIndex(n);
  for (std::size_t k = 0; k < n; ++k) newIndex[perm[k]] = static_cast<std::uint32_t>(k);
  P.permute(perm);
  if (w.posAtRebuild.size() == n) applyPermutation(w.posAtRebuild, perm);

  // 2. Bonds: renumber (the i/j roles stay: a bond's frame and its moment
  // sign depend on them), then sort by (first, second) endpoint.
  forEachStore(w.bonds, [&](auto& store) {
    std::vector<std::uint64_t> bondKey(store.size());
    for (std::size_t b = 0; b < store.size(); ++b) {
      store.i[b] = newIndex[store.i[b]];
      store.j[b] = newIndex[store.j[b]];
      bondKey[b] = pairKey(std::min(store.i[b], store.j[b]), std::max(store.i[b], store.j[b]));
    }
    store.permute(sortingPermutation(bondKey));
  });

  // 3. Contacts: renumber with i < j, and restore the (i, j) order that the
  // rebuild's merge of shear histories relies on. Swapping i and j reverses
  // n and s together, so the shear force value is unchanged.
  ContactStore& C = w.contacts;
  std::vector<std::uint64_t> contactKey(C.size());
  for (std::size_t c = 0; c < C.size(); ++c) {
    const std::uint32_t a = newIndex[C.pair[c].i], b = newIndex[C.pair[c].j];
    C.pair[c] = {std::min(a, b), std::max(a, b)};
    contactKey[c] = pairKey(C.pair[c].i, C.pair[c].j);
  }
  const std::vector<std::uint32_t> contactPerm = sortingPermutation(contactKey);
  applyPermutation(contactPerm, C.pair, C.shear, C.kn, C.ks, C.mu);

  // 4. Wall contacts: renumber, sorted by (segment, particle).
  WallContactStore& W = w.wallContacts;
  std::vector<std::uint64_t> wallKey(W.size());
  for (std::size_t c = 0; c < W.size(); ++c) {
    W.particle[c] = newIndex[W.particle[c]];
    wallKey[c] = pairKey(W.segment[c], W.particle[c]);
  }
  const std::vector<std::uint32_t> wallPerm = sortingPermutation(wallKey);
  applyPermutation(wallPerm, W.segment, W.particle, W.shear, W.kn, W.ks, W.mu);
}

}  // namespace debond
