// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Cell grid construction (counting sort of particles by cell) and the
// neighbour sweep, written once for both dimensions (instantiated for Dim2
// and Dim3 at the end). Cost: O(N) per rebuild plus the candidate pairs.
#include "collide/cell_grid.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/parallel.h"

namespace debond {

template <class D>
bool CellGridT<D>::findPairs(std::span<const Vec> pos, std::span<const Real> radius, Real skin,
                             const ExclusionList& exclude, std::vector<IndexPair>& out) {
  out.clear();
  const std::size_t n = pos.size();
  m_count = std::uint32_t(n);
  m_n = {};
  m_rMax = 0;
  for (std::size_t p = 0; p < n; ++p) m_rMax = std::max(m_rMax, radius[p]);
  if (n < 2) return true;
  const auto coord = [&](std::size_t p, int k) { return D::components(&pos[p])[k]; };
  std::array<Real, K> lo, hi;
  for (int k = 0; k < K; ++k) lo[k] = hi[k] = coord(0, k);
  bool finite = true;
  for (std::size_t p = 0; p < n; ++p) {
    for (int k = 0; k < K; ++k) {
      finite = finite && std::isfinite(coord(p, k));
      lo[k] = std::min(lo[k], coord(p, k));
      hi[k] = std::max(hi[k], coord(p, k));
    }
  }
  // No grid over coordinates that are not finite, or whose extent is not
  // (1e308 - -1e308): no pairs, and the caller's finiteness checks report it.
  std::array<Real, K> extent;
  Real widest = 0;
  for (int k = 0; k < K; ++k) {
    extent[k] = hi[k] - lo[k];
    finite = finite && std::isfinite(extent[k]);
    widest = std::max(widest, extent[k]);
  }
  if (!finite || !(2 * m_rMax + skin > 0)) return false;
  // Keep the grid at most a few cells per particle when particles fly apart.
  // The cell counts are computed in floating point and bounded before any
  // cast, so an extent of 1e300 m clamps the cells instead of overflowing.
  const Real maxCells = Real(4 * n + 16);
  Real h = std::max(2 * m_rMax + skin, widest / maxCells);
  std::array<Real, K> cellsD;
  const auto cellsFor = [&](Real size) {
    Real total = 1;
    for (int k = 0; k < K; ++k) {
      cellsD[k] = std::floor(extent[k] / size) + 1;
      total *= cellsD[k];
    }
    return total;
  };
  while (cellsFor(h) > maxCells) h *= 1.5;
  std::size_t cellCount = 1;
  for (int k = 0; k < K; ++k) {
    m_n[k] = static_cast<std::uint32_t>(static_cast<std::int64_t>(cellsD[k]));
    cellCount *= m_n[k];
  }
  const Real invH = 1 / h;
  m_lo = lo;
  m_invH = invH;

  // Cell index: x fastest, then y, then z.
  m_cellOf.resize(n);
  m_cellStart.assign(cellCount + 1, 0);
  for (std::size_t p = 0; p < n; ++p) {
    std::uint32_t cell = 0;
    for (int k = K - 1; k >= 0; --k) {
      const auto c =
          static_cast<std::uint32_t>(std::min(Real(m_n[k] - 1), (coord(p, k) - lo[k]) * invH));
      cell = cell * m_n[k] + c;
    }
    m_cellOf[p] = cell;
    ++m_cellStart[cell + 1];
  }
  for (std::size_t c = 0; c + 1 < m_cellStart.size(); ++c) m_cellStart[c + 1] += m_cellStart[c];
  m_cellItems.resize(n);
  m_scratch.assign(m_cellStart.begin(), m_cellStart.end() - 1);
  for (std::size_t p = 0; p < n; ++p) m_cellItems[m_scratch[m_cellOf[p]]++] = std::uint32_t(p);

  // In parallel over fixed blocks of particles, each block's pairs in its own
  // list, joined in block order: the same list, in the same order, on any
  // number of threads.
  constexpr std::size_t kPairBlock = 1024;
  m_blockPairs.resize(blockCount(n, kPairBlock));
  const std::uint32_t nx = m_n[0];
  const std::uint32_t ny = m_n[1];
  const std::uint32_t nz = K == 3 ? m_n[K - 1] : 1;
  parallelForBlocks(n, kPairBlock, [&](std::size_t begin, std::size_t end, std::size_t blk) {
    std::vector<IndexPair>& found = m_blockPairs[blk];
    found.clear();
    std::vector<std::uint32_t> partners;
    partners.reserve(64);
    for (auto i = std::uint32_t(begin); i < end; ++i) {
      partners.clear();
      const std::uint32_t cx = m_cellOf[i] % nx, cy = (m_cellOf[i] / nx) % ny;
      const std::uint32_t cz = m_cellOf[i] / (nx * ny);
      const Vec xi = pos[i];
      const Real ri = radius[i] + skin;
      for (std::uint32_t z = cz > 0 ? cz - 1 : 0; z <= std::min(cz + 1, nz - 1); ++z)
        for (std::uint32_t y = cy > 0 ? cy - 1 : 0; y <= std::min(cy + 1, ny - 1); ++y)
          for (std::uint32_t x = cx > 0 ? cx - 1 : 0; x <= std::min(cx + 1, nx - 1); ++x) {
            const std::uint32_t c = (z * ny + y) * nx + x;
            for (std::uint32_t k = m_cellStart[c]; k < m_cellStart[c + 1]; ++k) {
              const std::uint32_t j = m_cellItems[k];
              if (j <= i) continue;
              const Real reach = ri + radius[j];
              if (lengthSq(pos[j] - xi) < reach * reach && !exclude.excludes(i, j))
                partners.push_back(j);
            }
          }
      std::sort(partners.begin(), partners.end());
      for (std::uint32_t j : partners) found.push_back({i, j});
    }
  });
  for (const std::vector<IndexPair>& found : m_blockPairs)
    out.insert(out.end(), found.begin(), found.end());
  return true;
}

template <class D>
void CellGridT<D>::particlesNear(Vec lo, Vec hi, std::vector<std::uint32_t>& out) const {
  out.clear();
  if (m_n[0] == 0) {
    for (std::uint32_t p = 0; p < m_count; ++p) out.push_back(p);
    return;
  }
  // Cell range of the box, clamped to the grid (cells at the edge hold
  // everything beyond it too).
  const auto cell = [&](Real x, Real origin, std::uint32_t cells) {
    const Real c = std::floor((x - origin) * m_invH);
    return c <= 0 ? 0u : c >= Real(cells - 1) ? cells - 1 : static_cast<std::uint32_t>(c);
  };
  std::array<std::uint32_t, 3> c0{0, 0, 0}, c1{0, 0, 0}, n{1, 1, 1};
  for (int k = 0; k < K; ++k) {
    c0[k] = cell(D::components(&lo)[k], m_lo[k], m_n[k]);
    c1[k] = cell(D::components(&hi)[k], m_lo[k], m_n[k]);
    n[k] = m_n[k];
  }
  for (std::uint32_t z = c0[2]; z <= c1[2]; ++z)
    for (std::uint32_t y = c0[1]; y <= c1[1]; ++y)
      for (std::uint32_t x = c0[0]; x <= c1[0]; ++x) {
        const std::uint32_t c = (z * n[1] + y) * n[0] + x;
        out.insert(out.end(), m_cellItems.begin() + m_cellStart[c],
                   m_cellItems.begin() + m_cellStart[c + 1]);
      }
  std::sort(out.begin(), out.end());
}

template class CellGridT<Dim2>;
template class CellGridT<Dim3>;

}  // namespace debond
