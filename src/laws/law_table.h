// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The compile-time list of bond models (DESIGN.md, "Dispatch once per group": once per
// group, never once per contact). Code that must handle every model, such as
// the bond stores, the scenario keys or the checkpoint, iterates this list
// with forEachBondModel; code that reads a scenario key maps it to a model
// with visitBondModel. Adding a model is one include and one line below.
#pragma once

#include <concepts>
#include <cstddef>
#include <string_view>

#include "laws/bond_common.h"
#include "laws/contact_bond.h"
#include "laws/parallel_bond.h"
#include "laws/softening_bond.h"

namespace debond {

/// Empty value that carries a bond model type: `typename decltype(tag)::Model`.
template <class M>
struct BondModelTag {
  using Model = M;
};

/// Calls f(BondModelTag<M>{}) for every bond model, in this fixed order.
template <class F>
constexpr void forEachBondModel(F&& f) {
  f(BondModelTag<ContactBond>{});
  f(BondModelTag<ParallelBond>{});
  f(BondModelTag<SofteningBond>{});
}

inline constexpr std::size_t kBondModelCount = 3;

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

static_assert(BondModel<ContactBond> && RotationalStiffness<ContactBond>);
static_assert(BondModel<ParallelBond> && RotationalStiffness<ParallelBond>);
static_assert(BondModel<SofteningBond> && RotationalStiffness<SofteningBond>);

/// Scenario keys must be unique.
static_assert(ContactBond::kName != ParallelBond::kName &&
              ContactBond::kName != SofteningBond::kName &&
              ParallelBond::kName != SofteningBond::kName);

}  // namespace debond
