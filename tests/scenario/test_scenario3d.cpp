// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// 3D scenarios (world.dimension = 3): a full file lands in ScenarioDef's 3D
// fields in SI units, formatScenario's text reads back to the same def, and
// each mistake of a 3D file (or a 3D key in a 2D one) is refused at its
// file and line, naming its key.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "scenario/parse.h"

namespace debond {
namespace {

namespace fs = std::filesystem;

const std::string kGoodDir = std::string(DEBOND_SCENARIO_TEST_DIR) + "/good/";

std::string allErrors(const ParseResult& r) {
  std::string out;
  for (const Diagnostic& d : r.errors) out += "  " + formatDiagnostic(d) + "\n";
  return out;
}

/// A scratch file under the temp folder, removed at the end of the test.
class ScratchFile {
 public:
  explicit ScratchFile(const std::string& text) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    m_path = fs::temp_directory_path() / ("debond_scenario3d_" + std::to_string(::getpid()) + "_" +
                                          info->name() + "_" + std::to_string(s_count++) + ".toml");
    std::ofstream(m_path) << text;
  }
  ~ScratchFile() {
    std::error_code ec;
    fs::remove(m_path, ec);
  }
  std::string path() const { return m_path.string(); }

 private:
  static inline int s_count = 0;
  fs::path m_path;
};

ScenarioDef parseGood(const std::string& name) {
  const ParseResult r = parseScenario(kGoodDir + name, {});
  EXPECT_TRUE(r.errors.empty()) << allErrors(r);
  return r.scenario.value_or(ScenarioDef{});
}

void expectRoundTrip(const ScenarioDef& s) {
  const std::string text = formatScenario(s);
  ScratchFile file(text);
  const ParseResult again = parseScenario(file.path(), {});
  ASSERT_TRUE(again.errors.empty()) << allErrors(again) << text;
  ScenarioDef back = *again.scenario;
  back.file = s.file;  // the only field that names where the text was read from
  EXPECT_TRUE(back == s) << text << "\n---- re-formatted:\n" << formatScenario(back);
  EXPECT_EQ(formatScenario(back), text);
}

// A small valid 3D scenario; `extra` is appended (later sections), and each
// {from, to} pair of `edits` replaces a line of it.
const std::string kBase3 =
    "[world]\n"
    "dimension = 3\n"
    "[[material]]\n"
    "name = \"m\"\n"
    "contact_modulus = 1e9\n"
    "[[group]]\n"
    "name = \"all\"\n"
    "material = \"m\"\n"
    "[specimen]\n"
    "kind = \"fcc\"\n"
    "radius = \"1 um\"\n"
    "region = { shape = \"box\", min = [0, 0, 0], max = [\"10 um\", \"10 um\", \"10 um\"] }\n"
    "[stop]\n"
    "steps = 1\n";

// The same in 2D.
const std::string kBase2 =
    "[[material]]\n"
    "name = \"m\"\n"
    "contact_modulus = 1e9\n"
    "[[group]]\n"
    "name = \"all\"\n"
    "material = \"m\"\n"
    "[specimen]\n"
    "kind = \"square\"\n"
    "radius = \"1 um\"\n"
    "region = { shape = \"rectangle\", min = [0, 0], max = [\"10 um\", \"10 um\"] }\n"
    "[stop]\n"
    "steps = 1\n";

std::string edited(std::string text,
                   const std::vector<std::pair<std::string, std::string>>& edits) {
  for (const auto& [from, to] : edits) {
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) text.replace(at, from.size(), to);
  }
  return text;
}

// The 1-based line of the first line of `text` that contains `marker`.
int lineOf(const std::string& text, const std::string& marker) {
  const auto at = text.find(marker);
  EXPECT_NE(at, std::string::npos) << marker;
  return 1 + static_cast<int>(std::count(text.begin(), text.begin() + static_cast<long>(at), '\n'));
}

// The text must be refused with a diagnostic at `key`, on the line holding
// `marker`, in the scratch file, whose message contains `words`.
void expectRefused(const std::string& text, const std::string& key, const std::string& marker,
                   const std::string& words) {
  ScratchFile f(text);
  const ParseResult r = parseScenario(f.path(), {});
  EXPECT_FALSE(r.scenario.has_value());
  const Diagnostic* found = nullptr;
  for (const Diagnostic& d : r.errors)
    if (d.key == key) found = &d;
  ASSERT_NE(found, nullptr) << "no error at " << key << "; got:\n" << allErrors(r) << text;
  EXPECT_EQ(found->file, f.path());
  EXPECT_EQ(found->line, lineOf(text, marker)) << formatDiagnostic(*found);
  EXPECT_NE(found->message.find(words), std::string::npos)
      << formatDiagnostic(*found) << "\nwanted: " << words;
}

