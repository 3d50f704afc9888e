// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Group assignment, selections and specimen statistics. The contact search
// bins discs on a uniform grid of cell size 2 r_max + tolerance, so only the
// 3 x 3 block around a disc's cell needs testing.
#include "specimen/groups.h"

#include <algorithm>
#include <cmath>

namespace debond {

std::vector<std::int32_t> assignGroups(std::span<const Vec2> pos, std::span<const GroupRule> rules,
                                       std::int32_t defaultGroup) {
  std::vector<std::int32_t> group(pos.size(), defaultGroup);
  for (std::size_t p = 0; p < pos.size(); ++p) {
    for (const GroupRule& rule : rules) {
      if (rule.region.contains(pos[p])) {
        group[p] = rule.group;
        break;
      }
    }
  }
  return group;
}

std::vector<std::uint32_t> selectInside(std::span<const Vec2> pos, const Region& region) {
  std::vector<std::uint32_t> out;
  for (std::size_t p = 0; p < pos.size(); ++p) {
    if (region.contains(pos[p])) out.push_back(static_cast<std::uint32_t>(p));
  }
  return out;
}

std::vector<ContactPair> findContacts(std::span<const Vec2> pos, std::span<const Real> radius,
                                      Real tolerance) {
  std::vector<ContactPair> out;
  const std::size_t n = pos.size();
  if (n < 2) return out;
  Vec2 lo = pos[0];
  Vec2 hi = pos[0];
  Real rMax = 0;
  for (std::size_t p = 0; p < n; ++p) {
    lo = {std::min(lo.x, pos[p].x), std::min(lo.y, pos[p].y)};
    hi = {std::max(hi.x, pos[p].x), std::max(hi.y, pos[p].y)};
    rMax = std::max(rMax, radius[p]);
  }
  const Real cell = 2 * rMax + std::max<Real>(tolerance, 0) + 1e-300;
  const auto nx = static_cast<std::int64_t>((hi.x - lo.x) / cell) + 1;
  const auto ny = static_cast<std::int64_t>((hi.y - lo.y) / cell) + 1;
  // Counting sort of particles by cell: cellStart[c] .. cellStart[c+1].
  std::vector<std::uint32_t> cellOf(n);
  std::vector<std::uint32_t> cellStart(static_cast<std::size_t>(nx * ny) + 1, 0);
  for (std::size_t p = 0; p < n; ++p) {
    const auto cx = static_cast<std::int64_t>((pos[p].x - lo.x) / cell);
    const auto cy = static_cast<std::int64_t>((pos[p].y - lo.y) / cell);
    cellOf[p] = static_cast<std::uint32_t>(cy * nx + cx);
    ++cellStart[cellOf[p] + 1];
  }
  for (std::size_t c = 1; c < cellStart.size(); ++c) cellStart[c] += cellStart[c - 1];
  std::vector<std::uint32_t> sorted(n);
  {
    std::vector<std::uint32_t> fill(cellStart.begin(), cellStart.end() - 1);
    for (std::size_t p = 0; p < n; ++p) sorted[fill[cellOf[p]]++] = static_cast<std::uint32_t>(p);
  }
  for (std::size_t p = 0; p < n; ++p) {
    const std::int64_t cx = cellOf[p] % nx;
    const std::int64_t cy = cellOf[p] / nx;
    for (std::int64_t y = std::max<std::int64_t>(cy - 1, 0); y <= std::min(cy + 1, ny - 1); ++y) {
      for (std::int64_t x = std::max<std::int64_t>(cx - 1, 0); x <= std::min(cx + 1, nx - 1); ++x) {
        const auto c = static_cast<std::size_t>(y * nx + x);
        for (std::uint32_t s = cellStart[c]; s < cellStart[c + 1]; ++s) {
          const std::uint32_t q = sorted[s];
          if (q <= p) continue;
          const Real gap = length(pos[q] - pos[p]) - radius[p] - radius[q];
          if (gap < tolerance) out.push_back({static_cast<std::uint32_t>(p), q, gap});
        }
      }
    }
  }
  std::sort(out.begin(), out.end(), [](const ContactPair& a, const ContactPair& b) {
    return a.i != b.i ? a.i < b.i : a.j < b.j;
  });
  return out;
}

std::vector<std::uint32_t> contactCounts(std::size_t particleCount,
                                         std::span<const ContactPair> contacts) {
  std::vector<std::uint32_t> count(particleCount, 0);
  for (const ContactPair& c : contacts) {
    ++count[c.i];
    ++count[c.j];
  }
  return count;
}

Real meanCoordination(std::size_t particleCount, std::span<const ContactPair> contacts) {
  return particleCount == 0 ? 0 : 2 * static_cast<Real>(contacts.size()) / particleCount;
}

Real porosity(std::span<const Real> radius, Real area) {
  Real solid = 0;
  for (Real r : radius) solid += kPi * r * r;
  return area > 0 ? 1 - solid / area : 0;
}

Fabric fabricTensor(std::span<const Vec2> pos, std::span<const ContactPair> contacts,
                    std::span<const std::uint8_t> mask) {
  Fabric f;
  for (const ContactPair& c : contacts) {
    if (!mask.empty() && !(mask[c.i] && mask[c.j])) continue;
    const Vec2 d = pos[c.j] - pos[c.i];
    const Real len = length(d);
    if (!(len > 0)) continue;
    const Vec2 n = (1 / len) * d;
    f.f11 += n.x * n.x;
    f.f12 += n.x * n.y;
    f.f22 += n.y * n.y;
    ++f.contactCount;
  }
  if (f.contactCount == 0) return f;
  const Real inv = Real(1) / static_cast<Real>(f.contactCount);
  f.f11 *= inv;
  f.f12 *= inv;
  f.f22 *= inv;
  const Real halfDiff = 0.5 * (f.f11 - f.f22);
  const Real radiusMohr = std::sqrt(halfDiff * halfDiff + f.f12 * f.f12);  // (F1 - F2) / 2
  f.anisotropy = 4 * radiusMohr / (f.f11 + f.f22);
  f.majorAngle = 0.5 * std::atan2(2 * f.f12, f.f11 - f.f22);
  return f;
}

}  // namespace debond
