// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// summary.json of a run (docs/virtual-tests.md section 7): the scenario, the code
// version, the measured results and the performance figures. The callers
// build an nlohmann::json; this file only starts it with the fixed part
// (code name and version, sections) and writes it atomically. Doubles are
// printed by nlohmann's shortest round-trip formatter; NaN and infinity are
// not JSON and come out as null.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string_view>

namespace debond {

/// A summary with the fixed fields filled in:
/// `{"scenario": scenario, "code": {"name": "debond", "version": ...},
///   "results": {}, "performance": {}}`.
nlohmann::json makeSummary(std::string_view scenario);

/// Write `doc` to `path` atomically (writeFileAtomic), indented by `indent`
/// spaces (-1: one line), with a final newline. Throws std::runtime_error.
void writeJsonFile(const std::filesystem::path& path, const nlohmann::json& doc, int indent = 2);

/// Parse a JSON file. Throws std::runtime_error (with the path) on a missing
/// file or a parse error.
nlohmann::json readJsonFile(const std::filesystem::path& path);

}  // namespace debond
