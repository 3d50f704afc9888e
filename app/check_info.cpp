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
#include "run/run_driver.h"
#include "scenario/parse.h"
#include "setup/build_world.h"
#include "setup/build_world3.h"
#include "world/world_file.h"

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
  const ScenarioDef& def = *parsed.scenario;
  // The world of the scenario's dimension, built as `run` builds it.
  const std::vector<std::string> errors =
      def.dimension == 3 ? buildWorld3(def).errors : buildWorld(def).errors;
  if (!errors.empty()) {
    for (const auto& e : errors) fmt::print(stderr, "{}\n", e);
    fmt::print(stderr, "debond: the scenario cannot be built ({} problem(s)).\n", errors.size());
    return 2;
  }
  fmt::print("{}", formatScenario(def));
  // What each density means; `run` prints every group's after packing.
  const bool random = def.specimen.kind == SpecimenDef::Kind::Random;
  const char* const bodies = def.dimension == 3 ? "spheres" : "discs";
  for (const MaterialDef& m : def.materials) {
    if (m.bulkDensity > 0)
      fmt::print(stderr,
                 "material {}: bulk_density {:g} kg/m^3 is the packed assembly's; its {} get "
                 "bulk_density / (1 - the porosity of their group), measured after packing\n",
                 m.name, m.bulkDensity, bodies);
    else if (random)
      fmt::print(stderr,
                 "material {}: density {:g} kg/m^3 is the {}'; a packed group's bulk density "
                 "is density x (1 - its porosity), about {:g} kg/m^3 at the target porosity {:g}\n",
                 m.name, m.density, bodies, m.density * (1 - def.specimen.porosity),
                 def.specimen.porosity);
    else
      fmt::print(stderr,
                 "material {}: density {:g} kg/m^3 is the {}'; a packed group's bulk density "
                 "is density x (1 - its porosity)\n",
                 m.name, m.density, bodies);
  }
  fmt::print(stderr, "{}: ok\n", scenario);
  return 0;
}

namespace {

/// The counts of a world of either dimension, as JSON.
template <class W>
nlohmann::json worldCounts(const W& w, int dimension) {
  nlohmann::json j;
  j["dimension"] = dimension;
  j["particles"] = w.particles.size();
  std::vector<std::size_t> perGroup(w.groupNames.size(), 0);
  for (std::size_t p = 0; p < w.particles.size(); ++p)
    if (w.particles.group[p] >= 0 && std::size_t(w.particles.group[p]) < perGroup.size())
      ++perGroup[std::size_t(w.particles.group[p])];
  for (std::size_t g = 0; g < perGroup.size(); ++g) j["groups"][w.groupNames[g]] = perGroup[g];
  for (std::size_t k = 0; k < w.bondKindNames.size(); ++k)
    for (int s = 0; s < 3; ++s)
      j["bonds"][w.bondKindNames[k]][s == 0   ? "intact"
                                     : s == 1 ? "yielded"
                                              : "broken"] =
          k < w.bondCounts.byKind.size() ? w.bondCounts.byKind[k][std::size_t(s)] : 0;
  j["walls"] = nlohmann::json::array();
  for (const auto& wall : w.walls) j["walls"].push_back(wall.name);
  j["steps"] = w.stepCount;
  j["time_s"] = w.time;
  return j;
}

/// `debond info FILE.dbw`: what a world file (a specimen, a checkpoint, a
/// final state) holds.
int worldFileInfo(const std::filesystem::path& path) {
  nlohmann::json j;
  std::string err;
  if (isSphereWorldFile(path)) {
    World3 w;
    err = loadWorld(path, w);
    if (err.empty()) {
      restoreDerived(w);
      j = worldCounts(w, 3);
    }
  } else {
    World w;
    err = loadWorld(path, w);
    if (err.empty()) {
      restoreDerived(w);
      j = worldCounts(w, 2);
    }
  }
  if (!err.empty()) {
    fmt::print(stderr, "debond: {}\n", err);
    return 2;
  }
  j["file"] = path.string();
  fmt::print("{}\n", j.dump(2));
  return 0;
}

}  // namespace

int infoCommand(const std::string& runDir) {
  if (std::filesystem::is_regular_file(runDir)) return worldFileInfo(runDir);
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
