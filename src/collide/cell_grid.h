// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Candidate pairs by a uniform cell grid. Cells are at least as wide as the
// largest interaction range (2 R_max + skin), so each particle meets only the
// 3x3 (3x3x3 in 3D) cells around its own. Pairs come out sorted by (i, j), i < j, which lets
// the contact store carry shear history over by a merge of two sorted lists.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "core/dim.h"

namespace debond {

/// A candidate interaction between particle indices i < j.
struct IndexPair {
  std::uint32_t i;
  std::uint32_t j;
  friend constexpr bool operator==(IndexPair, IndexPair) = default;
};

/// Per-particle list of partners to leave out (pairs whose intact bond
/// replaces the contact), CSR layout: partners of p are
/// partner[start[p] .. start[p+1]).
struct ExclusionList {
  std::vector<std::uint32_t> start;
  std::vector<std::uint32_t> partner;
  bool excludes(std::uint32_t p, std::uint32_t q) const {
    if (start.empty()) return false;
    for (std::uint32_t k = start[p]; k < start[p + 1]; ++k)
      if (partner[k] == q) return true;
    return false;
  }
};

template <class D>
class CellGridT {
 public:
  using Vec = typename D::Vec;
  static constexpr int K = D::kDim;

  /// All pairs with a gap below `skin`: |x_j - x_i| < R_i + R_j + skin.
  /// `out` is cleared and filled sorted by (i, j). Returns false, with no
  /// pairs and no grid, when a position or the extent is not finite; an
  /// extent that is finite but absurd (a blow-up) gets larger cells, never
  /// more than about 4 per particle.
  bool findPairs(std::span<const Vec> pos, std::span<const Real> radius, Real skin,
                 const ExclusionList& exclude, std::vector<IndexPair>& out);

  /// Indices of the particles in the cells that overlap the box [lo, hi],
  /// as of the last findPairs, sorted ascending into `out`: a superset of
  /// the particles whose centres lie in the box (all of them before the
  /// first findPairs or when it had fewer than two particles).
  void particlesNear(Vec lo, Vec hi, std::vector<std::uint32_t>& out) const;

  /// Largest radius of the last findPairs (unit: m).
  Real maxRadius() const { return m_rMax; }

 private:
  std::array<Real, K> m_lo{};          // lower corner of the cells
  Real m_invH = 0;                     // 1 / cell size
  std::array<std::uint32_t, K> m_n{};  // cells along each axis (0: no grid)
  std::uint32_t m_count = 0;           // particles of the last findPairs
  Real m_rMax = 0;
  std::vector<std::uint32_t> m_cellStart;  // CSR of particles by cell
  std::vector<std::uint32_t> m_cellItems;
  std::vector<std::uint32_t> m_cellOf;
  std::vector<std::uint32_t> m_scratch;
  std::vector<std::vector<IndexPair>> m_blockPairs;  // pairs found by each block of particles
};

using CellGrid = CellGridT<Dim2>;
using CellGrid3 = CellGridT<Dim3>;

/// Reference O(N^2) search with the same contract (tests only).
template <class Vec>
void bruteForcePairsOf(std::span<const Vec> pos, std::span<const Real> radius, Real skin,
                       std::vector<IndexPair>& out) {
  out.clear();
  for (std::uint32_t i = 0; i < pos.size(); ++i)
    for (std::uint32_t j = i + 1; j < pos.size(); ++j) {
      const Real reach = radius[i] + radius[j] + skin;
      if (lengthSq(pos[j] - pos[i]) < reach * reach) out.push_back({i, j});
    }
}
inline void bruteForcePairs(std::span<const Vec2> pos, std::span<const Real> radius, Real skin,
                            std::vector<IndexPair>& out) {
  bruteForcePairsOf(pos, radius, skin, out);
}
inline void bruteForcePairs(std::span<const Vec3> pos, std::span<const Real> radius, Real skin,
                            std::vector<IndexPair>& out) {
  bruteForcePairsOf(pos, radius, skin, out);
}

}  // namespace debond