TEST(Scenario3d, AFullFileGivesTheThreeDimensionalDefInSiUnits) {
  const ScenarioDef s = parseGood("microbond3d.toml");
  EXPECT_EQ(s.dimension, 3);
  EXPECT_EQ(s.gravity3, (Vec3{0, 0, -9.81}));
  EXPECT_EQ(s.gravity, (Vec2{0, 0}));
  EXPECT_EQ(s.localDamping, 0.6);

  ASSERT_EQ(s.groups.size(), 2u);
  ASSERT_TRUE(s.groups[0].region3.has_value());
  EXPECT_FALSE(s.groups[0].region.has_value());
  const Region3Def& fibre = *s.groups[0].region3;
  EXPECT_EQ(fibre.shape, Region3Def::Shape::Cylinder);
  // axis = "x", center -50 um, length 566.7 um: from -333.35 um to 233.35 um.
  EXPECT_NEAR(fibre.start.x, -333.35e-6, 1e-18);
  EXPECT_NEAR(fibre.end.x, 233.35e-6, 1e-18);
  EXPECT_EQ(fibre.start.y, 0);
  EXPECT_EQ(fibre.end.z, 0);
  EXPECT_EQ(fibre.radius, 14.17e-6);
  EXPECT_FALSE(s.groups[1].region3.has_value());

  const SpecimenDef& sp = s.specimen;
  EXPECT_EQ(sp.kind, SpecimenDef::Kind::Random);
  EXPECT_EQ(sp.radiusMin, 3e-6);
  EXPECT_EQ(sp.radiusMax, 4.5e-6);
  EXPECT_EQ(sp.porosity, 0.38);  // the 3D default
  EXPECT_EQ(sp.seed, 7u);
  ASSERT_EQ(sp.region3.shape, Region3Def::Shape::Union);
  ASSERT_EQ(sp.region3.parts.size(), 2u);
  EXPECT_EQ(sp.region3.parts[0].start, (Vec3{-333.35e-6, 0, 0}));
  EXPECT_EQ(sp.region3.parts[0].end, (Vec3{233.35e-6, 0, 0}));
  const Region3Def& lens = sp.region3.parts[1];
  ASSERT_EQ(lens.shape, Region3Def::Shape::Intersection);
  ASSERT_EQ(lens.parts.size(), 2u);
  EXPECT_EQ(lens.parts[0].shape, Region3Def::Shape::Ellipsoid);
  EXPECT_EQ(lens.parts[0].semiAxes, (Vec3{183.35e-6, 143.3e-6, 143.3e-6}));
  EXPECT_EQ(lens.parts[1].shape, Region3Def::Shape::HalfSpace);
  EXPECT_EQ(lens.parts[1].normal, (Vec3{0, -1, 0}));  // [0, -2, 0] normalised

  ASSERT_EQ(s.bonds.size(), 1u);
  ASSERT_TRUE(s.bonds[0].region3.has_value());
  EXPECT_FALSE(s.bonds[0].region.has_value());
  EXPECT_EQ(s.bonds[0].region3->shape, Region3Def::Shape::Difference);
  EXPECT_EQ(s.bonds[0].region3->parts[1].min, (Vec3{150e-6, -20e-6, -20e-6}));

  ASSERT_EQ(s.boundaries.size(), 2u);
  const BoundaryDef& held = s.boundaries[0];
  EXPECT_TRUE(held.fixVx && held.fixWx && held.fixWy && held.fixSpin);
  EXPECT_FALSE(held.fixVy || held.fixVz);
  ASSERT_TRUE(held.select.region3.has_value());
  EXPECT_FALSE(held.select.region.has_value());
  EXPECT_EQ(held.select.region3->max, (Vec3{-320e-6, 15e-6, 15e-6}));
  const BoundaryDef& pulled = s.boundaries[1];
  EXPECT_TRUE(pulled.fixVx && pulled.fixVy && pulled.fixVz);
  EXPECT_FALSE(pulled.fixWx || pulled.fixWy || pulled.fixSpin);
  EXPECT_EQ(pulled.velocity3, (Vec3{0.1, 0, 0}));
  EXPECT_EQ(pulled.rampTime, 1e-6);
  EXPECT_EQ(pulled.spin3, (Vec3{0, 0, 0}));
  EXPECT_EQ(pulled.select.region3->normal, (Vec3{-1, 0, 0}));

  EXPECT_TRUE(s.walls.empty());
  ASSERT_EQ(s.walls3.size(), 3u);
  const Wall3Def& floor = s.walls3[0];
  EXPECT_EQ(floor.name, "floor");
  EXPECT_EQ(floor.kind, Wall3Def::Kind::Plane);
  EXPECT_EQ(floor.point, (Vec3{0, 0, -150e-6}));
  EXPECT_EQ(floor.normal, (Vec3{0, 0, 1}));
  EXPECT_EQ(floor.friction, 0.2);
  EXPECT_EQ(floor.at.file, kGoodDir + "microbond3d.toml");
  EXPECT_GT(floor.at.line, 0);
  EXPECT_EQ(floor.at.key, "wall[0]");
  const Wall3Def& vise = s.walls3[1];
  EXPECT_EQ(vise.kind, Wall3Def::Kind::Rectangle);
  EXPECT_EQ(vise.point, (Vec3{190e-6, 30e-6, 0}));
  EXPECT_EQ(vise.normal, (Vec3{-1, 0, 0}));
  EXPECT_EQ(vise.halfA, (Vec3{0, 10e-6, 0}));
  EXPECT_EQ(vise.halfB, (Vec3{0, 0, 150e-6}));
  EXPECT_EQ(vise.velocity, (Vec3{-0.1, 0, 0}));
  EXPECT_EQ(vise.stiffnessFactor, 20);
  const Wall3Def& cap = s.walls3[2];
  EXPECT_EQ(cap.kind, Wall3Def::Kind::Polygons);
  ASSERT_EQ(cap.facets.size(), 2u);
  EXPECT_EQ(cap.facets[0].size(), 3u);
  ASSERT_EQ(cap.facets[1].size(), 4u);
  EXPECT_EQ(cap.facets[1][2], (Vec3{10e-6, 10e-6, 210e-6}));
  EXPECT_EQ(cap.stiffness, 1e5);

  EXPECT_FALSE(s.blade.enabled);
  EXPECT_EQ(s.loading.source, "wall:vise");
  EXPECT_EQ(s.stop.displacement, 20e-6);
}

