// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// A bond rule whose model no law has cannot come from a scenario file (the
// parser refuses the name), but a ScenarioDef made in code can carry one: the
// build refuses it at the rule instead of installing some other law.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "scenario/parse.h"
#include "setup/build_world.h"

namespace debond {
namespace {

namespace fs = std::filesystem;

TEST(ScenarioBondModel, AModelNoLawHasIsRefusedAtItsRuleNotReplaced) {
  const fs::path file =
      fs::temp_directory_path() / ("debond_bond_model_" + std::to_string(::getpid()) + ".toml");
  std::ofstream(file) << R"(
[[material]]
name = "m"
contact_modulus = 1e9
[[group]]
name = "a"
material = "m"
[specimen]
kind = "square"
radius = 1e-6
region = { shape = "rectangle", min = [0, 0], max = [1e-5, 1e-5] }
[[bonds.rule]]
groups = ["a", "a"]
model = "softening_bond"
stiffness = 1e6
tensile_strength = 1e-3
shear_strength = 1e-3
max_plastic_disp = 1e-8
[stop]
steps = 1
)";
  const ParseResult parsed = parseScenario(file.string(), {});
  fs::remove(file);
  ASSERT_TRUE(parsed.scenario) << (parsed.errors.empty() ? "" : parsed.errors[0].message);
  ScenarioDef def = *parsed.scenario;
  ASSERT_EQ(def.bonds.size(), 1u);
  {
    const BuildResult built = buildWorld(def);
    ASSERT_TRUE(built.errors.empty()) << built.errors[0];
    std::size_t bonds = 0;
    forEachStore(built.world.bonds, [&](const auto& s) { bonds += s.size(); });
    EXPECT_GT(bonds, 0u);
  }
  def.bonds[0].model = "glue";
  const BuildResult built = buildWorld(def);
  ASSERT_EQ(built.errors.size(), 1u);
  EXPECT_NE(built.errors[0].find("unknown bond model 'glue'"), std::string::npos)
      << built.errors[0];
  EXPECT_NE(built.errors[0].find(":"), std::string::npos) << "names the rule's place";
}

}  // namespace
}  // namespace debond
