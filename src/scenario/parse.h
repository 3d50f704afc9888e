// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The scenario parser: a TOML file (docs/scenarios.md), its includes and the
// command line's --set overrides, turned into a validated ScenarioDef in SI
// units. User mistakes never throw or assert: every problem found is
// returned as a Diagnostic with file, line, column and key path, and the
// scenario is returned only when there are none (DESIGN.md, "Errors"). The
// CLI prints formatDiagnostic lines and exits with code 2; `debond check`
// prints formatScenario, the resolved scenario that re-parses to the same def.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "scenario/scenario_def.h"

namespace debond {

/// One problem in a scenario. `file` is the path of the file it is in, or
/// "<command line>" for a --set override (then `line` is the override's
/// ordinal, 1-based). `line` and `column` are 1-based; 0 when unknown.
struct Diagnostic {
  std::string file;
  int line = 0, column = 0;
  std::string key;  ///< key path, e.g. "specimen.radius_min", "bonds.rule[1].model"
  std::string message;
};

/// The scenario, present only when `errors` is empty.
struct ParseResult {
  std::optional<ScenarioDef> scenario;
  std::vector<Diagnostic> errors;
};

/// How parseScenario may reach outside the one file.
struct ParseOptions {
  /// When false, any `include` is an error at its position (for reading
  /// untrusted text, such as a fuzzer's, without touching other files).
  bool allowIncludes = true;
};

/// Reads the scenario at `path`, merges its includes (the including file's
/// keys win), applies `overrides` ("a.b.c=value", the value a TOML value or
/// else a bare string; array elements as "bonds.rule[1].modulus=3e9"), and
/// validates the result. Never throws.
ParseResult parseScenario(const std::string& path, const std::vector<std::string>& overrides,
                          const ParseOptions& options = {});

/// "file:line:col: key: message" (the key part is left out when empty).
std::string formatDiagnostic(const Diagnostic& d);

/// The resolved scenario as TOML text, every key written out in SI units with
/// its unit in a comment; parsing it gives back the same ScenarioDef.
std::string formatScenario(const ScenarioDef& s);

}  // namespace debond
