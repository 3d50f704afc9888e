// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Thin wrappers around nlohmann::json for summary.json; see the header.
#include "io/json_summary.h"

#include <stdexcept>
#include <string>

#include "debond_git_version.h"  // generated at build time: DEBOND_GIT_HASH
#include "io/atomic_file.h"

#ifndef DEBOND_VERSION
#define DEBOND_VERSION "unknown"
#endif

namespace debond {

nlohmann::json makeSummary(std::string_view scenario) {
  nlohmann::json doc;
  doc["scenario"] = std::string(scenario);
  doc["code"] = {{"name", "debond"}, {"version", DEBOND_VERSION}, {"git", DEBOND_GIT_HASH}};
  doc["results"] = nlohmann::json::object();
  doc["performance"] = nlohmann::json::object();
  return doc;
}

void writeJsonFile(const std::filesystem::path& path, const nlohmann::json& doc, int indent) {
  // `replace` keeps dumping a string with invalid UTF-8 from throwing mid-run.
  std::string text = doc.dump(indent, ' ', false, nlohmann::json::error_handler_t::replace);
  text += '\n';
  writeFileAtomic(path, text);
}

nlohmann::json readJsonFile(const std::filesystem::path& path) {
  const std::string text = readFile(path);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::parse_error& e) {
    throw std::runtime_error("cannot parse JSON '" + path.string() + "': " + e.what());
  }
}

}  // namespace debond
