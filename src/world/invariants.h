// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The engine's structural invariants, checked after every neighbour-list
// rebuild in a build with DEBOND_ASSERTS (the sanitizer build): the tag map
// is the inverse of the tags, contacts are sorted unique pairs of valid
// indices, bond endpoints agree with their tags, wall contacts name real
// segments and particles, the time step is finite and positive. In other
// builds `checkInvariants` is an empty inline function.
#pragma once

#include "world/world.h"

namespace debond {

#if defined(DEBOND_ASSERTS)
/// Aborts with the broken invariant's name (a bug in debond, never bad input).
void checkInvariants(const World& w);
#else
inline void checkInvariants(const World&) {}
#endif

}  // namespace debond