TEST(Scenario3d, FormattedThreeDimensionalScenarioParsesToTheSameDef) {
  expectRoundTrip(parseGood("microbond3d.toml"));
}

// The 3D microbond's keys survive the resolved scenario a run writes (and
// resumes from), the non-default choices included.
TEST(Scenario3d, MicrobondKeysSurviveTheRoundTrip) {
  const std::string file =
      std::string(DEBOND_SCENARIO_TEST_DIR) + "/../runs/microbond3d-coarse.toml";
  for (const std::vector<std::string>& sets :
       {std::vector<std::string>{},
        std::vector<std::string>{"microbond.fibre_breaks=true",
                                 "microbond.symmetry_plane=\"contact\"",
                                 "microbond.interface_area=\"matched\""}}) {
    const ParseResult r = parseScenario(file, sets);
    ASSERT_TRUE(r.errors.empty()) << allErrors(r);
    EXPECT_EQ(r.scenario->microbond.fibreBreaks, !sets.empty());
    EXPECT_EQ(r.scenario->microbond.symmetryPlane, sets.empty() ? "roller" : "contact");
    EXPECT_EQ(r.scenario->microbond.interfaceArea, sets.empty() ? "bonds" : "matched");
    expectRoundTrip(*r.scenario);
  }
  const ParseResult bad = parseScenario(file, {"microbond.symmetry_plane=\"mirror\""});
  ASSERT_EQ(bad.errors.size(), 1u) << allErrors(bad);
  EXPECT_EQ(bad.errors[0].key, "microbond.symmetry_plane");
}

