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

/// One store per model of laws/law_table.h, in its order.
template <class... M>
std::tuple<BondStore<M>...> bondStoresOf(BondModelList<M...>);
using BondStores = decltype(bondStoresOf(BondModels{}));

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
