// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// One structure-of-arrays store per bond model, so that each bond loop is
// homogeneous (one inline law, no dispatch per bond). Bonds are persistent:
// they stay until broken however far apart their discs move, and broken bonds
// stay in the store (state Broken) so that pictures and counts can show them.
// Endpoints are kept as stable tags and as current indices; the indices are
// refreshed whenever the particles are re-sorted.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "core/permute.h"
#include "laws/bond_common.h"

namespace debond {

/// Which part of a specimen a bond belongs to, for counts and pictures.
/// Chosen at installation from the group pair (e.g. fibre-matrix = interface).
using BondKindId = std::uint8_t;

/// State: BondState (2D) or BondState3 (3D).
template <class M, class State = BondState>
struct BondStore {
  using Model = M;
  std::vector<std::uint32_t> tagI, tagJ;   ///< stable endpoints
  std::vector<std::uint32_t> i, j;         ///< current particle indices
  std::vector<typename M::Coeffs> coeffs;  ///< per-bond constants from installation
  std::vector<State> state;
  std::vector<BondKindId> kind;

  std::size_t size() const { return i.size(); }

  void add(std::uint32_t ti, std::uint32_t tj, std::uint32_t ii, std::uint32_t jj,
           const typename M::Coeffs& c, BondKindId k) {
    tagI.push_back(ti);
    tagJ.push_back(tj);
    i.push_back(ii);
    j.push_back(jj);
    coeffs.push_back(c);
    state.push_back({});
    kind.push_back(k);
  }

  /// Reorder every array so that new index k holds old index perm[k].
  void permute(std::span<const std::uint32_t> perm) {
    applyPermutation(perm, tagI, tagJ, i, j, coeffs, state, kind);
  }
};

}  // namespace debond