TEST(Scenario3d, TiltedNormalsAndOtherKindsSurviveTheRoundTrip) {
  ScenarioDef s = parseGood("microbond3d.toml");
  // A normal normalised on reading is written as such and read back unchanged.
  ScratchFile tilted(edited(kBase3, {{"steps = 1\n",
                                      "steps = 1\n[[wall]]\nkind = \"plane\"\npoint = [0, 0, 0]\n"
                                      "normal = [1, 2, 3]\n"}}));
  const ParseResult r = parseScenario(tilted.path(), {});
  ASSERT_TRUE(r.errors.empty()) << allErrors(r);
  const Vec3 n = r.scenario->walls3.at(0).normal;
  EXPECT_NEAR(length(n), 1, 1e-15);
  EXPECT_NEAR(n.y, 2 / std::sqrt(14.0), 1e-15);
  EXPECT_EQ(r.scenario->walls3[0].name, "wall1");
  s.walls3.push_back(r.scenario->walls3[0]);
  // A lattice: the keys of kind "random" are not written, so they are the defaults.
  const SpecimenDef defaults;
  s.specimen.kind = SpecimenDef::Kind::Hcp;
  s.specimen.radius = 1.25e-6;
  s.specimen.radiusMin = defaults.radiusMin;
  s.specimen.radiusMax = defaults.radiusMax;
  s.specimen.seed = defaults.seed;
  s.boundaries[0].spin3 = {0.5, -0.25, 1.0 / 3.0};
  s.boundaries[0].velocity3 = {1.0 / 7.0, 0, 0};
  expectRoundTrip(s);
  s.specimen.kind = SpecimenDef::Kind::SimpleCubic;
  expectRoundTrip(s);
}

TEST(Scenario3d, ASavedWorldSpecimenIsAcceptedAndRoundTrips) {
  ScratchFile world("not checked here: the world file checks its dimension at load\n");
  ScratchFile f(
      "[world]\ndimension = 3\ngravity = [0, 0, -1]\n[specimen]\nkind = \"file\"\n"
      "file = \"" +
      world.path() + "\"\n[stop]\nsteps = 1\n");
  const ParseResult r = parseScenario(f.path(), {});
  ASSERT_TRUE(r.errors.empty()) << allErrors(r);
  EXPECT_EQ(r.scenario->specimen.kind, SpecimenDef::Kind::File);
  EXPECT_EQ(r.scenario->specimen.file, world.path());
  expectRoundTrip(*r.scenario);
}

TEST(Scenario3d, TheDimensionIsTwoOrThree) {
  EXPECT_EQ(parseGood("dcb.toml").dimension, 2);
  const std::string text = edited(kBase3, {{"dimension = 3", "dimension = 4"}});
  expectRefused(text, "world.dimension", "dimension = 4", "must be 2 (discs) or 3 (spheres)");
  expectRefused(edited(kBase3, {{"dimension = 3", "dimension = \"3\""}}), "world.dimension",
                "dimension =", "expected an integer");
}

TEST(Scenario3d, AVectorOfTheWrongLengthIsRefusedAtItsLine) {
  expectRefused(edited(kBase3, {{"dimension = 3\n", "dimension = 3\ngravity = [0, -9.81]\n"}}),
                "world.gravity", "gravity", "expected [x, y, z] (3 components");
  expectRefused(kBase2 + "[world]\ngravity = [0, 0, -9.81]\n", "world.gravity", "gravity",
                "expected [x, y] (2 components");
  expectRefused(kBase3 + "[[boundary]]\nselect = {}\nfix = [\"vx\"]\nvelocity = [1, 0]\n",
                "boundary[0].velocity", "velocity", "3 components");
  expectRefused(kBase3 + "[[boundary]]\nselect = {}\nfix = [\"wz\"]\nspin = 1\n",
                "boundary[0].spin", "spin = 1", "3 components");
  expectRefused(kBase3 +
                    "[[wall]]\nkind = \"plane\"\npoint = [0, 0, 0]\nnormal = [0, 0, 1]\n"
                    "velocity = [0, 1]\n",
                "wall[0].velocity", "velocity", "expected [x, y, z]");
}

