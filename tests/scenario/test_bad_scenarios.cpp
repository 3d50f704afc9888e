// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Malformed scenarios (tests/scenario/bad/*.toml), one mistake each, marked
// "# <-" in the file. Each must produce exactly the expected number of
// diagnostics (one, unless noted), one of which has the expected file, line,
// key path and message fragment; and parseScenario must return no scenario.
// Most files include bad/common/base.toml, a valid scenario, so that the one
// mistake is all there is. The files of kBuildCases parse, but building their
// specimen (as run and check do) fails: set-up's errors must name the file,
// line and key just as the parser's do.
#include <gtest/gtest.h>

#include <filesystem>

#include "scenario/parse.h"
#include "setup/build_world.h"

namespace debond {
namespace {

const std::string kBadDir = std::string(DEBOND_SCENARIO_TEST_DIR) + "/bad/";

struct BadCase {
  const char* file;              ///< under bad/, without ".toml"
  int line;                      ///< expected line of the diagnostic
  const char* key;               ///< expected key path ("" for syntax errors)
  const char* fragment;          ///< expected part of the message
  const char* inFile = nullptr;  ///< file the diagnostic is in, if not `file` (under bad/)
  std::size_t count = 1;         ///< number of diagnostics expected
};

void PrintTo(const BadCase& c, std::ostream* os) { *os << c.file; }

const BadCase kCases[] = {
    {"syntax_error", 4, "", "Error while parsing"},
    {"unknown_key_suggest", 4, "specimen.radius_mn",
     "unknown key 'radius_mn' in [specimen]; did you mean 'radius_min'?"},
    {"unknown_table", 3, "specimn", "at the top level; did you mean 'specimen'?"},
    {"wrong_type_bool", 4, "world.thickness", "expected a length"},
    {"unit_wrong_dimension", 4, "specimen.radius_min",
     "'3 GPa' is a pressure, but this key takes a length (m)"},
    {"unit_unknown", 4, "specimen.radius_max", "unknown unit 'furlong'"},
    {"negative_radius", 4, "specimen.radius_min", "must be > 0"},
    {"porosity_range", 4, "specimen.porosity", "must be in [0.05, 0.4], got 0.6"},
    {"friction_too_high", 5, "material[0].friction", "must be in [0, 10], got 12"},
    {"friction_negative", 5, "wall[0].friction", "must be in [0, 10], got -0.1"},
    {"rmin_above_rmax", 4, "specimen.radius_min", "is larger than radius_max"},
    {"local_damping", 4, "world.damping.local", "must be in [0, 1)"},
    {"safety_zero", 4, "world.time_step.safety", "must be in (0, 1]"},
    {"thickness_zero", 4, "world.thickness", "must be > 0"},
    {"density_negative", 5, "material[0].density", "must be > 0"},
    {"density_and_bulk_density", 6, "material[0].bulk_density",
     "give 'density' (of the discs) or 'bulk_density' (of the packed assembly), not both"},
    {"unknown_model", 5, "bonds.rule[0].model",
     "'glue_bond' is not one of 'contact_bond', 'parallel_bond' or 'softening_bond'"},
    {"rule_unknown_group", 4, "bonds.rule[0].groups[1]",
     "unknown group 'matrx'; did you mean 'matrix'?"},
    {"group_unknown_material", 5, "group[1].material",
     "unknown material 'glas'; did you mean 'glass'?"},
    {"wall_one_point", 5, "wall[0].points", "needs at least 2 points"},
    {"wall_repeated_point", 4, "wall[0].points[1]", "repeats the point before it"},
    {"blade_travel_short", 7, "stop.displacement", "exceeds blade.travel"},
    {"velocity_table_order", 6, "wall[0].velocity_table[2]", "does not follow the time before it"},
    {"servo_no_gain", 6, "wall[0].servo.gain", "missing required key 'gain'"},
    {"velocity_table_unfixed", 6, "boundary[0].velocity_table", "a component that is not fixed"},
    {"wall_name_space", 4, "wall[0].name", "must be letters, digits, '_' or '-'"},
    {"loading_unknown_wall", 8, "loading.source", "names unknown wall 'tpo' (defined: top)"},
    {"loading_bad_source", 4, "loading.source", "must be \"blade\", \"wall:<name>\" or"},
    {"blade_style", 4, "blade.style", "'diagonal' is not one of 'vertical' or 'inclined'"},
    {"missing_kind", 9, "specimen.kind", "missing required key 'kind' in [specimen]"},
    {"stop_no_condition", 3, "stop", "[stop] has no condition"},
    {"stop_missing", 1, "stop", "missing [stop]"},
    {"include_missing", 3, "include", "include file 'common/no_such_file.toml' does not exist"},
    {"include_cycle", 2, "include", "include cycle: ", "common/cycle_b.toml"},
    {"include_not_string", 1, "include[1]", "expected a file name (string), got an integer"},
    {"model_key_elsewhere", 9, "bonds.rule[0].fracture_energy",
     "does not apply to model 'parallel_bond' (it is a key of softening_bond)"},
    {"softening_no_strength", 3, "bonds.rule[0].tensile_strength",
     "missing 'tensile_strength' (N) or 'tensile_stress' (Pa)"},
    {"modulus_and_stiffness", 7, "bonds.rule[0].stiffness", "not both"},
    {"strength_as_stress", 7, "bonds.rule[0].tensile_strength",
     "takes a force (N): use N, mN, uN or kN; for a stress use 'tensile_stress'"},
    {"stiffness_per_area", 6, "bonds.rule[0].stiffness", "takes a stiffness per area (Pa/m)"},
    {"friction_angle_no_cohesion", 9, "bonds.rule[0].friction_angle_deg", "needs 'cohesion'"},
    {"duplicate_rule", 11, "bonds.rule[1].groups", "is already given at"},
    {"fix_unknown", 5, "boundary[0].fix[1]", "'vz' is not one of 'vx', 'vy' or 'spin'"},
    {"velocity_not_fixed", 6, "boundary[0].velocity", "component that is not fixed"},
    {"table_not_array", 3, "boundary", "expected an array of tables ([[boundary]])"},
    {"duplicate_material", 8, "material[2].name", "material 'epoxy' is already defined at"},
    {"two_rest_groups", 4, "group[2].name", "only one group may take the rest"},
    {"no_material", 3, "group[0].material", "unknown material 'glass' (no material is defined)",
     nullptr, 2},
    {"rectangle_inverted", 4, "specimen.region.max", "must be above and to the right of min"},
    {"region_key_elsewhere", 5, "group[1].region.center",
     "key 'center' does not apply to shape 'rectangle'"},
    {"unknown_shape", 4, "specimen.region.shape", "'circle' is not one of"},
    {"rule_region_inverted", 10, "bonds.rule[0].region.max",
     "must be above and to the right of min"},
    {"semi_axes_zero", 5, "group[1].region.semi_axes", "must both be > 0"},
    {"half_unknown", 5, "group[1].region.half", "'left' is not one of 'upper' or 'lower'"},
    {"difference_one_part", 4, "specimen.region.parts", "a difference needs at least 2 parts"},
    {"kind_key_elsewhere", 6, "specimen.porosity", "does not apply to specimen kind 'square'"},
    {"specimen_file_missing", 3, "specimen.file", "does not exist"},
    {"file_specimen_thickness", 4, "world.thickness",
     "key 'world.thickness' has no effect with specimen.kind = \"file\": the saved specimen fixes "
     "it"},
    {"file_specimen_material", 5, "material",
     "key 'material' has no effect with specimen.kind = \"file\": the saved specimen fixes it"},
    {"file_specimen_bonds", 5, "bonds", "key 'bonds' has no effect with specimen.kind = \"file\""},
    {"seed_float", 4, "specimen.seed", "expected an integer, got a float"},
    {"steps_negative", 4, "stop.steps", "must be >= 0, got -1"},
    {"angle_range", 4, "blade.face_angle_deg", "must be in [0, 90), got 95"},
    {"name_with_slash", 2, "name", "must be a plain folder name"},
    {"vector_length", 4, "world.gravity", "expected [x, y]"},
    {"number_as_string", 4, "specimen.porosity", "write the number without quotes"},
    {"porosity_unreachable", 4, "specimen.porosity", "must be in [0.05, 0.4], got 0.45"},
    {"specimen_file_empty", 3, "specimen.file", "specimen.file is empty"},
    {"wall_rectangle_tilted_3d", 22, "wall[0].half_a", "is not perpendicular to the normal"},
    {"shape_2d_in_3d", 15, "specimen.region.shape", "shape 'ellipse' is a 2D shape"},
};

// Parse, then fail to build; `key` and `fragment` are looked for in the message.
const BadCase kBuildCases[] = {
    {"group_region_empty", 10, "group[0].region",
     "group 'fibre' holds no particles: no particle centre lies in its region"},
    {"boundary_selects_nothing", 18, "boundary[0].select", "boundary 'grip' selects no particles"},
    {"specimen_region_empty", 13, "specimen.region", "the specimen region holds no particles"},
    {"specimen_file_crafted", 5, "specimen.file", "common/crafted.dbw"},
    {"region_in_metres", 11, "specimen",
     "about 1.4e+16 particles, more than the limit of 20 million: the region is 400 m x 200 m and "
     "the smallest disc radius 1e-06 m; the region looks written in metres: did you mean um"},
    {"lattice_too_fine", 11, "specimen",
     "about 2.5e+07 particles, more than the limit of 20 million: the region is 0.01 m x 0.01 m "
     "and the smallest disc radius 1e-06 m; use larger discs or a smaller region"},
};

class ScenarioBadFile : public ::testing::TestWithParam<BadCase> {};

TEST_P(ScenarioBadFile, ReportsTheMistakeWhereItIs) {
  const BadCase& c = GetParam();
  const std::string path = kBadDir + c.file + ".toml";
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  const ParseResult r = parseScenario(path, {});
  EXPECT_FALSE(r.scenario.has_value());
  std::string all;
  for (const Diagnostic& d : r.errors) all += "  " + formatDiagnostic(d) + "\n";
  EXPECT_EQ(r.errors.size(), c.count) << all;
  const std::string expectedFile =
      kBadDir + (c.inFile ? c.inFile : (std::string(c.file) + ".toml"));
  const bool found = std::any_of(r.errors.begin(), r.errors.end(), [&](const Diagnostic& d) {
    return std::filesystem::path(d.file).lexically_normal() ==
               std::filesystem::path(expectedFile).lexically_normal() &&
           d.line == c.line && d.column > 0 && d.key == c.key &&
           d.message.find(c.fragment) != std::string::npos;
  });
  EXPECT_TRUE(found) << "expected " << expectedFile << ":" << c.line << ": " << c.key << ": ..."
                     << c.fragment << "...\ngot:\n"
                     << all;
}

INSTANTIATE_TEST_SUITE_P(All, ScenarioBadFile, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<BadCase>& info) {
                           return std::string(info.param.file);
                         });

class ScenarioBadBuild : public ::testing::TestWithParam<BadCase> {};

TEST_P(ScenarioBadBuild, ReportsTheMistakeWhereItIs) {
  const BadCase& c = GetParam();
  const std::string path = kBadDir + c.file + ".toml";
  ASSERT_TRUE(std::filesystem::exists(path)) << path;
  const ParseResult r = parseScenario(path, {});
  ASSERT_TRUE(r.scenario.has_value()) << "expected to parse";
  const BuildResult built = buildWorld(*r.scenario);
  std::string all;
  for (const std::string& e : built.errors) all += "  " + e + "\n";
  EXPECT_EQ(built.errors.size(), c.count) << all;
  // "file:line:column: key: message", as the parser writes its diagnostics.
  const std::string where = path + ":" + std::to_string(c.line) + ":";
  const bool found =
      std::any_of(built.errors.begin(), built.errors.end(), [&](const std::string& e) {
        const std::size_t key = e.find(": " + std::string(c.key) + ": ");
        return e.starts_with(where) && key != std::string::npos && key > where.size() &&
               e.find(c.fragment, key) != std::string::npos;
      });
  EXPECT_TRUE(found) << "expected " << where << "<column>: " << c.key << ": ..." << c.fragment
                     << "...\ngot:\n"
                     << all;
}

INSTANTIATE_TEST_SUITE_P(All, ScenarioBadBuild, ::testing::ValuesIn(kBuildCases),
                         [](const ::testing::TestParamInfo<BadCase>& info) {
                           return std::string(info.param.file);
                         });

TEST(ScenarioBadFiles, EveryFileHasACase) {
  // A bad file without a row in the table would test nothing.
  for (const auto& entry : std::filesystem::directory_iterator(kBadDir)) {
    if (entry.path().extension() != ".toml") continue;
    const std::string stem = entry.path().stem().string();
    const auto named = [&](const BadCase& c) { return stem == c.file; };
    const bool listed = std::any_of(std::begin(kCases), std::end(kCases), named) ||
                        std::any_of(std::begin(kBuildCases), std::end(kBuildCases), named);
    EXPECT_TRUE(listed) << stem;
  }
}

}  // namespace
}  // namespace debond
