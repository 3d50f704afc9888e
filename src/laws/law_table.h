// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The compile-time list of bond models (DESIGN.md, "Dispatch once per group": once per
// group, never once per contact). Code that must handle every model, such as
// the bond stores, the scenario keys or the checkpoint, iterates this list
// with forEachBondModel; code that reads a scenario key maps it to a model
// with visitBondModel. Adding a model is one include and one entry in
// BondModels below.
#pragma once

#include <concepts>
#include <cstddef>
#include <string_view>
#include <variant>

#include "core/dim.h"
#include "laws/bond_common.h"
#include "laws/contact_bond.h"
#include "laws/contact_bond3.h"
#include "laws/parallel_bond.h"
#include "laws/parallel_bond3.h"
#include "laws/softening_bond.h"
#include "laws/softening_bond3.h"

namespace debond {

/// Empty value that carries a bond model type: `typename decltype(tag)::Model`.
template <class M>
struct BondModelTag {
  using Model = M;
};

/// A compile-time list of bond models. The engine uses BondModels below; a
/// test may make a longer one (with a law of its own) for the templates that
/// take a list, such as the scenario's bond keys (scenario/bond_keys.h).
template <class... M>
struct BondModelList {
  /// The parameters of one of the models.
  using Params = std::variant<typename M::Params...>;
  static constexpr std::size_t kSize = sizeof...(M);
  /// Calls f(BondModelTag<M>{}) for every model, in the list's order.
  template <class F>
  static constexpr void forEach(F&& f) {
    (f(BondModelTag<M>{}), ...);
  }
  /// Every model's kName differs from the others'.
  static constexpr bool namesUnique() {
    const std::string_view names[] = {M::kName...};
    for (std::size_t i = 0; i < kSize; ++i)
      for (std::size_t j = i + 1; j < kSize; ++j)
        if (names[i] == names[j]) return false;
    return true;
  }
};

/// The bond models, in this fixed order: adding a model is one line here.
using BondModels = BondModelList<ContactBond, ParallelBond, SofteningBond>;

/// Parameters of one of the models of BondModels.
using BondParams = BondModels::Params;

/// Calls f(BondModelTag<M>{}) for every bond model, in this fixed order.
template <class F>
constexpr void forEachBondModel(F&& f) {
  BondModels::forEach(f);
}

inline constexpr std::size_t kBondModelCount = BondModels::kSize;

/// Calls f(BondModelTag<M>{}) for the model whose kName is `name`; returns
/// false when no model has that name. For scenario parsing, not for the step.
template <class F>
constexpr bool visitBondModel(std::string_view name, F&& f) {
  bool found = false;
  forEachBondModel([&](auto tag) {
    if (!found && decltype(tag)::Model::kName == name) {
      found = true;
      f(tag);
    }
  });
  return found;
}

/// Besides BondModel, every model reports its rotational stiffness for the
/// rotational time-step estimate (docs/models.md section 2).
template <class M>
concept RotationalStiffness = requires(const typename M::Coeffs& c) {
  { M::rotStiffness(c) } -> std::convertible_to<Real>;
};

template <class... M>
constexpr bool allModels(BondModelList<M...>*) {
  return ((BondModel<M> && RotationalStiffness<M>)&&...);
}
static_assert(allModels(static_cast<BondModels*>(nullptr)));

/// Scenario keys must be unique.
static_assert(BondModels::namesUnique());

/// The 3D bond models, in the order of BondModels: the same names and the
/// same Params (so the same scenario keys), 3D coefficients and step.
using BondModels3 = BondModelList<ContactBond3, ParallelBond3, SofteningBond3>;

template <class... M>
constexpr bool allModels3(BondModelList<M...>*) {
  return (BondModel3<M> && ...);
}
static_assert(allModels3(static_cast<BondModels3*>(nullptr)));
static_assert(BondModels3::namesUnique());

/// Model k of BondModels3 pairs with model k of BondModels: same kName and Params.
template <class... M2, class... M3>
constexpr bool sameModels(BondModelList<M2...>*, BondModelList<M3...>*) {
  if constexpr (sizeof...(M2) != sizeof...(M3)) {
    return false;
  } else {
    return ((M2::kName == M3::kName && std::same_as<typename M2::Params, typename M3::Params> &&
             M2::kReplacesContact == M3::kReplacesContact) &&
            ...);
  }
}
static_assert(sameModels(static_cast<BondModels*>(nullptr), static_cast<BondModels3*>(nullptr)));

/// The bond models of a dimension: BondModelsOf<Dim2> or BondModelsOf<Dim3>.
template <class D>
struct BondModelsFor;
template <>
struct BondModelsFor<Dim2> {
  using type = BondModels;
};
template <>
struct BondModelsFor<Dim3> {
  using type = BondModels3;
};
template <class D>
using BondModelsOf = typename BondModelsFor<D>::type;

}  // namespace debond
