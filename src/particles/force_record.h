// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The force one interaction applies in a step, kept per interaction when
// several threads evaluate interactions and the particles gather their
// records afterwards in a fixed order.
#pragma once

#include "core/vec2.h"

namespace debond {

/// Force that one interaction applies: fj on j, -fj on i; moments on each.
struct ForceRecord {
  Vec2 fj;
  Real mi;
  Real mj;
};
static_assert(sizeof(ForceRecord) == 32);

}  // namespace debond
