// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// A bond law owns its scenario keys (laws/param_keys.h): a law defined here
// alone, registered in a model list beside the real ones as laws/law_table.h
// registers those, gets its [[bonds.rule]] keys read with units, bounds and
// file:line errors, and written back, by the parser's and the formatter's
// templates (scenario/bond_keys.h), without an edit anywhere else.
#include <gtest/gtest.h>

#include <string>
#include <variant>

#include "scenario/bond_keys.h"

namespace debond {
namespace {

/// Linear elastic, brittle in tension: Fn = -Kn (opening), breaks at `breakForce`.
struct TestBond {
  static constexpr std::string_view kName = "test_bond";
  static constexpr bool kReplacesContact = true;

  struct Params {
    Real stiffness = 0;   ///< Kn (unit: N/m), > 0
    Real breakForce = 0;  ///< tension at which it breaks (unit: N), > 0

    template <class V>
    static void keys(V& v, Params& p) {
      v.key({"stiffness", ParamUnit::Stiffness, ParamRange::positive(), ParamNeed::Required},
            p.stiffness);
      v.key({"break_force", ParamUnit::Force, ParamRange::positive(), ParamNeed::Required},
            p.breakForce);
    }
    std::vector<std::string> validate() const { return {}; }
    friend bool operator==(const Params&, const Params&) = default;
  };
  struct Coeffs {
    Real kn = 0, fc = 0;
  };
  static Coeffs derive(const Params& p, Real, Real, Real) { return {p.stiffness, p.breakForce}; }
  static BondStepResult step(const Coeffs& c, const ContactFrame& f, BondState& s) {
    BondStepResult r;
    if (s.status == BondStatus::Broken) return r;
    s.normal += c.kn * f.dUn;
    if (-s.normal >= c.fc) {
      s = {};
      s.status = BondStatus::Broken;
      r.broke = true;
      return r;
    }
    r.force.normal = s.normal;
    return r;
  }
  static Real strainEnergy(const Coeffs& c, const BondState& s) {
    return 0.5 * s.normal * s.normal / c.kn;
  }
  static Real stiffness(const Coeffs& c) { return c.kn; }
  static Real rotStiffness(const Coeffs&) { return 0; }
};
static_assert(BondModel<TestBond> && RotationalStiffness<TestBond>);

using TestLaws = BondModelList<ContactBond, ParallelBond, SofteningBond, TestBond>;
static_assert(TestLaws::namesUnique());

struct Rule {
  TestLaws::Params params;
  std::string model;
  std::vector<Diagnostic> errors;
};

// Reads a rule's `model` and its law's keys as readRule does, then finish().
Rule readRule(const std::string& text) {
  Rule out;
  const toml::table table = toml::parse(std::string_view(text), std::string_view("rule.toml"));
  DiagnosticSink sink("rule.toml");
  TableReader r(sink, table, "bonds.rule[0]");
  const bool has = r.choice("model", out.model, bondModelChoices<TestLaws>(), Need::Required);
  readBondLawKeys<TestLaws>(r, has ? std::string_view(out.model) : std::string_view(), out.params);
  r.finish();
  out.errors = sink.list();
  return out;
}

std::string errorsOf(const Rule& r) {
  std::string s;
  for (const Diagnostic& d : r.errors) s += formatDiagnostic(d) + "\n";
  return s;
}

TEST(ScenarioBondLawKeys, ALawOfTheTestAloneIsReadInSiUnits) {
  const Rule r =
      readRule("model = \"test_bond\"\nstiffness = \"2000 N/m\"\nbreak_force = \"3 mN\"\n");
  ASSERT_TRUE(r.errors.empty()) << errorsOf(r);
  ASSERT_TRUE(std::holds_alternative<TestBond::Params>(r.params));
  const auto& p = std::get<TestBond::Params>(r.params);
  EXPECT_EQ(p.stiffness, 2000);
  EXPECT_EQ(p.breakForce, 3e-3);
}

TEST(ScenarioBondLawKeys, AMissingKeyIsAnErrorAtTheRule) {
  const Rule r = readRule("model = \"test_bond\"\nstiffness = 1e6\n");
  ASSERT_EQ(r.errors.size(), 1u) << errorsOf(r);
  EXPECT_EQ(r.errors[0].file, "rule.toml");
  EXPECT_EQ(r.errors[0].line, 1);
  EXPECT_NE(r.errors[0].message.find("break_force"), std::string::npos) << errorsOf(r);
}

TEST(ScenarioBondLawKeys, AWrongUnitIsAnErrorAtItsLine) {
  const Rule r = readRule("model = \"test_bond\"\nstiffness = 1e6\nbreak_force = \"3 MPa\"\n");
  ASSERT_EQ(r.errors.size(), 1u) << errorsOf(r);
  EXPECT_EQ(r.errors[0].line, 3);
  EXPECT_EQ(r.errors[0].key, "bonds.rule[0].break_force");
  EXPECT_NE(r.errors[0].message.find("MPa"), std::string::npos) << errorsOf(r);
}

TEST(ScenarioBondLawKeys, AValueOutOfItsRangeIsAnErrorAtItsLine) {
  const Rule r = readRule("model = \"test_bond\"\nstiffness = -1\nbreak_force = 1\n");
  ASSERT_EQ(r.errors.size(), 1u) << errorsOf(r);
  EXPECT_EQ(r.errors[0].line, 2);
  EXPECT_NE(r.errors[0].message.find("> 0"), std::string::npos) << errorsOf(r);
}

TEST(ScenarioBondLawKeys, AKeyOfAnotherLawNamesTheLawItBelongsTo) {
  {
    const Rule r =
        readRule("model = \"test_bond\"\nstiffness = 1e6\nbreak_force = 1\ncohesion = 1e6\n");
    ASSERT_EQ(r.errors.size(), 1u) << errorsOf(r);
    EXPECT_EQ(r.errors[0].line, 4);
    EXPECT_NE(r.errors[0].message.find("parallel_bond"), std::string::npos) << errorsOf(r);
  }
  {  // and the test law's own key in a rule of a real law
    const Rule r = readRule(
        "model = \"contact_bond\"\nstiffness = 1e6\ntensile_strength = 1\nshear_strength = 1\n"
        "break_force = 1\n");
    ASSERT_EQ(r.errors.size(), 1u) << errorsOf(r);
    EXPECT_EQ(r.errors[0].line, 5);
    EXPECT_NE(r.errors[0].message.find("test_bond"), std::string::npos) << errorsOf(r);
  }
}

TEST(ScenarioBondLawKeys, TheFormatterWritesTheLawsKeysBackToTheSameParameters) {
  const TestLaws::Params given = TestBond::Params{.stiffness = 2500, .breakForce = 0.1};
  std::string text = "model = \"test_bond\"\n";
  writeBondLawKeys(given,
                   [&](std::string_view key, const std::string& value, std::string_view unit) {
                     text += std::string(key) + " = " + value + "  # " + std::string(unit) + "\n";
                   });
  EXPECT_NE(text.find("stiffness = 2500  # N/m\n"), std::string::npos) << text;
  EXPECT_NE(text.find("break_force = 0.1  # N\n"), std::string::npos) << text;
  const Rule back = readRule(text);
  ASSERT_TRUE(back.errors.empty()) << errorsOf(back) << text;
  EXPECT_EQ(back.params, given);
}

}  // namespace
}  // namespace debond
