// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Bond installation: candidate pairs from the cell grid with the gap
// tolerance as the search skin, then one bond per pair that a rule matches
// (by groups, and by contact point where the rule has a region).
#include "world/install.h"

#include <algorithm>

namespace debond {

namespace {

template <class M>
BondStore<M>& storeOf(World& w) {
  return std::get<BondStore<M>>(w.bonds);
}

bool alreadyBonded(const World& w, std::uint32_t i, std::uint32_t j) {
  bool found = false;
  forEachStore(w.bonds, [&](const auto& store) {
    for (std::size_t b = 0; b < store.size() && !found; ++b)
      found = (store.i[b] == i && store.j[b] == j) || (store.i[b] == j && store.j[b] == i);
  });
  return found;
}

}  // namespace

/// Contact point x_c = x_i + (R_i - U^n / 2) n of a pair (docs/models.md section 1).
Vec2 pairContactPoint(const ParticleStore& P, std::uint32_t i, std::uint32_t j) {
  const Vec2 d = P.pos[j] - P.pos[i];
  const Real L = length(d);
  const Real overlap = P.radius[i] + P.radius[j] - L;
  return P.pos[i] + (P.radius[i] - 0.5 * overlap) * (L > 0 ? (1 / L) * d : Vec2{});
}

void installBond(World& w, std::uint32_t i, std::uint32_t j, const BondRule& rule) {
  const ParticleStore& P = w.particles;
  const BondKindId kind = w.bondKind(rule.kind);
  std::visit(
      [&](const auto& params) {
        using Params = std::decay_t<decltype(params)>;
        forEachBondModel([&](auto tag) {
          using M = typename decltype(tag)::Model;
          if constexpr (std::is_same_v<typename M::Params, Params>) {
            const auto c = M::derive(params, P.radius[i], P.radius[j], w.settings.thickness);
            storeOf<M>(w).add(P.tag[i], P.tag[j], i, j, c, kind);
          }
        });
      },
      rule.params);
  w.needsRebuild = true;
}

InstallReport installBonds(World& w, std::span<const BondRule> rules, Real gapTolerance,
                           std::span<const std::uint32_t> subset) {
  InstallReport report;
  report.perRule.assign(rules.size(), 0);
  const ParticleStore& P = w.particles;
  // Search only among the subset: copy its discs, find pairs, map back.
  std::vector<std::uint32_t> index;
  if (subset.empty()) {
    index.resize(P.size());
    for (std::uint32_t k = 0; k < P.size(); ++k) index[k] = k;
  } else {
    index.assign(subset.begin(), subset.end());
  }
  std::vector<Vec2> pos(index.size());
  std::vector<Real> radius(index.size());
  for (std::size_t k = 0; k < index.size(); ++k) {
    pos[k] = P.pos[index[k]];
    radius[k] = P.radius[index[k]];
  }
  std::vector<IndexPair> pairs;
  CellGrid grid;
  grid.findPairs(pos, radius, gapTolerance, {}, pairs);
  const bool hadBonds = [&] {
    std::size_t n = 0;
    forEachStore(w.bonds, [&](const auto& s) { n += s.size(); });
    return n > 0;
  }();
  for (IndexPair p : pairs) {
    const std::uint32_t i = index[p.i], j = index[p.j];
    if (hadBonds && alreadyBonded(w, i, j)) continue;
    const auto rule = std::find_if(rules.begin(), rules.end(), [&](const BondRule& r) {
      return r.matches(P.group[i], P.group[j]) && (!r.where || r.where(pairContactPoint(P, i, j)));
    });
    if (rule == rules.end()) {
      ++report.unmatched;
      continue;
    }
    installBond(w, std::min(i, j), std::max(i, j), *rule);
    ++report.perRule[std::size_t(rule - rules.begin())];
    ++report.created;
  }
  return report;
}

}  // namespace debond
