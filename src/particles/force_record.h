// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The force one interaction applies in a step, kept per interaction when
// several threads evaluate interactions and the particles gather their
// records afterwards in a fixed order.
#pragma once

#include "core/dim.h"

namespace debond {

/// Force that one interaction applies: fj on j, -fj on i; moments on each.
template <class D>
struct ForceRecordT {
  typename D::Vec fj;
  typename D::Spin mi;
  typename D::Spin mj;
};
using ForceRecord = ForceRecordT<Dim2>;
using ForceRecord3 = ForceRecordT<Dim3>;
static_assert(sizeof(ForceRecord) == 32);

}  // namespace debond
