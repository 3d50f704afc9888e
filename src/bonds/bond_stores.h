// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The tuple of bond stores, one per model of laws/law_table.h. The engine
// visits it with std::apply, so each model gets its own homogeneous loop.
#pragma once

#include <tuple>

#include "bonds/bond_store.h"
#include "laws/law_table.h"

namespace debond {

using BondStores =
    std::tuple<BondStore<ContactBond>, BondStore<ParallelBond>, BondStore<SofteningBond>>;

/// Calls fn(store) for each bond store.
template <class Fn>
void forEachStore(BondStores& s, Fn&& fn) {
  std::apply([&](auto&... store) { (fn(store), ...); }, s);
}
template <class Fn>
void forEachStore(const BondStores& s, Fn&& fn) {
  std::apply([&](const auto&... store) { (fn(store), ...); }, s);
}

}  // namespace debond
