// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// A packed, bonded specimen written as particle and bond lists and read back
// with specimen.kind = "csv" under the same materials and bond rules is the
// same world: the same particles by tag, the same bonds, and the same forces
// over the first steps. And what set-up refuses in a list, at its file and line.
#include <sstream>

#include "exchange_fixture.h"

namespace debond {
namespace {

using namespace exchange_test;

TEST_F(Exchange, RoundTripGivesTheSameWorldAndForces) {
  BuildResult a = build("packed.toml", std::string(kPacked) + kMaterials);
  ASSERT_TRUE(a.errors.empty());
  stir(a.world);
  const SpecimenRows rows = specimenRows(a.world);
  ASSERT_GT(rows.particles.size(), 100u);
  ASSERT_GT(rows.bonds.size(), 100u);
  write("particles.csv", formatParticlesCsv(rows.particles));
  write("bonds.csv", formatBondsCsv(rows.bonds));
  BuildResult b =
      build("imported.toml", csvScenario("particles = \"particles.csv\"\nbonds = \"bonds.csv\"\n"));
  ASSERT_TRUE(b.errors.empty());

  const World& A = a.world;
  const World& B = b.world;
  ASSERT_EQ(A.particles.size(), B.particles.size());
  for (std::uint32_t t = 0; t < A.particles.size(); ++t) {
    const std::uint32_t i = A.particles.indexOf(t), j = B.particles.indexOf(t);
    ASSERT_EQ(A.particles.pos[i].x, B.particles.pos[j].x) << "tag " << t;
    ASSERT_EQ(A.particles.pos[i].y, B.particles.pos[j].y) << "tag " << t;
    ASSERT_EQ(A.particles.radius[i], B.particles.radius[j]) << "tag " << t;
    ASSERT_EQ(A.particles.mass[i], B.particles.mass[j]) << "tag " << t;
    ASSERT_EQ(A.particles.vel[i].x, B.particles.vel[j].x) << "tag " << t;
    ASSERT_EQ(A.particles.spin[i], B.particles.spin[j]) << "tag " << t;
    ASSERT_EQ(A.groupNames[std::size_t(A.particles.group[i])],
              B.groupNames[std::size_t(B.particles.group[j])])
        << "tag " << t;
  }
  // The same bonds: pairs, kinds, models, coefficients, in the same order.
  const SpecimenRows back = specimenRows(B);
  ASSERT_EQ(rows.bonds.size(), back.bonds.size());
  std::size_t kinds[3] = {0, 0, 0};
  for (std::size_t k = 0; k < rows.bonds.size(); ++k) {
    EXPECT_EQ(rows.bonds[k].tagI, back.bonds[k].tagI);
    EXPECT_EQ(rows.bonds[k].tagJ, back.bonds[k].tagJ);
    EXPECT_EQ(rows.bonds[k].kind, back.bonds[k].kind);
    EXPECT_EQ(rows.bonds[k].model, back.bonds[k].model);
    // Every coefficient of the law, bit for bit (the columns are the Coeffs).
    for (std::size_t c = 0; c < kBondColumnCount; ++c)
      EXPECT_EQ(rows.bonds[k].coeff[c], back.bonds[k].coeff[c]) << k << " " << kBondColumnNames[c];
    kinds[0] += rows.bonds[k].kind == "fibre";
    kinds[1] += rows.bonds[k].kind == "matrix";
    kinds[2] += rows.bonds[k].kind == "interface";
  }
  EXPECT_GT(kinds[0], 0u);
  EXPECT_GT(kinds[1], 0u);
  EXPECT_GT(kinds[2], 0u);
  forEachStore(A.bonds, [&](const auto& sa) {
    using S = std::decay_t<decltype(sa)>;
    const S& sb = std::get<S>(B.bonds);
    ASSERT_EQ(sa.size(), sb.size());
    for (std::size_t k = 0; k < sa.size(); ++k) EXPECT_EQ(sa.coeffs[k].kn, sb.coeffs[k].kn);
  });

  // The first steps: the same forces on every particle, within 1e-12 of the largest.
  EXPECT_EQ(A.dt, B.dt);
  resetEnergy(a.world);  // the stirred kinetic energy is the ledger's start, as a run's
  resetEnergy(b.world);
  for (int s = 0; s < 5; ++s) {
    ASSERT_EQ(step(a.world) & kStepFailure, 0u);
    ASSERT_EQ(step(b.world) & kStepFailure, 0u);
    Real scale = 0, scaleM = 0;
    for (std::size_t p = 0; p < A.particles.size(); ++p) {
      scale = std::max({scale, std::abs(A.particles.force[p].x), std::abs(A.particles.force[p].y)});
      scaleM = std::max(scaleM, std::abs(A.particles.moment[p]));
    }
    ASSERT_GT(scale, 0);
    ASSERT_GT(scaleM, 0);
    for (std::uint32_t t = 0; t < A.particles.size(); ++t) {
      const std::uint32_t i = A.particles.indexOf(t), j = B.particles.indexOf(t);
      ASSERT_NEAR(A.particles.force[i].x, B.particles.force[j].x, 1e-12 * scale) << "tag " << t;
      ASSERT_NEAR(A.particles.force[i].y, B.particles.force[j].y, 1e-12 * scale) << "tag " << t;
      ASSERT_NEAR(A.particles.moment[i], B.particles.moment[j], 1e-12 * scaleM) << "tag " << t;
      ASSERT_NEAR(A.particles.pos[i].x, B.particles.pos[j].x, 1e-12 * A.particles.radius[i]);
    }
  }
}

TEST_F(Exchange, WithoutBondListTheRulesBondByGap) {
  BuildResult a = build("packed.toml", std::string(kPacked) + kMaterials);
  ASSERT_TRUE(a.errors.empty());
  const SpecimenRows rows = specimenRows(a.world);
  write("particles.csv", formatParticlesCsv(rows.particles));
  BuildResult b = build("imported.toml", csvScenario("particles = \"particles.csv\"\n"));
  ASSERT_TRUE(b.errors.empty());
  const SpecimenRows back = specimenRows(b.world);
  ASSERT_EQ(rows.bonds.size(), back.bonds.size());
  for (std::size_t k = 0; k < rows.bonds.size(); ++k) {
    EXPECT_EQ(rows.bonds[k].tagI, back.bonds[k].tagI);
    EXPECT_EQ(rows.bonds[k].tagJ, back.bonds[k].tagJ);
  }
}

TEST_F(Exchange, RefusesAListAtItsFileAndLine) {
  // Bad values come back at the list's file and line, not the scenario's.
  write("particles.csv", "x,y,radius,group\n0,0,1e-6,fibre\n0,3e-6,-1e-6,matrix\n");
  BuildResult b = build("s.toml", csvScenario("particles = \"particles.csv\"\n"), true);
  EXPECT_TRUE(anyHas(b, (dir / "particles.csv").string() + ":3: column 'radius'")) << all(b);
  // A group that the scenario does not declare.
  write("particles.csv", "x,y,radius,group\n0,0,1e-6,fibre\n0,3e-6,1e-6,resin\n");
  b = build("s.toml", csvScenario("particles = \"particles.csv\"\n"), true);
  EXPECT_TRUE(anyHas(b, "particles.csv:3: column 'group': unknown group 'resin'")) << all(b);
}

TEST_F(Exchange, RefusesABondThatNoRuleMakes) {
  write("particles.csv", kFew);
  // No rule of kind "glue"; a rule of kind "matrix" for fibre-matrix neither.
  write("bonds.csv", "tag_i,tag_j,kind\n1,2,matrix\n0,1,glue\n2,0,matrix\n");
  BuildResult b = build("s.toml",
                        csvScenario("particles = \"particles.csv\"\nbonds = "
                                    "\"bonds.csv\"\n"),
                        true);
  EXPECT_TRUE(anyHas(b, "bonds.csv:3: column 'kind': no [[bonds.rule]] of kind 'glue'")) << all(b);
  EXPECT_TRUE(anyHas(b,
                     "bonds.csv:4: column 'kind': no [[bonds.rule]] of kind 'matrix' bonds "
                     "groups 'matrix' and 'fibre'"))
      << all(b);
  EXPECT_EQ(b.errors.size(), 2u) << all(b);
  // A model that is not the rule's.
  write("bonds.csv", "tag_i,tag_j,kind,model\n1,2,matrix,parallel_bond\n");
  b = build("s.toml", csvScenario("particles = \"particles.csv\"\nbonds = \"bonds.csv\"\n"), true);
  EXPECT_TRUE(anyHas(b, "bonds.csv:2: column 'model': the list says 'parallel_bond'")) << all(b);
  // Broken bonds are left out, the others made.
  write("bonds.csv", "tag_i,tag_j,kind,state\n1,2,matrix,yielded\n0,1,interface,broken\n");
  b = build("s.toml", csvScenario("particles = \"particles.csv\"\nbonds = \"bonds.csv\"\n"));
  EXPECT_EQ(specimenRows(b.world).bonds.size(), 1u);
}

TEST_F(Exchange, ParserRefusesGroupRegionsAndMissingFiles) {
  write("particles.csv", kFew);
  std::string text = csvScenario("particles = \"particles.csv\"\n");
  text.replace(text.find("material = \"glass\"\n"), 19,
               "material = \"glass\"\nregion = { shape = \"rectangle\", min = [0, 0], max = [1, "
               "1] }\n");
  BuildResult b = build("s.toml", text, true);
  EXPECT_TRUE(anyHas(b, "s.toml:6:")) << all(b);
  EXPECT_TRUE(anyHas(b,
                     "group[0].region: key 'region' does not apply with specimen.kind = "
                     "\"csv\""))
      << all(b);
  b = build("s.toml", csvScenario("particles = \"none.csv\"\n"), true);
  EXPECT_TRUE(anyHas(b, "specimen.particles: specimen file")) << all(b);
  EXPECT_TRUE(anyHas(b, "none.csv' does not exist")) << all(b);
  b = build("s.toml", csvScenario("particles = \".\"\n"), true);
  EXPECT_TRUE(anyHas(b, "is not a regular file")) << all(b);
  b = build("s.toml", csvScenario(""), true);
  EXPECT_TRUE(anyHas(b, "particles")) << all(b);
  // Keys of the other kinds do not apply, nor csv keys to them.
  b = build("s.toml", csvScenario("particles = \"particles.csv\"\nseed = 3\n"), true);
  EXPECT_TRUE(anyHas(b, "key 'seed' does not apply")) << all(b);
  b = build("p.toml", std::string(kPacked) + "bonds = \"b.csv\"\n" + kMaterials, true);
  EXPECT_TRUE(anyHas(b, "key 'bonds' does not apply")) << all(b);
}

TEST_F(Exchange, ResolvedScenarioReadsBackTheSame) {
  write("particles.csv", kFew);
  write("bonds.csv", "tag_i,tag_j,kind\n1,2,matrix\n");
  write("s.toml", csvScenario("particles = \"particles.csv\"\nbonds = \"bonds.csv\"\n"));
  const ParseResult first = parseScenario((dir / "s.toml").string(), {});
  ASSERT_TRUE(first.scenario);
  EXPECT_EQ(first.scenario->specimen.particles, (dir / "particles.csv").string());
  EXPECT_EQ(first.scenario->specimen.bonds, (dir / "bonds.csv").string());
  // The run folder's scenario.toml: elsewhere, naming the lists absolutely.
  fs::create_directories(dir / "run");
  write("run/scenario.toml", formatScenario(*first.scenario));
  const ParseResult again = parseScenario((dir / "run/scenario.toml").string(), {});
  ASSERT_TRUE(again.scenario) << formatDiagnostic(again.errors.front());
  EXPECT_EQ(again.scenario->specimen.particles, first.scenario->specimen.particles);
  EXPECT_EQ(again.scenario->specimen.bonds, first.scenario->specimen.bonds);
  ScenarioDef a = *first.scenario, b = *again.scenario;
  a.file = b.file = "";
  a.name = b.name = "";
  EXPECT_TRUE(a == b);
}

TEST_F(Exchange, RefusesBulkDensity) {
  write("particles.csv", kFew);
  std::string text = csvScenario("particles = \"particles.csv\"\n");
  text.replace(text.find("density = \"1200 kg/m^3\""), 23, "bulk_density = \"1000 kg/m^3\"");
  BuildResult b = build("s.toml", text, true);
  EXPECT_TRUE(anyHas(b, "gives bulk_density")) << all(b);
}

}  // namespace
// A specimen under load overlaps where its contacts carry force: two 1 um
// discs 0.5 % of a radius into each other (the state of a loaded run) are
// accepted by default, 2 % is refused with the key that would accept it, and
// accepted with that key raised. The same holds for a LAMMPS data file,
// which shares the check.
TEST_F(Exchange, OverlapsUpToMaxOverlapAreAcceptedBeyondThemRefusedNamingTheKey) {
  auto pair = [](double gap) {
    std::ostringstream x;
    x.precision(17);
    x << 2e-6 - gap;
    return "x,y,radius,group\n0,0,1e-6,fibre\n" + x.str() + ",0,1e-6,matrix\n";
  };
  write("loaded.csv", pair(0.005e-6));
  EXPECT_TRUE(build("a.toml", csvScenario("particles = \"loaded.csv\"\n")).errors.empty());
  write("pressed.csv", pair(0.02e-6));
  const BuildResult refused = build("b.toml", csvScenario("particles = \"pressed.csv\"\n"), true);
  ASSERT_EQ(refused.errors.size(), 1u) << all(refused);
  EXPECT_TRUE(anyHas(refused, "pressed.csv:3: particle (tag 1) overlaps particle of line 2"))
      << all(refused);
  EXPECT_TRUE(anyHas(refused, "at most 0.01 is allowed (specimen.max_overlap)")) << all(refused);
  EXPECT_TRUE(build("c.toml", csvScenario("particles = \"pressed.csv\"\nmax_overlap = 0.05\n"))
                  .errors.empty());
  const BuildResult misplaced =
      build("d.toml",
            "name = \"packed\"\n" + std::string(kGroups) +
                "[specimen]\nkind = \"hexagonal\"\nradius = \"1 um\"\nmax_overlap = 0.05\n"
                "region = { shape = \"rectangle\", min = [0, 0], max = [\"9 um\", \"9 um\"] }\n" +
                kMaterials,
            true);
  EXPECT_TRUE(anyHas(misplaced, "it is a key of kinds 'csv' and 'lammps'")) << all(misplaced);
}

}  // namespace debond
