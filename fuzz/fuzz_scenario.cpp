// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// libFuzzer target over the scenario parser: each input is the text of a
// scenario file. It is written to a private temporary folder and parsed with
// includes refused, so that no input reads another file. A scenario that
// parses must format to text that parses back to the same ScenarioDef; any
// crash, sanitizer report or round-trip mismatch is a finding.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "scenario/parse.h"

namespace {

namespace fs = std::filesystem;

const fs::path& scratchDir() {
  static const fs::path dir = [] {
    std::string templ = (fs::temp_directory_path() / "debond_fuzz_XXXXXX").string();
    if (!::mkdtemp(templ.data())) std::abort();
    return fs::path(templ);
  }();
  return dir;
}

void writeFile(const fs::path& path, const char* data, std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(data, static_cast<std::streamsize>(size));
  if (!out) std::abort();  // the scratch folder must be writable
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fs::path input = scratchDir() / "input.toml";
  writeFile(input, reinterpret_cast<const char*>(data), size);
  debond::ParseOptions options;
  options.allowIncludes = false;
  const debond::ParseResult parsed = debond::parseScenario(input.string(), {}, options);
  for (const debond::Diagnostic& d : parsed.errors) (void)debond::formatDiagnostic(d);
  if (!parsed.scenario) {
    if (parsed.errors.empty()) std::abort();  // refused without saying why
    return 0;
  }
  const std::string text = debond::formatScenario(*parsed.scenario);
  const fs::path formatted = scratchDir() / "formatted.toml";
  writeFile(formatted, text.data(), text.size());
  const debond::ParseResult again = debond::parseScenario(formatted.string(), {}, options);
  if (!again.scenario) {
    std::fprintf(stderr, "formatted scenario does not parse:\n%s\n", text.c_str());
    for (const debond::Diagnostic& d : again.errors)
      std::fprintf(stderr, "  %s\n", debond::formatDiagnostic(d).c_str());
    std::abort();
  }
  debond::ScenarioDef back = *again.scenario;
  back.file = parsed.scenario->file;  // the one field that names where the text was read from
  if (!(back == *parsed.scenario)) {
    std::fprintf(stderr, "formatted scenario parses to another def:\n%s\n", text.c_str());
    std::abort();
  }
  return 0;
}
