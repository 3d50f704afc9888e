// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// A bond whose model replaces the contact of its pair (contact bond,
// softening bond) hands the pair back to the contact list in the step it
// breaks, without a neighbour rebuild (DESIGN.md, "The step"): the pair is
// merged into the (i, j)-sorted list as the next rebuild would have listed
// it, a fresh contact. Written once for the 2D and the 3D world.
#pragma once

#include <algorithm>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "bonds/bond_stores.h"
#include "collide/cell_grid.h"
#include "laws/bond_common.h"

namespace debond {

inline std::uint64_t pairKey(IndexPair p) { return (std::uint64_t(p.i) << 32) | p.j; }

/// Intact bonds whose model replaces the contact: at most this many pairs
/// can come back to the contact list before the next rebuild.
template <class W>
std::size_t intactReplacingBonds(const W& w) {
  std::size_t n = 0;
  forEachStore(w.bonds, [&](const auto& store) {
    using M = typename std::decay_t<decltype(store)>::Model;
    if constexpr (M::kReplacesContact)
      for (std::size_t b = 0; b < store.size(); ++b)
        n += store.state[b].status != BondStatus::Broken;
  });
  return n;
}

/// The pairs of broken contact-replacing bonds that the contact list lacks
/// although they were within `skin` of touching at the positions of the last
/// rebuild, into `out`, sorted by (i, j), without duplicates. These are the
/// pairs that rebuild would have listed had the bond been broken then; a pair
/// farther apart cannot touch before the next rebuild (no particle has moved
/// half the skin since) and is left to it.
template <class W>
void pairsToHandBack(const W& w, Real skin, std::vector<IndexPair>& out) {
  out.clear();
  const auto& x = w.posAtRebuild;
  const auto& radius = w.particles.radius;
  const auto& listed = w.contacts.pair;
  const auto before = [](IndexPair a, IndexPair b) { return pairKey(a) < pairKey(b); };
  forEachStore(w.bonds, [&](const auto& store) {
    using M = typename std::decay_t<decltype(store)>::Model;
    if constexpr (M::kReplacesContact)
      for (std::size_t b = 0; b < store.size(); ++b) {
        if (store.state[b].status != BondStatus::Broken) continue;
        const IndexPair p{std::min(store.i[b], store.j[b]), std::max(store.i[b], store.j[b])};
        // The same test as the cell grid's, on the same positions.
        const Real reach = radius[p.i] + skin + radius[p.j];
        if (!(lengthSq(x[p.j] - x[p.i]) < reach * reach)) continue;
        if (std::binary_search(listed.begin(), listed.end(), p, before)) continue;
        out.push_back(p);
      }
  });
  std::sort(out.begin(), out.end(), before);
  out.erase(std::unique(out.begin(), out.end()), out.end());
}

/// Merge the sorted pairs `add` into a sorted store of `oldSize` entries that
/// has already been resized to oldSize + add.size(): from the back, so each
/// entry moves once. `move(from, to)` moves an old entry, `fresh(to, pair)`
/// writes a new one.
template <class PairAt, class Move, class Fresh>
void mergeSortedFromBack(std::size_t oldSize, const std::vector<IndexPair>& add, PairAt pairAt,
                         Move move, Fresh fresh) {
  std::size_t a = oldSize, b = add.size(), out = oldSize + add.size();
  while (b > 0) {
    --out;
    if (a > 0 && pairKey(pairAt(a - 1)) > pairKey(add[b - 1])) {
      --a;
      move(a, out);
    } else {
      --b;
      fresh(out, add[b]);
    }
  }
}

}  // namespace debond
