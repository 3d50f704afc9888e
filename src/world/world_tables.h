// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The name tables both worlds keep (groups with their contact-law matrix,
// bond kinds) and the bond counts by kind, written once for World and World3.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "bonds/bond_stores.h"
#include "laws/linear_slip.h"

namespace debond {

/// The id of the group called `name`, -1 if there is none.
template <class W>
std::int32_t findGroup(const W& w, const std::string& name) {
  for (std::size_t g = 0; g < w.groupNames.size(); ++g)
    if (w.groupNames[g] == name) return static_cast<std::int32_t>(g);
  return -1;
}

/// Find or add a group by name; a new group's contact laws copy the first
/// entry of the table (the default law), the existing entries are kept.
template <class W>
std::int32_t findOrAddGroup(W& w, const std::string& name) {
  if (const std::int32_t g = findGroup(w, name); g >= 0) return g;
  const auto old = static_cast<std::int32_t>(w.groupNames.size());
  w.groupNames.push_back(name);
  const std::size_t n = w.groupNames.size();
  std::vector<LinearContactParams> next(
      n * n, w.contactLaw.empty() ? LinearContactParams{} : w.contactLaw[0]);
  for (std::int32_t a = 0; a < old; ++a)
    for (std::int32_t b = 0; b < old; ++b)
      next[std::size_t(a) * n + std::size_t(b)] =
          w.contactLaw[std::size_t(a) * std::size_t(old) + std::size_t(b)];
  w.contactLaw = std::move(next);
  return old;
}

/// The contact law between groups a and b, both ways.
template <class W>
void setGroupContactLaw(W& w, std::int32_t a, std::int32_t b, const LinearContactParams& p) {
  const std::size_t n = w.groupNames.size();
  w.contactLaw[std::size_t(a) * n + std::size_t(b)] = p;
  w.contactLaw[std::size_t(b) * n + std::size_t(a)] = p;
}

/// Find or add a bond kind label by name.
template <class W>
BondKindId findOrAddBondKind(W& w, const std::string& name) {
  for (std::size_t k = 0; k < w.bondKindNames.size(); ++k)
    if (w.bondKindNames[k] == name) return static_cast<BondKindId>(k);
  w.bondKindNames.push_back(name);
  return static_cast<BondKindId>(w.bondKindNames.size() - 1);
}

/// Recount the bonds by kind and status into w.bondCounts.
template <class W>
void countBondsByKind(W& w) {
  auto& byKind = w.bondCounts.byKind;
  byKind.assign(std::max<std::size_t>(w.bondKindNames.size(), 1), {0, 0, 0});
  forEachStore(w.bonds, [&](const auto& store) {
    for (std::size_t b = 0; b < store.size(); ++b) {
      const std::size_t k = store.kind[b];
      if (k >= byKind.size()) byKind.resize(k + 1, {0, 0, 0});
      ++byKind[k][static_cast<int>(store.state[b].status)];
    }
  });
}

}  // namespace debond
