// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Cell grid construction (counting sort of particles by cell) and the
// neighbour sweep. Cost: O(N) per rebuild plus the candidate pairs.
#include "collide/cell_grid.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/parallel.h"

namespace debond {

bool CellGrid::findPairs(std::span<const Vec2> pos, std::span<const Real> radius, Real skin,
                         const ExclusionList& exclude, std::vector<IndexPair>& out) {
  out.clear();
  const std::size_t n = pos.size();
  m_count = std::uint32_t(n);
  m_nx = m_ny = 0;
  m_rMax = 0;
  for (std::size_t p = 0; p < n; ++p) m_rMax = std::max(m_rMax, radius[p]);
  if (n < 2) return true;
  Vec2 lo = pos[0], hi = pos[0];
  bool finite = true;
  for (std::size_t p = 0; p < n; ++p) {
    finite = finite && std::isfinite(pos[p].x) && std::isfinite(pos[p].y);
    lo.x = std::min(lo.x, pos[p].x);
    lo.y = std::min(lo.y, pos[p].y);
    hi.x = std::max(hi.x, pos[p].x);
    hi.y = std::max(hi.y, pos[p].y);
  }
  // No grid over coordinates that are not finite, or whose extent is not
  // (1e308 - -1e308): no pairs, and the caller's finiteness checks report it.
  const Real width = hi.x - lo.x, height = hi.y - lo.y;
  if (!finite || !std::isfinite(width) || !std::isfinite(height) || !(2 * m_rMax + skin > 0))
    return false;
  // Keep the grid at most a few cells per particle when discs fly apart. The
  // cell counts are computed in floating point and bounded before any cast,
  // so an extent of 1e300 m clamps the cells instead of overflowing them.
  const Real maxCells = Real(4 * n + 16);
  Real h = std::max(2 * m_rMax + skin, std::max(width, height) / maxCells);
  auto cellsFor = [&](Real size) {
    return std::array<Real, 2>{std::floor(width / size) + 1, std::floor(height / size) + 1};
  };
  auto dimsD = cellsFor(h);
  while (dimsD[0] * dimsD[1] > maxCells) {
    h *= 1.5;
    dimsD = cellsFor(h);
  }
  const std::array<std::int64_t, 2> dims = {static_cast<std::int64_t>(dimsD[0]),
                                            static_cast<std::int64_t>(dimsD[1])};
  const auto nx = static_cast<std::uint32_t>(dims[0]);
  const auto ny = static_cast<std::uint32_t>(dims[1]);
  const Real invH = 1 / h;
  m_lo = lo;
  m_invH = invH;
  m_nx = nx;
  m_ny = ny;

  m_cellOf.resize(n);
  m_cellStart.assign(std::size_t(nx) * ny + 1, 0);
  for (std::size_t p = 0; p < n; ++p) {
    const auto cx = static_cast<std::uint32_t>(std::min(Real(nx - 1), (pos[p].x - lo.x) * invH));
    const auto cy = static_cast<std::uint32_t>(std::min(Real(ny - 1), (pos[p].y - lo.y) * invH));
    m_cellOf[p] = cy * nx + cx;
    ++m_cellStart[m_cellOf[p] + 1];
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
  parallelForBlocks(n, kPairBlock, [&](std::size_t begin, std::size_t end, std::size_t blk) {
    std::vector<IndexPair>& found = m_blockPairs[blk];
    found.clear();
    std::vector<std::uint32_t> partners;
    partners.reserve(32);
    for (auto i = std::uint32_t(begin); i < end; ++i) {
      partners.clear();
      const std::uint32_t cx = m_cellOf[i] % nx, cy = m_cellOf[i] / nx;
      const Vec2 xi = pos[i];
      const Real ri = radius[i] + skin;
      for (std::uint32_t y = cy > 0 ? cy - 1 : 0; y <= std::min(cy + 1, ny - 1); ++y) {
        for (std::uint32_t x = cx > 0 ? cx - 1 : 0; x <= std::min(cx + 1, nx - 1); ++x) {
          const std::uint32_t c = y * nx + x;
          for (std::uint32_t k = m_cellStart[c]; k < m_cellStart[c + 1]; ++k) {
            const std::uint32_t j = m_cellItems[k];
            if (j <= i) continue;
            const Real reach = ri + radius[j];
            if (lengthSq(pos[j] - xi) < reach * reach && !exclude.excludes(i, j))
              partners.push_back(j);
          }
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

void CellGrid::particlesNear(Vec2 lo, Vec2 hi, std::vector<std::uint32_t>& out) const {
  out.clear();
  if (m_nx == 0) {
    for (std::uint32_t p = 0; p < m_count; ++p) out.push_back(p);
    return;
  }
  // Cell range of the box, clamped to the grid (cells at the edge hold
  // everything beyond it too).
  const auto cell = [&](Real x, Real origin, std::uint32_t cells) {
    const Real c = std::floor((x - origin) * m_invH);
    return c <= 0 ? 0u : c >= Real(cells - 1) ? cells - 1 : static_cast<std::uint32_t>(c);
  };
  const std::uint32_t x0 = cell(lo.x, m_lo.x, m_nx), x1 = cell(hi.x, m_lo.x, m_nx);
  const std::uint32_t y0 = cell(lo.y, m_lo.y, m_ny), y1 = cell(hi.y, m_lo.y, m_ny);
  for (std::uint32_t y = y0; y <= y1; ++y)
    for (std::uint32_t x = x0; x <= x1; ++x) {
      const std::uint32_t c = y * m_nx + x;
      out.insert(out.end(), m_cellItems.begin() + m_cellStart[c],
                 m_cellItems.begin() + m_cellStart[c + 1]);
    }
  std::sort(out.begin(), out.end());
}

void bruteForcePairs(std::span<const Vec2> pos, std::span<const Real> radius, Real skin,
                     std::vector<IndexPair>& out) {
  out.clear();
  for (std::uint32_t i = 0; i < pos.size(); ++i)
    for (std::uint32_t j = i + 1; j < pos.size(); ++j) {
      const Real reach = radius[i] + radius[j] + skin;
      if (lengthSq(pos[j] - pos[i]) < reach * reach) out.push_back({i, j});
    }
}

}  // namespace debond
