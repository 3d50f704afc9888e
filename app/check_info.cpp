// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// `debond check` (validate a scenario and print it resolved, running
// nothing) and `debond info` (summary of a finished run). check validates
// what run does before its first step: the parse, then the specimen built
// (packed, grouped, bonded, loaded) exactly as run builds it, so that what
// check accepts, run does not refuse.
#include <fmt/format.h>

#include <filesystem>

#include "app/commands.h"
#include "io/json_summary.h"
#include "scenario/parse.h"
#include "setup/build_world.h"

namespace debond {

int reportScenarioErrors(const ParseResult& parsed) {
  for (const auto& d : parsed.errors) fmt::print(stderr, "{}\n", formatDiagnostic(d));
  fmt::print(stderr, "debond: {} problem(s) in the scenario; nothing was run or written.\n",
             parsed.errors.size());
  return 2;
}

int checkCommand(const std::string& scenario, const std::vector<std::string>& overrides) {
  const ParseResult parsed = parseScenario(scenario, overrides);
  if (!parsed.scenario) {
    for (const auto& d : parsed.errors) fmt::print(stderr, "{}\n", formatDiagnostic(d));
    return 2;
  }
  const BuildResult built = buildWorld(*parsed.scenario);
  if (!built.errors.empty()) {
    for (const auto& e : built.errors) fmt::print(stderr, "{}\n", e);
    fmt::print(stderr, "debond: the scenario cannot be built ({} problem(s)).\n",
               built.errors.size());
    return 2;
  }
  const ScenarioDef& def = *parsed.scenario;
  fmt::print("{}", formatScenario(def));
  // What each density means; `run` prints every group's after packing.
  const bool random = def.specimen.kind == SpecimenDef::Kind::Random;
  for (const MaterialDef& m : def.materials) {
    if (m.bulkDensity > 0)
      fmt::print(stderr,
                 "material {}: bulk_density {:g} kg/m^3 is the packed assembly's; its discs get "
                 "bulk_density / (1 - the porosity of their group), measured after packing\n",
                 m.name, m.bulkDensity);
    else if (random)
      fmt::print(stderr,
                 "material {}: density {:g} kg/m^3 is the discs'; a packed group's bulk density "
                 "is density x (1 - its porosity), about {:g} kg/m^3 at the target porosity {:g}\n",
                 m.name, m.density, m.density * (1 - def.specimen.porosity), def.specimen.porosity);
    else
      fmt::print(stderr,
                 "material {}: density {:g} kg/m^3 is the discs'; a packed group's bulk density "
                 "is density x (1 - its porosity)\n",
                 m.name, m.density);
  }
  fmt::print(stderr, "{}: ok\n", scenario);
  return 0;
}

int infoCommand(const std::string& runDir) {
  const auto path = std::filesystem::path(runDir) / "summary.json";
  if (!std::filesystem::exists(path)) {
    fmt::print(stderr, "debond: {} has no summary.json (not a finished run folder)\n", runDir);
    return 2;
  }
  try {
    const auto s = readJsonFile(path);
    fmt::print("{}\n", s.dump(2));
  } catch (const std::exception& e) {
    fmt::print(stderr, "debond: {}\n", e.what());
    return 2;
  }
  return 0;
}

}  // namespace debond
