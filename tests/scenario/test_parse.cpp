// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The scenario parser on good files (tests/scenario/good): every section
// lands in ScenarioDef in SI units ("1.5 um" -> 1.5e-6), includes merge with
// the including file winning, --set overrides replace or create keys and are
// validated like the file, and formatScenario's text parses back to the same
// ScenarioDef. The malformed files are in test_bad_scenarios.cpp.
#include <gtest/gtest.h>
#include <unistd.h>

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

ScenarioDef parseGood(const std::string& name, const std::vector<std::string>& overrides = {}) {
  const ParseResult r = parseScenario(kGoodDir + name, overrides);
  EXPECT_TRUE(r.errors.empty()) << allErrors(r);
  return r.scenario.value_or(ScenarioDef{});
}

/// A scratch file under the temp folder, removed at the end of the test.
class ScratchFile {
 public:
  explicit ScratchFile(const std::string& text) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    m_path = fs::temp_directory_path() / ("debond_scenario_" + std::to_string(::getpid()) + "_" +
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

const Diagnostic* findKey(const ParseResult& r, const std::string& key) {
  for (const Diagnostic& d : r.errors)
    if (d.key == key) return &d;
  return nullptr;
}

TEST(ScenarioParse, MicrobondFileGivesSiValues) {
  const ScenarioDef s = parseGood("microbond.toml");
  EXPECT_EQ(s.name, "microbond_test");
  EXPECT_EQ(s.type, "microbond");
  EXPECT_EQ(s.file, kGoodDir + "microbond.toml");
  EXPECT_EQ(s.thickness, 1.0);  // from good/materials/base.toml, two includes down
  EXPECT_EQ(s.gravity, (Vec2{0, -9.81}));
  EXPECT_EQ(s.localDamping, 0.7);
  EXPECT_EQ(s.viscousDamping, 2.0);
  EXPECT_EQ(s.timeStepSafety, 0.4);
  EXPECT_EQ(s.fixedTimeStep, 2e-9);

  ASSERT_EQ(s.materials.size(), 2u);
  EXPECT_EQ(s.materials[0].name, "glass");
  EXPECT_EQ(s.materials[0].density, 2540);
  EXPECT_EQ(s.materials[0].contactModulus, 60e9);
  EXPECT_EQ(s.materials[0].stiffnessRatio, 2.5);
  EXPECT_EQ(s.materials[1].name, "epoxy");

  ASSERT_EQ(s.groups.size(), 2u);
  ASSERT_TRUE(s.groups[0].region.has_value());
  EXPECT_EQ(s.groups[0].region->shape, RegionDef::Shape::Rectangle);
  EXPECT_EQ(s.groups[0].region->min, (Vec2{-250e-6, 0}));
  EXPECT_EQ(s.groups[0].region->max, (Vec2{250e-6, 14.17e-6}));
  EXPECT_FALSE(s.groups[1].region.has_value());
  EXPECT_EQ(s.groups[1].material, "epoxy");

  const SpecimenDef& sp = s.specimen;
  EXPECT_EQ(sp.kind, SpecimenDef::Kind::Random);
  EXPECT_EQ(sp.radiusMin, 1.0e-6);
  EXPECT_EQ(sp.radiusMax, 1.5e-6);
  EXPECT_EQ(sp.porosity, 0.16);
  EXPECT_EQ(sp.seed, 42u);
  ASSERT_EQ(sp.region.shape, RegionDef::Shape::Union);
  ASSERT_EQ(sp.region.parts.size(), 2u);
  EXPECT_EQ(sp.region.parts[1].shape, RegionDef::Shape::HalfEllipse);
  EXPECT_EQ(sp.region.parts[1].semiAxes, (Vec2{183.35e-6, 143.3e-6}));
  EXPECT_TRUE(sp.region.parts[1].upperHalf);

  EXPECT_EQ(s.bondGapTolerance, 0.1e-6);
  ASSERT_EQ(s.bonds.size(), 3u);  // included rules first, in include order
  EXPECT_EQ(s.bonds[0].model, "parallel_bond");
  EXPECT_EQ(s.bonds[0].kind, "fibre");
  EXPECT_EQ(std::get<ParallelBond::Params>(s.bonds[0].params).tensileStrength, 1e9);
  EXPECT_EQ(s.bonds[1].model, "softening_bond");
  EXPECT_EQ(s.bonds[1].kind, "matrix");
  EXPECT_EQ(std::get<SofteningBond::Params>(s.bonds[1].params).tensileStress, 62e6);
  EXPECT_EQ(std::get<SofteningBond::Params>(s.bonds[1].params).fractureEnergy, 100);
  EXPECT_EQ(s.bonds[2].groupA, "fibre");
  EXPECT_EQ(s.bonds[2].groupB, "matrix");
  EXPECT_EQ(s.bonds[2].kind, "interface");
  EXPECT_EQ(std::get<SofteningBond::Params>(s.bonds[2].params).modulus, 3.3e9);

  ASSERT_EQ(s.boundaries.size(), 2u);
  EXPECT_EQ(s.boundaries[0].name, "held_end");
  EXPECT_TRUE(s.boundaries[0].fixVx);
  EXPECT_FALSE(s.boundaries[0].fixVy);
  EXPECT_EQ(s.boundaries[0].select.groups, std::vector<std::string>{"fibre"});
  ASSERT_TRUE(s.boundaries[0].select.region.has_value());
  EXPECT_EQ(s.boundaries[0].select.region->max, (Vec2{-240e-6, 14.17e-6}));
  EXPECT_TRUE(s.boundaries[1].fixVy && s.boundaries[1].fixSpin && !s.boundaries[1].fixVx);

  ASSERT_EQ(s.walls.size(), 1u);
  EXPECT_EQ(s.walls[0].points, (std::vector<Vec2>{{-300e-6, -2e-6}, {300e-6, -2e-6}}));
  EXPECT_EQ(s.walls[0].stiffnessFactor, 5);
  EXPECT_EQ(s.walls[0].friction, 0.1);

  const BladeDef& b = s.blade;
  EXPECT_TRUE(b.enabled);
  EXPECT_EQ(b.style, "inclined");
  EXPECT_DOUBLE_EQ(b.faceAngle, 14 * kPi / 180);
  EXPECT_DOUBLE_EQ(b.wedgeAngle, 30 * kPi / 180);
  EXPECT_EQ(b.tipGap, 2.5e-6);
  EXPECT_EQ(b.velocity, 0.1);
  EXPECT_EQ(b.travel, 50e-6);
  EXPECT_EQ(b.clearance, 0.5e-6);  // default

  EXPECT_EQ(s.stop.displacement, 50e-6);
  EXPECT_EQ(s.output.recordEvery, 100);
  EXPECT_EQ(s.output.pictureAt, (std::vector<Real>{10e-6, 25e-6, 50e-6}));
  EXPECT_FALSE(s.output.contactNetwork);
}

TEST(ScenarioParse, DcbFileCoversTheOtherVariants) {
  const ScenarioDef s = parseGood("dcb.toml");
  EXPECT_EQ(s.thickness, 1e-3);
  EXPECT_EQ(s.materials[0].contactStiffness, 1e8);
  EXPECT_EQ(s.materials[0].contactModulus, 0);
  EXPECT_EQ(s.specimen.kind, SpecimenDef::Kind::Square);
  EXPECT_EQ(s.specimen.radius, 0.25e-3);
  const RegionDef& lower = *s.groups[1].region;
  EXPECT_EQ(lower.shape, RegionDef::Shape::Difference);
  ASSERT_EQ(lower.parts.size(), 3u);
  EXPECT_EQ(lower.parts[1].shape, RegionDef::Shape::Ellipse);
  EXPECT_EQ(lower.parts[1].center, (Vec2{20e-3, 0}));
  EXPECT_FALSE(lower.parts[2].upperHalf);
  EXPECT_EQ(s.bondGapTolerance, 0);
  const auto& pb = std::get<ParallelBond::Params>(s.bonds[0].params);
  EXPECT_EQ(pb.normalStiffness, 2.4e16);
  EXPECT_EQ(pb.shearStiffness, 1e16);
  EXPECT_EQ(pb.cohesion, 500e6);
  EXPECT_DOUBLE_EQ(pb.frictionAngle, kPi / 6);
  EXPECT_EQ(pb.radiusMultiplier, 0.9);
  EXPECT_EQ(pb.momentFactor, 0.5);
  EXPECT_EQ(s.bonds[1].groupB, "*");
  EXPECT_EQ(s.bonds[1].kind, "lower_any");
  EXPECT_EQ(std::get<ContactBond::Params>(s.bonds[1].params).shearStrength, 500);
  EXPECT_EQ(std::get<SofteningBond::Params>(s.bonds[2].params).maxPlasticDisp, 2e-6);
  EXPECT_FALSE(s.bonds[0].region.has_value());
  ASSERT_TRUE(s.bonds[2].region.has_value());  // the initial crack: no interface bonds before 20 mm
  EXPECT_EQ(s.bonds[2].region->shape, RegionDef::Shape::Rectangle);
  EXPECT_EQ(s.bonds[2].region->min, (Vec2{20e-3, 0}));
  EXPECT_EQ(s.bonds[2].region->max, (Vec2{40e-3, 2e-3}));
  EXPECT_EQ(s.boundaries[0].spin, 0.5);
  EXPECT_TRUE(s.boundaries[0].select.groups.empty());
  EXPECT_EQ(s.boundaries[1].name, "boundary1");
  EXPECT_EQ(s.boundaries[1].velocity, (Vec2{0, 1e-3}));
  EXPECT_FALSE(s.blade.enabled);
  EXPECT_EQ(s.stop.time, 5e-3);
  EXPECT_EQ(s.stop.steps, 1000000);
  EXPECT_EQ(s.stop.forceDropFraction, 0.5);
  EXPECT_EQ(s.output.checkpointMinutes, 2.5);
}

TEST(ScenarioInclude, IncludingFileWinsAndIncludesNest) {
  const ScenarioDef s = parseGood("microbond.toml");
  // good/materials/base.toml (included by epoxy.toml) says epoxy density 999 and
  // local damping 0.6; epoxy.toml and microbond.toml win, base fills the rest.
  EXPECT_EQ(s.materials[1].density, 1200);
  EXPECT_EQ(s.materials[1].stiffnessRatio, 1.5);
  EXPECT_EQ(s.localDamping, 0.7);
  EXPECT_EQ(s.timeStepSafety, 0.4);
}

TEST(ScenarioInclude, LaterIncludeWinsOverEarlier) {
  const ScenarioDef s = parseGood("precedence.toml");
  EXPECT_EQ(s.thickness, 2);       // second over first
  EXPECT_EQ(s.densityScale, 3);    // the file over both
  EXPECT_EQ(s.localDamping, 0.1);  // only the first has it
  ASSERT_EQ(s.materials.size(), 2u);
  EXPECT_EQ(s.materials[0].name, "only_first");
  const MaterialDef& shared = s.materials[1];  // merged by name across three files
  EXPECT_EQ(shared.name, "shared");
  EXPECT_EQ(shared.friction, 0.25);
  EXPECT_EQ(shared.density, 2000);
  EXPECT_EQ(shared.contactModulus, 1e9);
  // A region is a value: the second file's rectangle replaces the first's ellipse.
  EXPECT_EQ(s.specimen.region.shape, RegionDef::Shape::Rectangle);
  EXPECT_EQ(s.specimen.kind, SpecimenDef::Kind::Hexagonal);
}

TEST(ScenarioOverride, ReplacesCreatesAndWinsOverFiles) {
  const ScenarioDef s = parseGood(
      "microbond.toml",
      {"specimen.seed=7", "blade.style=vertical", "world.gravity=[0, 0]",
       "bonds.rule[2].tensile_stress=\"40 MPa\"", "stop.time=1e-3", "world.thickness = 2 mm",
       "world.damping.local=0.5", "specimen.seed=8", "output.picture_at=[\"5 um\"]"});
  EXPECT_EQ(s.specimen.seed, 8u);  // the later override wins
  EXPECT_EQ(s.blade.style, "vertical");
  EXPECT_EQ(s.gravity, (Vec2{0, 0}));
  EXPECT_EQ(std::get<SofteningBond::Params>(s.bonds[2].params).tensileStress, 40e6);
  EXPECT_EQ(s.stop.time, 1e-3);
  EXPECT_EQ(s.stop.displacement, 50e-6);
  EXPECT_EQ(s.thickness, 2e-3);  // over a value that came from an include
  EXPECT_EQ(s.localDamping, 0.5);
  EXPECT_EQ(s.output.pictureAt, std::vector<Real>{5e-6});
}

TEST(ScenarioOverride, CreatesMissingTables) {
  const ScenarioDef s = parseGood("dcb.toml", {"blade.enabled=true", "blade.travel=1e-5"});
  EXPECT_TRUE(s.blade.enabled);
  EXPECT_EQ(s.blade.travel, 1e-5);
}

// The blade's travel ends a run whose [stop] gives no displacement; one
// within the travel is kept.
TEST(ScenarioBlade, TravelIsTheStopDisplacementUnlessAShorterOneIsGiven) {
  EXPECT_EQ(parseGood("dcb.toml", {"blade.enabled=true", "blade.travel=1e-5"}).stop.displacement,
            1e-5);
  EXPECT_EQ(parseGood("microbond.toml", {"blade.travel=60e-6"}).stop.displacement, 50e-6);
  EXPECT_EQ(parseGood("microbond.toml", {"stop.displacement=0"}).stop.displacement, 50e-6);
  // No blade, no travel: [stop] alone decides.
  EXPECT_EQ(parseGood("dcb.toml", {"blade.enabled=false", "blade.travel=1e-5"}).stop.displacement,
            0);
}

TEST(ScenarioOverride, BadOverridesAreReportedAgainstTheCommandLine) {
  const ParseResult r = parseScenario(
      kGoodDir + "microbond.toml",
      {"specimen.radius_mn=1e-6", "specimen.radius_min=3 GPa", "nokey", "bonds.rule[7].modulus=1",
       "specimen.region=[1,", "specimen.porosity=abc", "world.thickness.x=1"});
  EXPECT_FALSE(r.scenario.has_value());
  EXPECT_EQ(r.errors.size(), 7u) << allErrors(r);
  for (const Diagnostic& d : r.errors) EXPECT_EQ(d.file, "<command line>") << formatDiagnostic(d);

  const Diagnostic* unknown = findKey(r, "specimen.radius_mn");
  ASSERT_NE(unknown, nullptr) << allErrors(r);
  EXPECT_EQ(unknown->line, 1);  // the first --set
  EXPECT_EQ(unknown->column, 20);
  EXPECT_NE(unknown->message.find("did you mean 'radius_min'?"), std::string::npos);

  const Diagnostic* unit = findKey(r, "specimen.radius_min");
  ASSERT_NE(unit, nullptr);
  EXPECT_EQ(unit->line, 2);
  EXPECT_EQ(unit->column, 21);
  EXPECT_NE(unit->message.find("takes a length (m)"), std::string::npos);

  const Diagnostic* malformed = findKey(r, "nokey");
  ASSERT_NE(malformed, nullptr);
  EXPECT_NE(malformed->message.find("--set expects key=value"), std::string::npos);
  ASSERT_NE(findKey(r, "bonds.rule[7].modulus"), nullptr);
  EXPECT_NE(findKey(r, "bonds.rule[7].modulus")->message.find("there is no [7]"),
            std::string::npos);
  ASSERT_NE(findKey(r, "specimen.region"), nullptr);
  EXPECT_NE(findKey(r, "specimen.region")->message.find("bad value"), std::string::npos);
  ASSERT_NE(findKey(r, "specimen.porosity"), nullptr);
  EXPECT_EQ(findKey(r, "specimen.porosity")->line, 6);
  ASSERT_NE(findKey(r, "world.thickness.x"), nullptr);
}

TEST(ScenarioOverride, MalformedKeyPathsAreReported) {
  for (const char* o : {"=1", "a..b=1", "bonds.rule[99999999999999999999999].x=1", "a[x]=1",
                        "world thickness=1", "bonds.rule[]=1"}) {
    const ParseResult r = parseScenario(kGoodDir + "dcb.toml", {o});
    ASSERT_EQ(r.errors.size(), 1u) << o << "\n" << allErrors(r);
    EXPECT_EQ(r.errors[0].file, "<command line>");
    EXPECT_NE(r.errors[0].message.find("--set expects key=value"), std::string::npos) << o;
  }
}

TEST(ScenarioParse, EmptyArraysOfRequiredTablesAreReported) {
  ScratchFile f(
      "material = []\ngroup = []\n[specimen]\nkind = \"square\"\nradius = 1e-6\n"
      "region = { shape = \"rectangle\", min = [0, 0], max = [1, 1] }\n[stop]\nsteps = 1\n");
  const ParseResult r = parseScenario(f.path(), {});
  EXPECT_EQ(r.errors.size(), 2u) << allErrors(r);
  EXPECT_NE(findKey(r, "material"), nullptr);
  EXPECT_NE(findKey(r, "group"), nullptr);
}

TEST(ScenarioOverride, IncludeCannotBeOverridden) {
  const ParseResult r = parseScenario(kGoodDir + "dcb.toml", {"include=[\"x.toml\"]"});
  ASSERT_EQ(r.errors.size(), 1u) << allErrors(r);
  EXPECT_EQ(r.errors[0].key, "include");
  EXPECT_NE(r.errors[0].message.find("includes are merged before overrides"), std::string::npos);
}

TEST(ScenarioOverride, OverrideOfAnIncludedValueIsValidated) {
  const ParseResult r = parseScenario(kGoodDir + "microbond.toml", {"world.damping.local=1.5"});
  ASSERT_EQ(r.errors.size(), 1u) << allErrors(r);
  EXPECT_EQ(r.errors[0].key, "world.damping.local");
  EXPECT_EQ(r.errors[0].file, "<command line>");
  EXPECT_NE(r.errors[0].message.find("must be in [0, 1)"), std::string::npos);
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

TEST(ScenarioRoundTrip, FormattedMicrobondParsesToTheSameDef) {
  expectRoundTrip(parseGood("microbond.toml"));
}

TEST(ScenarioRoundTrip, FormattedDcbParsesToTheSameDef) { expectRoundTrip(parseGood("dcb.toml")); }

TEST(ScenarioRoundTrip, AwkwardValuesSurvive) {
  ScenarioDef s = parseGood("microbond.toml", {"blade.face_angle_deg=7.123456789",
                                               "specimen.radius_min=\"1.234567890123 um\""});
  s.bonds[0].kind = "quote\"and\\back\tslash";
  s.blade.wedgeAngle = 0.123456789012345;  // radians with no short degree form
  s.materials[0].density = 1.0 / 3.0;
  expectRoundTrip(s);
}

TEST(ScenarioRoundTrip, WallMotionsAndTheLoadingSourceSurvive) {
  ScenarioDef s = parseGood("microbond.toml");
  WallDef ramp, table, servo;
  ramp.name = "ramp";
  ramp.points = {{0, 0}, {1e-4, 0}};
  ramp.velocity = {0, -0.1};
  ramp.rampTime = 1e-3;
  table.name = "table";
  table.points = {{0, 1e-4}, {1e-4, 1e-4}};
  table.velocityTable = {{0, {0, 0}}, {1e-3, {0.05, -0.1}}, {3e-3, {0, 0}}};
  servo.name = "servo";
  servo.points = {{0, 2e-4}, {1e-4, 2e-4}};
  servo.servo = {true, {0, -1}, 0, 2e6, 1e-4, 0.01};
  s.walls = {ramp, table, servo};
  ASSERT_TRUE(s.boundaries[0].fixVx);
  s.boundaries[0].velocityTable = {{0, {0, 0}}, {1e-3, {0.1, 0}}};
  s.loading.source = "wall:servo";
  expectRoundTrip(s);
}

TEST(ScenarioRoundTrip, BulkDensitySurvivesInsteadOfDensity) {
  ScenarioDef s = parseGood("microbond.toml");
  s.materials[0].density = 2500;  // the default: the formatted file gives bulk_density only
  s.materials[0].bulkDensity = 1234.5;
  expectRoundTrip(s);
}

TEST(ScenarioParse, SpecimenFileIsResolvedNextToTheScenario) {
  ScratchFile specimen("0 0 1e-6\n");
  const std::string dir = fs::path(specimen.path()).parent_path().string();
  const std::string name = fs::path(specimen.path()).filename().string();
  ScratchFile scenario("[specimen]\nkind = \"file\"\nfile = \"" + name + "\"\n[stop]\nsteps = 1\n");
  const ParseResult r = parseScenario(scenario.path(), {});
  ASSERT_TRUE(r.errors.empty()) << allErrors(r);
  EXPECT_EQ(r.scenario->specimen.file, (fs::path(dir) / name).string());
  expectRoundTrip(*r.scenario);
}

TEST(ScenarioParse, NameDefaultsToTheFileStem) {
  const ScenarioDef s = parseGood("precedence.toml", {"name=\"renamed\""});
  EXPECT_EQ(s.name, "renamed");
  ScratchFile f(
      "[[material]]\nname = \"m\"\ncontact_modulus = 1e9\n[[group]]\nname = \"all\"\n"
      "material = \"m\"\n[specimen]\nkind = \"square\"\nradius = 1e-6\n"
      "region = { shape = \"rectangle\", min = [0, 0], max = [1, 1] }\n"
      "[stop]\nsteps = 1\n");
  const ParseResult r = parseScenario(f.path(), {});
  ASSERT_TRUE(r.errors.empty()) << allErrors(r);
  EXPECT_EQ(r.scenario->name, fs::path(f.path()).stem().string());
}

TEST(ScenarioParse, UnreadableInputsGiveDiagnosticsNotExceptions) {
  const ParseResult missing = parseScenario(kGoodDir + "no_such_file.toml", {});
  ASSERT_EQ(missing.errors.size(), 1u);
  EXPECT_NE(missing.errors[0].message.find("does not exist"), std::string::npos);
  EXPECT_FALSE(missing.scenario.has_value());

  const ParseResult directory = parseScenario(kGoodDir, {});
  ASSERT_EQ(directory.errors.size(), 1u) << allErrors(directory);
  EXPECT_NE(directory.errors[0].message.find("is a folder"), std::string::npos);

  ScratchFile binary(std::string("\x00\xff\xfe garbage \x01", 14));
  EXPECT_FALSE(parseScenario(binary.path(), {}).errors.empty());

  ScratchFile empty("");
  const ParseResult nothing = parseScenario(empty.path(), {});
  // An empty file lacks the required sections, each reported.
  EXPECT_NE(findKey(nothing, "material"), nullptr) << allErrors(nothing);
  EXPECT_NE(findKey(nothing, "specimen"), nullptr);
  EXPECT_NE(findKey(nothing, "stop"), nullptr);
}

TEST(ScenarioParse, AllProblemsAreCollected) {
  ScratchFile f(
      "include = [\"nope.toml\"]\n"
      "[world]\nthickness = -1\nthicknes = 2\n"
      "[[material]]\nname = \"m\"\ncontact_modulus = \"1 m\"\nfriction = 11\n"
      "[[group]]\nname = \"all\"\nmaterial = \"n\"\n"
      "[specimen]\nkind = \"random\"\nporosity = 0.7\n"
      "region = { shape = \"rectangle\", min = [0, 0], max = [1, 1] }\n"
      "[stop]\n");
  const ParseResult r = parseScenario(f.path(), {});
  for (const char* key :
       {"include", "world.thickness", "world.thicknes", "material[0].contact_modulus",
        "material[0].friction", "group[0].material", "specimen.porosity", "stop"})
    EXPECT_NE(findKey(r, key), nullptr) << key << "\n" << allErrors(r);
  EXPECT_EQ(r.errors.size(), 8u) << allErrors(r);
}

}  // namespace
}  // namespace debond
