// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// DEBOND_ASSERT(cond, message): an invariant of the engine (an index in range,
// a list sorted, a count consistent). Checked when the build defines
// DEBOND_ASSERTS (the sanitizer build does, `-DDEBOND_ASSERTS=ON` asks for it
// in any build); otherwise it compiles to nothing, so the stepping loop pays
// nothing in a Release build. A failed check prints the condition, the
// message and the source position, then aborts: it is a bug in debond, not
// bad input (bad input is refused with a message long before the step).
#pragma once

#if defined(DEBOND_ASSERTS)
#include <cstdio>
#include <cstdlib>

namespace debond::detail {
[[noreturn]] inline void assertFailed(const char* cond, const char* message, const char* file,
                                      int line) {
  std::fprintf(stderr, "debond: internal check failed: %s (%s) at %s:%d\n", cond, message, file,
               line);
  std::abort();
}
}  // namespace debond::detail

#define DEBOND_ASSERT(cond, message)                                                 \
  do {                                                                               \
    if (!(cond)) ::debond::detail::assertFailed(#cond, message, __FILE__, __LINE__); \
  } while (false)
#else
#define DEBOND_ASSERT(cond, message) \
  do {                               \
    (void)sizeof(cond);              \
  } while (false)
#endif