TEST(Scenario3d, AShapeOfTheOtherDimensionIsRefusedNamingTheShapesThisOneTakes) {
  expectRefused(edited(kBase3, {{"shape = \"box\", min = [0, 0, 0], max = [\"10 um\", \"10 um\", "
                                 "\"10 um\"]",
                                 "shape = \"rectangle\", min = [0, 0], max = [1, 1]"}}),
                "specimen.region.shape", "region =",
                "shape 'rectangle' is a 2D shape; a 3D scenario (world.dimension = 3) takes 'box', "
                "'cylinder', 'ellipsoid', 'half_space', 'intersection', 'union' or 'difference'");
  expectRefused(edited(kBase2, {{"material = \"m\"\n",
                                 "material = \"m\"\nregion = { shape = \"box\", min = [0, 0, 0], "
                                 "max = [1, 1, 1] }\n"}}),
                "group[0].region.shape", "shape = \"box\"",
                "shape 'box' is a 3D shape (world.dimension = 3); a 2D scenario takes "
                "'rectangle', 'ellipse', 'half_ellipse', 'union' or 'difference'");
  // In the parts of a union too.
  expectRefused(kBase3 +
                    "[[boundary]]\nselect = { region = { shape = \"union\", parts = [\n"
                    "  { shape = \"ellipse\", center = [0, 0], semi_axes = [1, 1] },\n"
                    "  { shape = \"box\", min = [0, 0, 0], max = [1, 1, 1] } ] } }\n"
                    "fix = [\"vx\"]\n",
                "boundary[0].select.region.parts[0].shape", "\"ellipse\"", "is a 2D shape");
}

TEST(Scenario3d, AZeroNormalIsRefused) {
  expectRefused(kBase3 +
                    "[[boundary]]\nselect = { region = { shape = \"half_space\", point = "
                    "[0, 0, 0], normal = [0, 0, 0] } }\nfix = [\"vz\"]\n",
                "boundary[0].select.region.normal", "half_space", "has no direction");
  expectRefused(kBase3 + "[[wall]]\nkind = \"plane\"\npoint = [0, 0, 0]\nnormal = [0, 0, 0]\n",
                "wall[0].normal", "normal", "has no direction");
}

TEST(Scenario3d, CylinderAndBoxMistakesAreRefused) {
  const std::string box =
      "shape = \"box\", min = [0, 0, 0], max = [\"10 um\", \"10 um\", \"10 um\"]";
  expectRefused(edited(kBase3, {{box,
                                 "shape = \"cylinder\", axis = \"w\", center = [0, 0, 0], "
                                 "length = 1, radius = 1"}}),
                "specimen.region.axis", "region =", "'w' is not one of 'x', 'y' or 'z'");
  expectRefused(edited(kBase3, {{box,
                                 "shape = \"cylinder\", start = [0, 0, 0], end = [1, 0, 0], "
                                 "length = 1, radius = 1"}}),
                "specimen.region.length", "region =", "not both");
  expectRefused(edited(kBase3, {{box,
                                 "shape = \"cylinder\", start = [0, 0, 0], end = [0, 0, 0], "
                                 "radius = 1"}}),
                "specimen.region.end", "region =", "has no axis");
  expectRefused(edited(kBase3, {{box, "shape = \"box\", min = [0, 0, 1], max = [1, 1, 1]"}}),
                "specimen.region.max", "region =", "must be above min");
  expectRefused(edited(kBase3, {{box, "shape = \"intersection\", parts = [{ " + box + " }]"}}),
                "specimen.region.parts", "region =", "at least 2 parts");
}

TEST(Scenario3d, ThicknessDoesNotApplyInThreeDimensions) {
  expectRefused(edited(kBase3, {{"dimension = 3\n", "dimension = 3\nthickness = \"1 mm\"\n"}}),
                "world.thickness", "thickness",
                "world.thickness does not apply in 3D: spheres have no thickness");
}

TEST(Scenario3d, ASpecimenKindOfTheOtherDimensionOrNoneIsRefused) {
  expectRefused(edited(kBase3, {{"kind = \"fcc\"", "kind = \"hexagonal\""}}), "specimen.kind",
                "kind =",
                "specimen kind 'hexagonal' is a 2D kind; a 3D scenario (world.dimension = 3) "
                "takes 'random', 'simple_cubic', 'fcc', 'hcp' or 'file'");
  expectRefused(edited(kBase3, {{"kind = \"fcc\"", "kind = \"csv\""}}), "specimen.kind",
                "kind =", "is a 2D kind");
  expectRefused(edited(kBase3, {{"kind = \"fcc\"", "kind = \"bcc\""}}), "specimen.kind",
                "kind =", "'bcc' is not one of 'random', 'simple_cubic', 'fcc', 'hcp' or 'file'");
  expectRefused(edited(kBase2, {{"kind = \"square\"", "kind = \"fcc\""}}), "specimen.kind",
                "kind =", "specimen kind 'fcc' is a 3D kind (world.dimension = 3)");
  expectRefused(edited(kBase3, {{"radius = \"1 um\"", "radius = \"1 um\"\nporosity = 0.4"}}),
                "specimen.porosity", "porosity", "does not apply to specimen kind 'fcc'");
  expectRefused(
      edited(kBase3, {{"kind = \"fcc\"\nradius = \"1 um\"", "kind = \"random\"\nporosity = 0.3"}}),
      "specimen.porosity", "porosity", "must be in [0.35, 0.7], got 0.3");
}

