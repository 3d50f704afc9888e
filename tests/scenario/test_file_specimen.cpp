// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// A saved specimen (specimen.kind = "file") brings its particles, groups,
// contact laws, bonds and thickness; the scenario gives the loading. The
// boundaries' group names can only be checked against the file, at set-up,
// and are reported at the boundary's `select` like any other mistake.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "scenario/parse.h"
#include "setup/build_world.h"

namespace debond {
namespace {

namespace fs = std::filesystem;

class ScenarioFileSpecimen : public ::testing::Test {
 protected:
  void SetUp() override {
    m_dir = fs::temp_directory_path() /
            ("debond_file_specimen_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(m_dir);
    // 10 um x 10 um of 1 um discs on a square lattice: 5 x 5 = 25 discs,
    // the lower 2 rows (centres at y = 1, 3 um) in group "a".
    const std::string lattice = write("lattice.toml", R"(
[world]
thickness = 3e-6
[[material]]
name = "m"
contact_modulus = 1e9
[[group]]
name = "a"
material = "m"
region = { shape = "rectangle", min = [0, 0], max = [1e-5, 4e-6] }
[[group]]
name = "b"
material = "m"
[specimen]
kind = "square"
radius = 1e-6
region = { shape = "rectangle", min = [0, 0], max = [1e-5, 1e-5] }
[stop]
steps = 1
)");
    const ParseResult parsed = parseScenario(lattice, {});
    ASSERT_TRUE(parsed.scenario) << (parsed.errors.empty() ? "" : parsed.errors[0].message);
    const BuildResult built = buildWorld(*parsed.scenario);
    ASSERT_TRUE(built.errors.empty()) << built.errors[0];
    std::ofstream(m_dir / "specimen.dbw", std::ios::binary) << built.specimen;
  }
  void TearDown() override {
    std::error_code ec;
    fs::remove_all(m_dir, ec);
  }
  std::string write(const std::string& name, const std::string& text) {
    std::ofstream(m_dir / name) << text;
    return (m_dir / name).string();
  }
  fs::path m_dir;
};

TEST_F(ScenarioFileSpecimen, TakesParticlesGroupsAndThicknessFromTheFile) {
  const std::string path = write("run.toml", R"([specimen]
kind = "file"
file = "specimen.dbw"
[[boundary]]
select = { groups = ["a"] }
fix = ["vx", "vy"]
[stop]
steps = 1
)");
  const ParseResult parsed = parseScenario(path, {});
  ASSERT_TRUE(parsed.scenario) << parsed.errors[0].message;
  const BuildResult built = buildWorld(*parsed.scenario);
  ASSERT_TRUE(built.errors.empty()) << built.errors[0];
  EXPECT_EQ(built.world.particles.size(), 25u);
  EXPECT_EQ(built.world.settings.thickness, 3e-6);
  EXPECT_EQ(built.world.groupNames, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(built.loading.held.size(), 10u);  // two rows of five
}

TEST_F(ScenarioFileSpecimen, BoundaryGroupNotInTheFileIsReportedAtTheBoundary) {
  const std::string path = write("run.toml", R"([specimen]
kind = "file"
file = "specimen.dbw"
[[boundary]]
select = { groups = ["c"] }
fix = ["vx"]
[stop]
steps = 1
)");
  const ParseResult parsed = parseScenario(path, {});
  ASSERT_TRUE(parsed.scenario) << parsed.errors[0].message;
  const BuildResult built = buildWorld(*parsed.scenario);
  ASSERT_EQ(built.errors.size(), 1u);
  EXPECT_TRUE(built.errors[0].starts_with(path + ":5:")) << built.errors[0];
  EXPECT_NE(built.errors[0].find("boundary[0].select: group 'c' is not a group of the saved "
                                 "specimen (its groups: 'a', 'b')"),
            std::string::npos)
      << built.errors[0];
}

}  // namespace
}  // namespace debond
