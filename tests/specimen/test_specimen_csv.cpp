// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The particle and bond lists: what they read, and each refusal with its
// file, line and column.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

#include "specimen/specimen_csv.h"

namespace debond {
namespace {

CsvParticles particles(const std::string& text, CsvReadOptions o = {}) {
  return parseParticlesCsv(text, "p.csv", o);
}

// The one message of a refused file.
std::string onlyError(const std::vector<std::string>& errors) {
  EXPECT_EQ(errors.size(), 1u);
  return errors.empty() ? std::string() : errors.front();
}

bool has(const std::string& s, const std::string& part) {
  return s.find(part) != std::string::npos;
}

const char* const kTwo =
    "# two touching discs\n"
    "group, radius, y, x, tag, vx, vy, spin\n"
    "\n"
    "matrix, 1e-6, 0, 0, 7, 0.5, -0.25, 3\n"
    "fibre, 2e-6, 0, 3e-6, 2, 0, 0, 0\n";

TEST(SpecimenCsv, ReadsColumnsInAnyOrderSortedByTag) {
  const CsvParticles p = particles(kTwo);
  ASSERT_TRUE(p.errors.empty()) << p.errors.front();
  ASSERT_EQ(p.rows.size(), 2u);
  EXPECT_EQ(p.rows[0].tag, 2u);
  EXPECT_EQ(p.rows[0].group, "fibre");
  EXPECT_EQ(p.rows[0].pos.x, 3e-6);
  EXPECT_EQ(p.rows[0].radius, 2e-6);
  EXPECT_EQ(p.rows[0].line, 5);
  EXPECT_EQ(p.rows[1].tag, 7u);
  EXPECT_EQ(p.rows[1].vel.x, 0.5);
  EXPECT_EQ(p.rows[1].vel.y, -0.25);
  EXPECT_EQ(p.rows[1].spin, 3);
}

TEST(SpecimenCsv, OptionalColumnsDefault) {
  const CsvParticles p = particles("x,y,radius,group\n0,0,1,a\n5,0,1,a\n");
  ASSERT_TRUE(p.errors.empty());
  EXPECT_EQ(p.rows[0].tag, 0u);
  EXPECT_EQ(p.rows[1].tag, 1u);
  EXPECT_EQ(p.rows[1].vel.x, 0);
  EXPECT_EQ(p.rows[1].spin, 0);
}

TEST(SpecimenCsv, SeventeenDigitsReadBackExactly) {
  CsvParticle a;
  a.pos = {0.1 + 1e-17, 1.0 / 3};
  a.radius = 2.0 / 7 * 1e-6;
  a.group = "g";
  a.tag = 0;
  a.vel = {1e-300, -2.5e7};
  a.spin = 1.0 / 9;
  const std::string text = formatParticlesCsv(std::span(&a, 1));
  const CsvParticles p = particles(text);
  ASSERT_TRUE(p.errors.empty());
  EXPECT_EQ(p.rows[0].pos.x, a.pos.x);
  EXPECT_EQ(p.rows[0].pos.y, a.pos.y);
  EXPECT_EQ(p.rows[0].radius, a.radius);
  EXPECT_EQ(p.rows[0].vel.x, a.vel.x);
  EXPECT_EQ(p.rows[0].vel.y, a.vel.y);
  EXPECT_EQ(p.rows[0].spin, a.spin);
}

TEST(SpecimenCsv, RefusesMissingRequiredColumn) {
  const std::string e = onlyError(particles("# c\nx,y,group\n0,0,a\n").errors);
  EXPECT_TRUE(has(e, "p.csv:2: column 'radius': missing required column")) << e;
}

TEST(SpecimenCsv, RefusesUnknownAndRepeatedColumn) {
  std::string e = onlyError(particles("x,y,radius,group,mass\n0,0,1,a,2\n").errors);
  EXPECT_TRUE(has(e, "p.csv:1: column 'mass': unknown column")) << e;
  e = onlyError(particles("x,y,radius,group,x\n0,0,1,a,2\n").errors);
  EXPECT_TRUE(has(e, "p.csv:1: column 'x': column given twice")) << e;
}

TEST(SpecimenCsv, RefusesNonNumericAndNonFinite) {
  std::string e = onlyError(particles("x,y,radius,group\n0,0,1,a\n0,abc,1,a\n").errors);
  EXPECT_TRUE(has(e, "p.csv:3: column 'y': 'abc' is not a number")) << e;
  e = onlyError(particles("x,y,radius,group\n1e-6 m,0,1,a\n").errors);
  EXPECT_TRUE(has(e, "p.csv:2: column 'x'")) << e;
  for (const char* bad : {"inf", "nan", "-inf", "1e999"}) {
    e = onlyError(
        particles(std::string("x,y,radius,group\n0,0,1,a\n9,0,1,a\n0,") + bad + ",1,a\n").errors);
    EXPECT_TRUE(has(e, "p.csv:4: column 'y'")) << e;
  }
}

TEST(SpecimenCsv, RefusesNonPositiveRadius) {
  for (const char* r : {"0", "-1e-6"}) {
    const std::string e =
        onlyError(particles(std::string("x,y,radius,group\n0,0,") + r + ",a\n").errors);
    EXPECT_TRUE(has(e, "p.csv:2: column 'radius': radius")) << e;
    EXPECT_TRUE(has(e, "must be > 0")) << e;
  }
}

TEST(SpecimenCsv, RefusesWrongFieldCount) {
  const std::string e = onlyError(particles("x,y,radius,group\n0,0,1\n").errors);
  EXPECT_TRUE(has(e, "p.csv:2: 3 fields where the header (line 1) names 4")) << e;
}

TEST(SpecimenCsv, RefusesDuplicateAndBadTag) {
  std::string e =
      onlyError(particles("x,y,radius,group,tag\n0,0,1,a,4\n5,0,1,a,3\n10,0,1,a,4\n").errors);
  EXPECT_TRUE(has(e, "p.csv:4: column 'tag': tag 4 is already used on line 2")) << e;
  for (const char* bad : {"-1", "1.5", "4294967296", "x"}) {
    e = onlyError(particles(std::string("x,y,radius,group,tag\n0,0,1,a,") + bad + "\n").errors);
    EXPECT_TRUE(has(e, "p.csv:2: column 'tag'")) << e;
  }
}

TEST(SpecimenCsv, RefusesUnknownGroup) {
  CsvReadOptions o;
  o.groups = {"fibre", "matrix"};
  EXPECT_TRUE(particles(kTwo, o).errors.empty());
  const std::string e = onlyError(particles("x,y,radius,group\n0,0,1,fiber\n", o).errors);
  EXPECT_TRUE(has(e, "p.csv:2: column 'group': unknown group 'fiber'")) << e;
}

TEST(SpecimenCsv, RefusesOverlapBeyondToleranceNamingBothRows) {
  // Radii 1 and 2: the default tolerance, 1e-2 of the smaller radius, is 1e-2.
  const auto at = [](const char* x) {
    return std::string("x,y,radius,group\n0,0,1,a\n20,0,1,a\n") + x + ",0,2,a\n";
  };
  EXPECT_TRUE(particles(at("2.995")).errors.empty());             // overlap 5e-3
  const std::string e = onlyError(particles(at("2.98")).errors);  // overlap 2e-2
  EXPECT_TRUE(has(e, "p.csv:4: particle (tag 2) overlaps particle of line 2 (tag 0)")) << e;
}

TEST(SpecimenCsv, FindsOverlapsAcrossCellsAndInAColumn) {
  // Cells are 2 r_max wide: these two lie in neighbouring cells, diagonally.
  std::string e =
      onlyError(particles("x,y,radius,group\n0,0,1,a\n1.999,1.999,1,a\n3.40,3.40,1,a\n").errors);
  EXPECT_TRUE(has(e, "p.csv:4: particle (tag 2) overlaps particle of line 3 (tag 1)")) << e;
  // A column of touching discs, one pair of them overlapping.
  std::string text = "x,y,radius,group\n";
  for (int k = 0; k < 50; ++k) text += "0," + std::to_string(2 * k) + ",1,a\n";
  EXPECT_TRUE(particles(text).errors.empty());
  text += "0,98.5,1,a\n";
  e = onlyError(particles(text).errors);
  EXPECT_TRUE(has(e, "p.csv:52: particle (tag 50) overlaps particle of line")) << e;
}

TEST(SpecimenCsv, RefusesMoreRowsThanTheLimit) {
  CsvReadOptions o;
  o.maxRows = 2;
  EXPECT_TRUE(particles("x,y,radius,group\n0,0,1,a\n5,0,1,a\n", o).errors.empty());
  const std::string e =
      onlyError(particles("x,y,radius,group\n0,0,1,a\n5,0,1,a\n9,0,1,a\n", o).errors);
  EXPECT_TRUE(has(e, "p.csv:4: more than 2 particles, the limit")) << e;
}

TEST(SpecimenCsv, RefusesEmptyFileAndHeaderOnly) {
  std::string e = onlyError(particles("").errors);
  EXPECT_TRUE(has(e, "p.csv:1: the file is empty")) << e;
  e = onlyError(particles("# only a comment\n\n").errors);
  EXPECT_TRUE(has(e, "p.csv:2: the file is empty")) << e;
  e = onlyError(particles("x,y,radius,group\n").errors);
  EXPECT_TRUE(has(e, "lists no particles")) << e;
}

TEST(SpecimenCsv, RefusesTextOverSizeLimit) {
  CsvReadOptions o;
  o.maxBytes = 20;
  const std::string e = onlyError(particles("x,y,radius,group\n0,0,1,a\n", o).errors);
  EXPECT_TRUE(has(e, "p.csv: the file has 25 bytes, more than the limit of 20 bytes")) << e;
}

TEST(SpecimenCsv, FileReaderRefusesMissingDirectoryAndLarge) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("debond-csv-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  std::string e = onlyError(readParticlesCsv(dir / "none.csv").errors);
  EXPECT_TRUE(has(e, "does not exist")) << e;
  e = onlyError(readParticlesCsv(dir).errors);
  EXPECT_TRUE(has(e, "not a regular file")) << e;
  std::ofstream(dir / "p.csv") << "x,y,radius,group\n0,0,1,a\n";
  CsvReadOptions o;
  EXPECT_TRUE(readParticlesCsv(dir / "p.csv", o).errors.empty());
  o.maxBytes = 10;
  e = onlyError(readParticlesCsv(dir / "p.csv", o).errors);
  EXPECT_TRUE(has(e, "more than the limit of 10 bytes")) << e;
  std::filesystem::remove_all(dir);
}

TEST(SpecimenCsv, StopsAfterTwentyErrors) {
  std::string text = "x,y,radius,group\n";
  for (int k = 0; k < 100; ++k) text += "a,0,1,g\n";
  EXPECT_EQ(particles(text).errors.size(), 21u);
}

CsvBonds bonds(const std::string& text) {
  static const CsvParticles p = particles(kTwo);
  return parseBondsCsv(text, "b.csv", p);
}

TEST(SpecimenCsv, ReadsBonds) {
  const CsvBonds b = bonds("kind,tag_j,tag_i\n# one\ninterface,7,2\n");
  ASSERT_TRUE(b.errors.empty()) << b.errors.front();
  ASSERT_EQ(b.rows.size(), 1u);
  EXPECT_EQ(b.rows[0].tagI, 2u);
  EXPECT_EQ(b.rows[0].tagJ, 7u);
  EXPECT_EQ(b.rows[0].kind, "interface");
  EXPECT_EQ(b.rows[0].line, 3);
  // The export's own columns are read back.
  const CsvBond row{2, 7, "interface", "softening_bond", "yielded", 0};
  const CsvBonds c = bonds(formatBondsCsv(std::span(&row, 1)));
  ASSERT_TRUE(c.errors.empty());
  EXPECT_EQ(c.rows[0].model, "softening_bond");
  EXPECT_EQ(c.rows[0].state, "yielded");
}

TEST(SpecimenCsv, RefusesBadBonds) {
  std::string e = onlyError(bonds("tag_i,tag_j\n2,7\n").errors);
  EXPECT_TRUE(has(e, "b.csv:1: column 'kind': missing required column")) << e;
  e = onlyError(bonds("tag_i,tag_j,kind,stiffness\n2,7,a,1\n").errors);
  EXPECT_TRUE(has(e, "b.csv:1: column 'stiffness': unknown column")) << e;
  e = onlyError(bonds("tag_i,tag_j,kind\n2,7,a\n2,5,a\n").errors);
  EXPECT_TRUE(has(e, "b.csv:3: column 'tag_j': no particle of p.csv has tag 5")) << e;
  e = onlyError(bonds("tag_i,tag_j,kind\n7,7,a\n").errors);
  EXPECT_TRUE(has(e, "b.csv:2: column 'tag_j': a bond of particle 7 with itself")) << e;
  e = onlyError(bonds("tag_i,tag_j,kind\n2,7,a\n7,2,b\n").errors);
  EXPECT_TRUE(has(e, "b.csv:3: the pair of tags 2 and 7 is already bonded on line 2")) << e;
  e = onlyError(bonds("tag_i,tag_j,kind,state\n2,7,a,cracked\n").errors);
  EXPECT_TRUE(has(e, "b.csv:2: column 'state': 'cracked' is not a bond state")) << e;
  e = onlyError(bonds("tag_i,tag_j,kind\n2,x7,a\n").errors);
  EXPECT_TRUE(has(e, "b.csv:2: column 'tag_j': 'x7' is not a tag")) << e;
  e = onlyError(bonds("").errors);
  EXPECT_TRUE(has(e, "b.csv:1: the file is empty")) << e;
}

}  // namespace
}  // namespace debond
