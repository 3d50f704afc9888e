// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Internal to the parser: the TOML tree of a scenario before validation. It
// reads the top file, resolves `include = [...]` (paths relative to the
// including file, nested, cycles reported), merges the included trees under
// the including one, and applies the --set overrides. Every node keeps the
// file, line and column it came from (toml++ keeps a node's source when it
// is moved, which is all the merge does), so that later diagnostics point at
// the right file.
//
// Merge rules (docs/scenarios.md): the including file wins over its
// includes, a later include over an earlier one. Tables merge key by key,
// recursively, except inline tables and regions (tables with a `shape`),
// which are values and replaced whole. Arrays of tables ([[material]], [[bonds.rule]], ...) are
// joined, included entries first; an entry with the same identity as one of
// the including file (the same `name`, or for bond rules the same pair of
// `groups`) is merged into it instead. Any other value is replaced whole.
#pragma once

#include <toml++/toml.h>

#include <optional>
#include <string>
#include <vector>

#include "scenario/reader.h"

namespace debond {

/// The file name that --set overrides are reported against.
inline constexpr const char* kCommandLine = "<command line>";

/// The merged tree of `path` and its includes; nullopt when the top file
/// cannot be read or is not valid TOML (the reason is in `sink`). Problems in
/// included files are reported and that include is skipped. With
/// `allowIncludes` false every include is reported and none is read.
std::optional<toml::table> loadScenarioTree(const std::string& path, DiagnosticSink& sink,
                                            bool allowIncludes = true);

/// Applies "a.b[1].c=value" overrides in order (a later one wins); malformed
/// ones are reported against "<command line>", line = the override's ordinal.
void applyOverrides(toml::table& root, const std::vector<std::string>& overrides,
                    DiagnosticSink& sink);

}  // namespace debond
