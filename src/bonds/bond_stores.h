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

template <class... M>
std::tuple<BondStore<M, BondState3>...> bondStores3Of(BondModelList<M...>);
/// The bond stores of the 3D engine, one per model of BondModels3.
using BondStores3 = decltype(bondStores3Of(BondModels3{}));

/// Calls fn(store) for each bond store.
/// Calls fn(store) for every store of a tuple of bond stores, in order.
template <class... S, class Fn>
void forEachStore(std::tuple<S...>& s, Fn&& fn) {
  std::apply([&](auto&... store) { (fn(store), ...); }, s);
}
template <class... S, class Fn>
void forEachStore(const std::tuple<S...>& s, Fn&& fn) {
  std::apply([&](const auto&... store) { (fn(store), ...); }, s);
}

}  // namespace debond
