// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// A LAMMPS data file (docs/exchange.md): a packed, bonded specimen written as
// atom style bpm/sphere and read back with specimen.kind = "lammps" is the
// same world (positions, radii, groups, bonds bit for bit); a hand-written
// sphere file with a scenario's type list reads; and each refusal names the
// file and line.
#include "exchange_fixture.h"
#include "specimen/specimen_lammps.h"

namespace debond {
namespace {

using namespace exchange_test;

std::string lammpsScenario(const std::string& specimen) {
  return "name = \"imported\"\n" + std::string(kGroups) + "\n[specimen]\nkind = \"lammps\"\n" +
         specimen + kMaterials;
}

TEST_F(Exchange, LammpsRoundTripGivesTheSameWorld) {
  BuildResult a = build("packed.toml", std::string(kPacked) + kMaterials);
  ASSERT_TRUE(a.errors.empty());
  stir(a.world);
  const SpecimenRows rows = specimenRows(a.world);
  write("specimen.data", formatLammpsData(rows.particles, rows.bonds, a.world.groupNames,
                                          a.world.bondKindNames, "test"));
  BuildResult b = build("imported.toml", lammpsScenario("data = \"specimen.data\"\n"));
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
    ASSERT_EQ(A.particles.vel[i].y, B.particles.vel[j].y) << "tag " << t;
    ASSERT_EQ(A.particles.spin[i], B.particles.spin[j]) << "tag " << t;
    ASSERT_EQ(A.groupNames[std::size_t(A.particles.group[i])],
              B.groupNames[std::size_t(B.particles.group[j])]);
  }
  const SpecimenRows back = specimenRows(B);
  ASSERT_EQ(rows.bonds.size(), back.bonds.size());
  ASSERT_GT(rows.bonds.size(), 100u);
  for (std::size_t k = 0; k < rows.bonds.size(); ++k) {
    EXPECT_EQ(rows.bonds[k].tagI, back.bonds[k].tagI);
    EXPECT_EQ(rows.bonds[k].tagJ, back.bonds[k].tagJ);
    EXPECT_EQ(rows.bonds[k].kind, back.bonds[k].kind);
    EXPECT_EQ(rows.bonds[k].model, back.bonds[k].model);
    for (std::size_t c = 0; c < kBondColumnCount; ++c)
      EXPECT_EQ(rows.bonds[k].coeff[c], back.bonds[k].coeff[c]) << k;
  }
}

// Four discs in the plane z = 1e-6, atom style sphere, groups from the scenario.
const char* const kSphere =
    "hand-written\n"
    "\n"
    "4 atoms\n"
    "2 atom types\n"
    "0 1e-5 xlo xhi\n"
    "0 1e-5 ylo yhi\n"
    "-1 1 zlo zhi\n"
    "\n"
    "Atoms # sphere\n"
    "\n"
    "1 1 2e-6 2540 0 0 1e-6\n"
    "2 1 2e-6 2540 2e-6 0 1e-6\n"
    "3 2 2e-6 1200 0 2e-6 1e-6\n"
    "4 2 2e-6 1200 2e-6 2e-6 1e-6 0 0 0\n";

TEST_F(Exchange, LammpsSphereFileWithTheScenarioTypes) {
  write("s.data", kSphere);
  BuildResult b = build("s.toml", lammpsScenario("data = \"s.data\"\natom_types = [\"fibre\", "
                                                 "\"matrix\"]\n"));
  ASSERT_TRUE(b.errors.empty());
  EXPECT_EQ(b.world.particles.size(), 4u);
  // No bonds in the file: the rules bond by the gap tolerance (4 touching pairs).
  EXPECT_EQ(specimenRows(b.world).bonds.size(), 4u);
}

TEST_F(Exchange, LammpsRefusesAtItsFileAndLine) {
  const std::string f = (dir / "s.data").string();
  const std::string types = "data = \"s.data\"\natom_types = [\"fibre\", \"matrix\"]\n";
  const auto refused = [&](std::string text, const std::string& part) {
    write("s.data", text);
    BuildResult b = build("s.toml", lammpsScenario(types), true);
    EXPECT_TRUE(anyHas(b, part)) << part << "\n" << all(b);
  };
  std::string t = kSphere;
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string s = t;
    s.replace(s.find(from), from.size(), to);
    return s;
  };
  refused(with("4 atoms", "5 atoms"), f + ":9: section 'atoms' has 4 lines where the header");
  refused(with("2 1 2e-6 2540 2e-6", "1 1 2e-6 2540 2e-6"), f + ":12: id 1 is already used");
  refused(with("1200 0 2e-6", "1200 0 1.5e-6"), f + ":13: particle (tag 3) overlaps");
  refused(with("2e-6 0 1e-6\n3", "2e-6 0 2e-6\n3"), f + ":12: z = 2e-06 m is not the plane");
  refused(with("Atoms # sphere\n\n", "Velocities\n\n"), f + ":15: the file has no Atoms section");
  refused(with("2540 0 0", "2000 0 0"), f + ":11: density 2000 kg/m^3 is not the 2540");
  refused(with("1 1 2e-6", "1 3 2e-6"), f + ":11: the atom type '3' is not an integer from 1 to 2");
  refused(with("2 atom types", "2 atom kinds"), f + ":4: unknown header line");
  refused(with("Atoms # sphere", "Atoms # full"), f + ":9: atom style 'full'");
  refused(with("4 atoms\n", "4 atoms\n1 bonds\n1 bond types\n") +
              "\nBond Type Labels\n\n1 matrix\n\nBonds\n\n1 1 3 7\n",
          f + ":24: no particle of " + f + " has id 7");
  refused(with("4 atoms\n", "4 atoms\n2 bonds\n1 bond types\n") +
              "\nBond Type Labels\n\n1 matrix\n\nBonds\n\n1 1 3 4\n",
          "section 'bonds' has 1 lines where the header counts 2 bonds");
  refused(with("4 atoms\n", "4 atoms\n1 bonds\n1 bond types\n"),
          "the header counts 1 bonds but there is no Bonds section");
  // Without atom_types and without labels: the type has no group.
  write("s.data", kSphere);
  BuildResult b = build("s.toml", lammpsScenario("data = \"s.data\"\n"), true);
  EXPECT_TRUE(anyHas(b, f + ":11: atom type 1 has no group")) << all(b);
  // A label naming no group of the scenario.
  write("s.data",
        with("Atoms # sphere", "Atom Type Labels\n\n1 glass\n2 matrix\n\nAtoms # sphere"));
  b = build("s.toml", lammpsScenario("data = \"s.data\"\n"), true);
  EXPECT_TRUE(anyHas(b, "unknown group 'glass'")) << all(b);
}

}  // namespace
}  // namespace debond
