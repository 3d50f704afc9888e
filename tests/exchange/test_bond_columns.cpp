// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Per-bond coefficients of a bond list, in force units (docs/exchange.md):
// a bond given kn carries kn delta for a stretch delta whatever its rule
// says per area; an unset shear and bending stiffness follow kn as the rule's
// would; a bad value or a column of another model is refused at its file,
// line and column; a list with its own coefficients exported and read back
// gives the same coefficients bit for bit.
#include "exchange_fixture.h"

namespace debond {
namespace {

using namespace exchange_test;

// Three touching pairs, far apart: fibre-fibre (parallel_bond), matrix-matrix
// (softening_bond) and fibre-matrix (contact_bond, kind "interface").
const char* const kPairs =
    "x,y,radius,group,tag\n"
    "0,0,1e-6,fibre,0\n"
    "2e-6,0,1e-6,fibre,1\n"
    "0,10e-6,1e-6,matrix,2\n"
    "2e-6,10e-6,1e-6,matrix,3\n"
    "0,20e-6,1e-6,fibre,4\n"
    "2e-6,20e-6,1e-6,matrix,5\n";

const std::string kLists = "particles = \"particles.csv\"\nbonds = \"bonds.csv\"\n";

/// The bond row of the pair (ti, tj) in a world's export.
CsvBond rowOf(const World& w, std::uint32_t ti, std::uint32_t tj) {
  for (const CsvBond& b : specimenRows(w).bonds)
    if (b.tagI == ti && b.tagJ == tj) return b;
  ADD_FAILURE() << "no bond " << ti << "-" << tj;
  return {};
}

Real col(const CsvBond& b, BondColumn c) { return b.coeff[std::size_t(c)].value_or(-1); }

TEST_F(Exchange, ABondGivenKnCarriesKnTimesItsStretch) {
  write("particles.csv", kPairs);
  write("bonds.csv",
        "tag_i,tag_j,kind,kn\n"
        "0,1,fibre,1000\n"
        "2,3,matrix,2000\n"
        "4,5,interface,3000\n");
  BuildResult b = build("s.toml", csvScenario(kLists));
  ASSERT_TRUE(b.errors.empty());
  World& w = b.world;
  // Unset ks follows kn by the rule's stiffness ratio (2.5 for the parallel
  // bond, 6 for the softening one, 1 for the contact bond); the parallel
  // bond's bending stiffness kn_b J = kn J / A = kn Rb^2 / 3 (Rb = 1 um).
  const CsvBond pb = rowOf(w, 0, 1), sb = rowOf(w, 2, 3), cb = rowOf(w, 4, 5);
  EXPECT_EQ(col(pb, BondColumn::Kn), 1000);
  EXPECT_DOUBLE_EQ(col(pb, BondColumn::Ks), 1000 / 2.5);
  EXPECT_NEAR(col(pb, BondColumn::KRot), 1000 * 1e-12 / 3, 1e-15 * 1000 * 1e-12);
  EXPECT_EQ(col(sb, BondColumn::Kn), 2000);
  EXPECT_DOUBLE_EQ(col(sb, BondColumn::Ks), 2000.0 / 6);
  EXPECT_EQ(col(cb, BondColumn::Kn), 3000);
  EXPECT_EQ(col(cb, BondColumn::Ks), 3000);
  // The rule's own strengths stay: the parallel bond's sigma_c A = 2 GPa x
  // 2 Rb t = 4 mN, the contact bond's 0.05 N.
  EXPECT_DOUBLE_EQ(col(pb, BondColumn::Fnc), 2e9 * 2e-6 * 1e-6);
  EXPECT_EQ(col(cb, BondColumn::Fnc), 0.05);

  // Stretch each pair by delta = v dt in one step: the bond's tension is kn delta.
  ParticleStore& P = w.particles;
  const Real v = 1e-3;
  for (std::uint32_t t : {1u, 3u, 5u}) P.vel[P.indexOf(t)] = {v, 0};
  const Real dt = w.dt;
  ASSERT_GT(dt, 0);
  ASSERT_EQ(step(w) & kStepFailure, 0u);
  const Real delta = v * dt;
  const auto tensionOf = [&](auto& store, std::uint32_t ti) {
    for (std::size_t k = 0; k < store.size(); ++k)
      if (store.tagI[k] == ti) return -store.state[k].normal;
    ADD_FAILURE() << "no bond of tag " << ti;
    return Real(0);
  };
  EXPECT_NEAR(tensionOf(std::get<BondStore<ParallelBond>>(w.bonds), 0), 1000 * delta,
              1e-12 * 1000 * delta);
  EXPECT_NEAR(tensionOf(std::get<BondStore<SofteningBond>>(w.bonds), 2), 2000 * delta,
              1e-12 * 2000 * delta);
  EXPECT_NEAR(tensionOf(std::get<BondStore<ContactBond>>(w.bonds), 4), 3000 * delta,
              1e-12 * 3000 * delta);
}

TEST_F(Exchange, WithoutColumnsTheRuleGivesTheParallelBondPerArea) {
  // The reference the columns replace: kn = kn_b A, kn_b = Eb / (Ri + Rj),
  // A = 2 Rb t, so 75 GPa / 2 um x 2 um x 1 um = 75 kN/m.
  write("particles.csv", kPairs);
  write("bonds.csv", "tag_i,tag_j,kind\n0,1,fibre\n");
  BuildResult b = build("s.toml", csvScenario(kLists));
  ASSERT_TRUE(b.errors.empty());
  EXPECT_DOUBLE_EQ(col(rowOf(b.world, 0, 1), BondColumn::Kn), 75e9 / 2e-6 * 2e-6 * 1e-6);
}

TEST_F(Exchange, RefusesABadCoefficientAtItsLineAndColumn) {
  write("particles.csv", kPairs);
  write("bonds.csv",
        "tag_i,tag_j,kind,kn,fs_c,moment_arm\n"
        "0,1,fibre,-5,,\n"
        "2,3,matrix,inf,,\n"
        "4,5,interface,1e3,abc,\n"
        "0,2,matrix,0,,\n"
        "1,3,matrix,,,-1\n");
  BuildResult b = build("s.toml", csvScenario(kLists), true);
  const std::string f = (dir / "bonds.csv").string();
  EXPECT_TRUE(anyHas(b, f + ":2: column 'kn': -5 must be > 0 (unit: N/m)")) << all(b);
  EXPECT_TRUE(anyHas(b, f + ":3: column 'kn': 'inf' is not a finite number")) << all(b);
  EXPECT_TRUE(anyHas(b, f + ":4: column 'fs_c': 'abc' is not a number")) << all(b);
  EXPECT_TRUE(anyHas(b, f + ":5: column 'kn': 0 must be > 0")) << all(b);
  EXPECT_TRUE(anyHas(b, f + ":6: column 'moment_arm': -1 must be >= 0 (unit: 1/m)")) << all(b);
  EXPECT_EQ(b.errors.size(), 5u) << all(b);

  // A column of another model: the rule decides, so set-up refuses it.
  write("bonds.csv",
        "tag_i,tag_j,kind,k_rot,up_max\n"
        "0,1,fibre,1e-9,\n"
        "2,3,matrix,1e-9,\n"
        "4,5,interface,,1e-6\n");
  b = build("s.toml", csvScenario(kLists), true);
  EXPECT_TRUE(anyHas(b, f + ":3: column 'k_rot': does not apply to the softening_bond")) << all(b);
  EXPECT_TRUE(anyHas(b, f + ":4: column 'up_max': does not apply to the contact_bond")) << all(b);
  EXPECT_EQ(b.errors.size(), 2u) << all(b);
}

TEST_F(Exchange, OwnCoefficientsComeBackBitForBit) {
  write("particles.csv", kPairs);
  // Every column of each model, with values no rule gives.
  write("bonds.csv",
        "tag_i,tag_j,kind,kn,ks,k_rot,fn_c,fs_c,moment_arm,tan_phi,up_max\n"
        "0,1,fibre,1234.5678901234567,345.6,7.1e-10,0.00123,0.00234,2.9e6,0.3,\n"
        "2,3,matrix,2222.2,1111.1,,0.0301,0.0402,,,3.3e-7\n"
        "4,5,interface,3333.3,0.1,,0.07,0.08,,,\n");
  BuildResult a = build("s.toml", csvScenario(kLists));
  ASSERT_TRUE(a.errors.empty());
  const CsvBond pb = rowOf(a.world, 0, 1);
  EXPECT_EQ(col(pb, BondColumn::Kn), 1234.5678901234567);
  EXPECT_EQ(col(pb, BondColumn::MomentArm), 2.9e6);
  EXPECT_EQ(col(pb, BondColumn::TanPhi), 0.3);
  EXPECT_EQ(col(rowOf(a.world, 2, 3), BondColumn::UpMax), 3.3e-7);
  EXPECT_EQ(col(rowOf(a.world, 4, 5), BondColumn::Ks), 0.1);
  // Export, and import the export under the same scenario.
  const SpecimenRows rows = specimenRows(a.world);
  fs::create_directories(dir / "again");
  std::ofstream(dir / "again/particles.csv") << formatParticlesCsv(rows.particles);
  std::ofstream(dir / "again/bonds.csv") << formatBondsCsv(rows.bonds);
  BuildResult b = build("again/s.toml", csvScenario(kLists));
  ASSERT_TRUE(b.errors.empty());
  const SpecimenRows back = specimenRows(b.world);
  ASSERT_EQ(back.bonds.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k)
    for (std::size_t c = 0; c < kBondColumnCount; ++c)
      EXPECT_EQ(rows.bonds[k].coeff[c], back.bonds[k].coeff[c]) << k << " " << kBondColumnNames[c];
  const auto& sa = std::get<BondStore<SofteningBond>>(a.world.bonds);
  const auto& sb = std::get<BondStore<SofteningBond>>(b.world.bonds);
  EXPECT_EQ(sa.coeffs[0].area, sb.coeffs[0].area);
}

}  // namespace
}  // namespace debond