TEST(Scenario3d, TheBladeIsNotAvailableInThreeDimensionsOutsideTheMicrobond) {
  expectRefused(kBase3 + "[blade]\nvelocity = 0.1\n", "blade", "[blade]",
                "[blade] in 3D (world.dimension = 3) needs type = \"microbond\"");
}

TEST(Scenario3d, ThreeDimensionalFixityIsRefusedInTwoAndTheTwoDimensionalSpinInThree) {
  expectRefused(kBase2 + "[[boundary]]\nselect = {}\nfix = [\"vx\", \"vz\"]\n",
                "boundary[0].fix[1]",
                "fix =", "'vz' is a component of a 3D scenario, world.dimension = 3");
  expectRefused(kBase2 + "[[boundary]]\nselect = {}\nfix = [\"wx\"]\n", "boundary[0].fix[0]",
                "fix =", "'wx' is not one of 'vx', 'vy' or 'spin'");
  expectRefused(kBase3 + "[[boundary]]\nselect = {}\nfix = [\"spin\"]\n", "boundary[0].fix[0]",
                "fix =", "in 3D the spin has three components");
  expectRefused(kBase3 + "[[boundary]]\nselect = {}\nfix = [\"vx\"]\nvelocity = [1, 0, 2]\n",
                "boundary[0].velocity", "velocity", "a component that is not fixed");
  expectRefused(kBase3 + "[[boundary]]\nselect = {}\nfix = [\"wx\"]\nspin = [1, 1, 0]\n",
                "boundary[0].spin", "spin", "a component that is not fixed");
  expectRefused(kBase3 +
                    "[[boundary]]\nselect = {}\nfix = [\"vx\"]\n"
                    "velocity_table = [[0, 0, 0]]\n",
                "boundary[0].velocity_table", "velocity_table", "does not apply in a 3D scenario");
}

TEST(Scenario3d, WallMistakesAreRefusedAtTheirKey) {
  const std::string rect =
      "[[wall]]\nkind = \"rectangle\"\ncenter = [0, 0, 0]\nnormal = [0, 0, 1]\n";
  expectRefused(kBase3 + rect + "half_a = [1, 0, 0.5]\nhalf_b = [0, 1, 0]\n", "wall[0].half_a",
                "half_a", "is not perpendicular to the normal");
  expectRefused(kBase3 + rect + "half_a = [1, 0, 0]\nhalf_b = [1, 1, 0]\n", "wall[0].half_b",
                "half_b", "is not perpendicular to half_a");
  expectRefused(kBase3 + rect + "half_a = [0, 0, 0]\nhalf_b = [0, 1, 0]\n", "wall[0].half_a",
                "half_a", "is zero");
  expectRefused(kBase3 +
                    "[[wall]]\nkind = \"polygons\"\nfacets = [\n"
                    "  [[0, 0, 0], [1, 0, 0], [0, 1, 0]],\n  [[0, 0, 1], [1, 0, 1]],\n]\n",
                "wall[0].facets[1]", "[[0, 0, 1], [1, 0, 1]]", "at least 3 points, got 2 points");
  expectRefused(kBase3 + "[[wall]]\nkind = \"polygons\"\nfacets = [[[0, 0], [1, 0], [0, 1]]]\n",
                "wall[0].facets[0][0]", "facets", "expected a point [x, y, z]");
  expectRefused(kBase3 +
                    "[[wall]]\nkind = \"plane\"\npoints = [[0, 0], [1, 0]]\n"
                    "point = [0, 0, 0]\nnormal = [0, 0, 1]\n",
                "wall[0].points", "points", "does not apply in a 3D scenario");
  expectRefused(kBase3 + "[[wall]]\nkind = \"line\"\n", "wall[0].kind", "kind = \"line\"",
                "'line' is not one of 'plane', 'rectangle' or 'polygons'");
  expectRefused(kBase3 +
                    "[[wall]]\nkind = \"plane\"\npoint = [0, 0, 0]\nnormal = [0, 0, 1]\n"
                    "half_a = [1, 0, 0]\n",
                "wall[0].half_a", "half_a", "does not apply to wall kind 'plane'");
}

