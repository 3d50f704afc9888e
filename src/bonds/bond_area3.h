// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The area a 3D bond stands for, one definition for the set-up (the
// microbond's interface coverage) and the reports (tractions, the debonded
// fraction).
#pragma once

#include <algorithm>
#include <type_traits>

#include "laws/contact_bond3.h"
#include "laws/parallel_bond3.h"
#include "laws/softening_bond3.h"

namespace debond {

/// The area a 3D bond stands for (unit: m^2): the softening bond's own A =
/// pi ((Ri + Rj) / 2)^2; the parallel bond's cross-section pi Rb^2 (from its
/// bending and normal springs, Rb^2 = 4 kBend / kn); the contact bond, which
/// has no area of its own, pi min(Ri, Rj)^2 (the area of its modulus form).
template <class M>
Real bondArea3(const typename M::Coeffs& c, Real ri, Real rj) {
  if constexpr (std::is_same_v<M, SofteningBond3>) {
    return c.area;
  } else if constexpr (std::is_same_v<M, ParallelBond3>) {
    return c.kn > 0 ? 4 * kPi * c.kBend / c.kn : 0;
  } else {
    static_assert(std::is_same_v<M, ContactBond3>, "bondArea3: a bond model without an area");
    const Real r = std::min(ri, rj);
    return kPi * r * r;
  }
}

}  // namespace debond
