// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Groups and selections on a set of discs, and the statistics that describe a
// specimen: contacts (pairs closer than a gap tolerance, found on a cell
// grid), coordination numbers, porosity and the fabric tensor of contact
// normals with its anisotropy coefficient. The packer reports through these
// functions, and scenarios use them to pick the fibre, the matrix, or the
// particles near a held end.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/vec2.h"
#include "specimen/region.h"

namespace debond {

/// Particles whose centre lies in `region` get `group` (first matching rule wins).
struct GroupRule {
  std::int32_t group = 0;  ///< group id, index into the scenario's list of group names
  Region region;
};

/// Group of each particle: the group of the first rule whose region contains
/// its centre, `defaultGroup` where none does.
std::vector<std::int32_t> assignGroups(std::span<const Vec2> pos, std::span<const GroupRule> rules,
                                       std::int32_t defaultGroup = 0);

/// Indices (ascending) of the particles whose centre lies in `region`.
std::vector<std::uint32_t> selectInside(std::span<const Vec2> pos, const Region& region);

/// Two discs in contact: i < j, gap = |x_j - x_i| - r_i - r_j (unit: m), negative for overlap.
struct ContactPair {
  std::uint32_t i = 0;
  std::uint32_t j = 0;
  Real gap = 0;  ///< (unit: m)
};

/// All pairs with gap < tolerance (unit: m), sorted by (i, j). Cell grid, O(N).
std::vector<ContactPair> findContacts(std::span<const Vec2> pos, std::span<const Real> radius,
                                      Real tolerance);

/// Number of contacts of each of `particleCount` particles.
std::vector<std::uint32_t> contactCounts(std::size_t particleCount,
                                         std::span<const ContactPair> contacts);

/// Mean coordination number 2 Nc / N (0 for no particles).
Real meanCoordination(std::size_t particleCount, std::span<const ContactPair> contacts);

/// 2D porosity 1 - sum(pi r^2) / area; area in m^2, radii in m.
Real porosity(std::span<const Real> radius, Real area);

/// Second-order fabric tensor of contact normals, F = (1/Nc) sum n (x) n
/// (trace 1), and the anisotropy coefficient of Rothenburg and Bathurst
/// (1989): the normal density E(theta) = (1 + a cos 2(theta - thetaA)) / 2 pi
/// has F's eigenvalues F1 >= F2 with a = 2 (F1 - F2) / (F1 + F2). (The
/// deviator ratio (F1 - F2) / (F1 + F2), sometimes quoted instead, is a / 2.)
struct Fabric {
  Real f11 = 0;
  Real f12 = 0;
  Real f22 = 0;
  Real anisotropy = 0;  ///< a, 0 for isotropic, 2 for all normals parallel
  Real majorAngle =
      0;  ///< thetaA, direction of the major eigenvector (unit: rad), in (-pi/2, pi/2]
  std::size_t contactCount = 0;
};

/// Fabric of the given contacts. `mask`, if not empty, keeps only contacts
/// whose both particles are flagged (for example the interior ones).
Fabric fabricTensor(std::span<const Vec2> pos, std::span<const ContactPair> contacts,
                    std::span<const std::uint8_t> mask = {});

}  // namespace debond
