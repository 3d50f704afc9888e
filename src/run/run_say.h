// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// How a run driver talks (run/run_driver.h, dcb/dcb_driver.h): report lines
// to hooks.out, problems to hooks.err and into the outcome (without the
// program's "debond: " prefix), warnings to hooks.err only.
#pragma once

#include <fmt/format.h>

#include <string>
#include <string_view>
#include <utility>

#include "run/run_driver.h"
#include "scenario/parse.h"

namespace debond {

struct Say {
  const RunHooks& hooks;
  RunOutcome& outcome;

  template <class... A>
  void out(fmt::format_string<A...> f, A&&... a) {
    if (hooks.out) fmt::print(hooks.out, f, std::forward<A>(a)...);
  }
  void problem(const std::string& line) {
    if (hooks.err) fmt::print(hooks.err, "{}\n", line);
    constexpr std::string_view prefix = "debond: ";
    outcome.messages.push_back(line.starts_with(prefix) ? line.substr(prefix.size()) : line);
  }
  void warn(const std::string& line) {
    if (hooks.err) fmt::print(hooks.err, "{}\n", line);
  }
  /// A failed parse's diagnostics (file:line:column: key: message).
  RunOutcome scenarioErrors(const ParseResult& parsed) {
    for (const auto& d : parsed.errors) problem(formatDiagnostic(d));
    if (hooks.err)
      fmt::print(hooks.err, "debond: {} problem(s) in the scenario; nothing was run or written.\n",
                 parsed.errors.size());
    return outcome.fail(2);
  }
};

}  // namespace debond
