// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The small pieces of the scenario parser: quantity strings with units (SI
// values, exact decimal conversion, the dimension check and its messages),
// the edit distance behind "did you mean", and the diagnostic line format.
#include <gtest/gtest.h>

#include <variant>

#include "scenario/parse.h"
#include "scenario/suggest.h"
#include "scenario/units.h"

namespace debond {
namespace {

Real si(std::string_view text, const QuantityKind& kind) {
  auto q = parseQuantity(text, kind);
  if (const auto* message = std::get_if<std::string>(&q)) ADD_FAILURE() << text << ": " << *message;
  return std::holds_alternative<Real>(q) ? std::get<Real>(q) : 0;
}

std::string problem(std::string_view text, const QuantityKind& kind) {
  auto q = parseQuantity(text, kind);
  return std::holds_alternative<std::string>(q) ? std::get<std::string>(q) : "(accepted)";
}

TEST(ScenarioUnits, DecimalUnitsGiveTheNearestDouble) {
  // Exact equality: "1.5 um" must be the literal 1.5e-6, not 1.5 * 1e-6.
  EXPECT_EQ(si("1.5 um", quantity::kLength), 1.5e-6);
  EXPECT_EQ(si("50 um", quantity::kLength), 50e-6);
  EXPECT_EQ(si("14.17 um", quantity::kLength), 14.17e-6);
  EXPECT_EQ(si("1.5e-3 mm", quantity::kLength), 1.5e-6);
  EXPECT_EQ(si("2.5\u00b5m", quantity::kLength), 2.5e-6);
  EXPECT_EQ(si("2.5 \u03bcm", quantity::kLength), 2.5e-6);
  EXPECT_EQ(si("3 nm", quantity::kLength), 3e-9);
  EXPECT_EQ(si("+0.1 m/s", quantity::kVelocity), 0.1);
  EXPECT_EQ(si("20 mm/s", quantity::kVelocity), 0.02);
  EXPECT_EQ(si("60 GPa", quantity::kPressure), 60e9);
  EXPECT_EQ(si("62 MPa", quantity::kPressure), 62e6);
  EXPECT_EQ(si("-9.81 m/s^2", quantity::kAcceleration), -9.81);
  EXPECT_EQ(si("0.5 kN", quantity::kForce), 500);
  EXPECT_EQ(si("3 uN", quantity::kForce), 3e-6);
  EXPECT_EQ(si("2 ms", quantity::kTime), 2e-3);
  EXPECT_EQ(si("2540 kg/m^3", quantity::kDensity), 2540);
  EXPECT_EQ(si("2.4e16 Pa/m", quantity::kStiffnessPerArea), 2.4e16);
  EXPECT_EQ(si("2 1/s", quantity::kRate), 2);
  EXPECT_EQ(si("0.5 rad/s", quantity::kAngularVelocity), 0.5);
}

TEST(ScenarioUnits, SameDimensionDifferentNamesAreAccepted) {
  // J/m^2 and N/m are the same dimension (kg s^-2).
  EXPECT_EQ(si("100 J/m^2", quantity::kEnergyPerArea), 100);
  EXPECT_EQ(si("100 N/m", quantity::kEnergyPerArea), 100);
  EXPECT_EQ(si("1e6 N/m", quantity::kStiffness), 1e6);
}

TEST(ScenarioUnits, AnglesAreRadiansInside) {
  EXPECT_DOUBLE_EQ(si("7 deg", quantity::kAngleDeg), 7 * kPi / 180);
  EXPECT_EQ(si("0.25 rad", quantity::kAngleDeg), 0.25);
  EXPECT_EQ(quantity::kAngleDeg.plainScale, kPi / 180);
}

TEST(ScenarioUnits, WrongDimensionNamesTheExpectedUnit) {
  const std::string m = problem("3 GPa", quantity::kLength);
  EXPECT_NE(m.find("is a pressure"), std::string::npos) << m;
  EXPECT_NE(m.find("takes a length (m)"), std::string::npos) << m;
  EXPECT_NE(m.find("m, mm, um or nm"), std::string::npos) << m;
  EXPECT_NE(problem("100 J/m^2", quantity::kPressure).find("takes a pressure (Pa)"),
            std::string::npos);
  EXPECT_NE(problem("7 deg", quantity::kLength).find("is an angle"), std::string::npos);
}

TEST(ScenarioUnits, MalformedQuantitiesAreExplained) {
  EXPECT_NE(problem("1.5", quantity::kLength).find("has no unit"), std::string::npos);
  EXPECT_NE(problem("um", quantity::kLength).find("is not a quantity"), std::string::npos);
  EXPECT_NE(problem("1.5 UM", quantity::kLength).find("unknown unit 'UM'"), std::string::npos);
  EXPECT_NE(problem("1.5 Mm", quantity::kLength).find("unknown unit"), std::string::npos);
  EXPECT_NE(problem("0.2", quantity::kNumber).find("without quotes"), std::string::npos);
  EXPECT_NE(problem("lots", quantity::kNumber).find("expected a number"), std::string::npos);
}

TEST(ScenarioUnits, EveryUnitOfTheTableParses) {
  for (const UnitInfo& u : unitTable()) {
    const std::string text = "2 " + std::string(u.symbol);
    const QuantityKind kind{"test", u.symbol, u.dimension};
    auto q = parseQuantity(text, kind);
    ASSERT_TRUE(std::holds_alternative<Real>(q)) << text;
    EXPECT_GT(std::get<Real>(q), 0) << text;
  }
}

TEST(ScenarioSuggest, EditDistanceIsLevenshtein) {
  EXPECT_EQ(editDistance("", ""), 0);
  EXPECT_EQ(editDistance("radius_mn", "radius_min"), 1);
  EXPECT_EQ(editDistance("kitten", "sitting"), 3);
  EXPECT_EQ(editDistance("abc", ""), 3);
  EXPECT_EQ(editDistance("specimn", "specimen"), 1);
}

TEST(ScenarioSuggest, ClosestWithinThreeEdits) {
  const std::vector<std::string> keys = {"radius_min", "radius_max", "porosity", "seed"};
  EXPECT_EQ(closestMatch("radius_mn", keys), "radius_min");
  EXPECT_EQ(closestMatch("porsity", keys), "porosity");
  EXPECT_EQ(closestMatch("completely_else", keys), "");
  EXPECT_EQ(closestMatch("x", keys), "");  // never more edits than letters
  EXPECT_EQ(didYouMean("sed", keys), "; did you mean 'seed'?");
}

TEST(ScenarioDiagnostic, FormatIsFileLineColumnKeyMessage) {
  EXPECT_EQ(formatDiagnostic({"a.toml", 3, 7, "specimen.radius_min", "must be > 0"}),
            "a.toml:3:7: specimen.radius_min: must be > 0");
  EXPECT_EQ(formatDiagnostic({"a.toml", 1, 2, "", "syntax"}), "a.toml:1:2: syntax");
}

}  // namespace
}  // namespace debond