TEST(Scenario3d, TheLoadingSourceNamesAThreeDimensionalWall) {
  const std::string wall =
      "[[wall]]\nname = \"top\"\nkind = \"plane\"\npoint = [0, 0, 0]\nnormal = [0, 0, 1]\n"
      "velocity = [0, 0, -0.1]\n";
  ScratchFile good(kBase3 + wall + "[loading]\nsource = \"wall:top\"\n");
  const ParseResult r = parseScenario(good.path(), {});
  ASSERT_TRUE(r.errors.empty()) << allErrors(r);
  EXPECT_EQ(r.scenario->loading.source, "wall:top");
  expectRefused(kBase3 + wall + "[loading]\nsource = \"wall:bottom\"\n", "loading.source", "source",
                "unknown wall 'bottom' (defined: top)");
}

TEST(Scenario3d, TheThermalStageAndTheMaterialsExpansionAreRead) {
  const std::string text =
      edited(kBase3,
             {{"contact_modulus = 1e9\n", "contact_modulus = 1e9\nthermal_expansion = 6e-5\n"}}) +
      "[thermal]\ndelta_T = -100\nincrements = 5\nrelax_steps = 200\nkinetic_ratio = 1e-6\n";
  ScratchFile f(text);
  const ParseResult r = parseScenario(f.path(), {});
  ASSERT_TRUE(r.errors.empty()) << allErrors(r);
  const ScenarioDef& s = *r.scenario;
  EXPECT_EQ(s.materials[0].thermalExpansion, 6e-5);
  EXPECT_TRUE(s.thermal.enabled);
  EXPECT_EQ(s.thermal.deltaT, -100);
  EXPECT_EQ(s.thermal.increments, 5);
  EXPECT_EQ(s.thermal.relaxSteps, 200);
  EXPECT_EQ(s.thermal.kineticRatio, 1e-6);
  expectRoundTrip(s);
  // Without the section: no stage, and the defaults.
  ScratchFile plain(kBase3);
  const ParseResult none = parseScenario(plain.path(), {});
  ASSERT_TRUE(none.scenario.has_value()) << allErrors(none);
  EXPECT_FALSE(none.scenario->thermal.enabled);
  EXPECT_EQ(none.scenario->materials[0].thermalExpansion, 0);
}

TEST(Scenario3d, ThermalMistakesAreRefusedAtTheirKey) {
  expectRefused(kBase3 + "[thermal]\nincrements = 5\n", "thermal.delta_T", "[thermal]",
                "missing required key 'delta_T'");
  expectRefused(kBase3 + "[thermal]\ndelta_T = 0\n", "thermal.delta_T", "delta_T",
                "delta_T must not be 0");
  expectRefused(kBase3 + "[thermal]\ndelta_T = -5000\n", "thermal.delta_T", "delta_T",
                "must be in [-1000, 1000]");
  expectRefused(kBase3 + "[thermal]\ndelta_T = -100\nincrements = 0\n", "thermal.increments",
                "increments", "must be in [1, ");
  expectRefused(kBase3 + "[thermal]\ndelta_T = -100\nrelax_step = 10\n", "thermal.relax_step",
                "relax_step", "did you mean 'relax_steps'?");
  expectRefused(kBase3 + "[thermal]\ndelta_T = -100\nkinetic_ratio = 1\n", "thermal.kinetic_ratio",
                "kinetic_ratio", "must be in [0, 1)");
  expectRefused(edited(kBase3, {{"contact_modulus = 1e9\n",
                                 "contact_modulus = 1e9\nthermal_expansion = 0.01\n"}}),
                "material[0].thermal_expansion", "thermal_expansion", "must be in [-0.001, 0.001]");
  expectRefused(kBase2 + "[thermal]\ndelta_T = -100\n", "thermal", "[thermal]",
                "[thermal] is available in 3D only");
}

}  // namespace
}  // namespace debond
