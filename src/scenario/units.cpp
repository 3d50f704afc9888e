// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The unit table and the quantity-string parser of units.h. The table is the
// one listed in docs/scenarios.md; keep them in step. A quantity is a decimal
// number (as std::from_chars reads it, with an optional leading '+'),
// optional spaces, and a unit symbol matched exactly (case matters: "mm" is
// not "Mm").
#include "scenario/units.h"

#include <fmt/format.h>

#include <charconv>
#include <cmath>

namespace debond {

namespace {

constexpr Dimension kL{1, 0, 0, 0}, kT{0, 0, 1, 0}, kV{1, 0, -1, 0}, kAcc{1, 0, -2, 0},
    kP{-1, 1, -2, 0}, kF{1, 1, -2, 0}, kK{0, 1, -2, 0}, kKa{-2, 1, -2, 0}, kRho{-3, 1, 0, 0},
    kRate{0, 0, -1, 0}, kAng{0, 0, 0, 1}, kSpin{0, 0, -1, 1};

// The name of a dimension for messages: the first quantity kind that has it.
std::string_view dimensionName(Dimension d) {
  for (const QuantityKind* k :
       {&quantity::kNumber, &quantity::kLength, &quantity::kTime, &quantity::kVelocity,
        &quantity::kAcceleration, &quantity::kPressure, &quantity::kForce, &quantity::kStiffness,
        &quantity::kStiffnessPerArea, &quantity::kDensity, &quantity::kRate, &quantity::kAngleDeg,
        &quantity::kAngularVelocity})
    if (k->dimension == d) return k->name;
  return "quantity";
}

// "a length", "an angle".
std::string withArticle(std::string_view name) {
  const bool vowel =
      !name.empty() && std::string_view("aeiou").find(name.front()) != std::string_view::npos;
  return fmt::format("{} {}", vowel ? "an" : "a", name);
}

// The decimal number `digits` (as from_chars accepted it) times 10^shift,
// converted once: "14.17" with shift -6 reads "14.17e-6".
double shiftDecimal(std::string_view digits, int shift) {
  int exponent = 0;
  const std::size_t e = digits.find_first_of("eE");
  if (e != std::string_view::npos) {
    std::from_chars(digits.data() + e + 1, digits.data() + digits.size(), exponent);
    digits = digits.substr(0, e);
  }
  const std::string text = fmt::format("{}e{}", digits, exponent + shift);
  double value = 0;
  std::from_chars(text.data(), text.data() + text.size(), value);
  return value;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

}  // namespace

const std::vector<UnitInfo>& unitTable() {
  // Micro is accepted as "u", as the micro sign U+00B5 and as Greek mu U+03BC.
  static const std::vector<UnitInfo> table = {
      {"m", 0, kL},
      {"mm", -3, kL},
      {"um", -6, kL},
      {"\u00b5m", -6, kL},
      {"\u03bcm", -6, kL},
      {"nm", -9, kL},
      {"s", 0, kT},
      {"ms", -3, kT},
      {"us", -6, kT},
      {"\u00b5s", -6, kT},
      {"ns", -9, kT},
      {"m/s", 0, kV},
      {"mm/s", -3, kV},
      {"m/s^2", 0, kAcc},
      {"Pa", 0, kP},
      {"kPa", 3, kP},
      {"MPa", 6, kP},
      {"GPa", 9, kP},
      {"N", 0, kF},
      {"mN", -3, kF},
      {"uN", -6, kF},
      {"\u00b5N", -6, kF},
      {"kN", 3, kF},
      {"N/m", 0, kK},
      {"J/m^2", 0, kK},
      {"Pa/m", 0, kKa},
      {"kg/m^3", 0, kRho},
      {"1/s", 0, kRate},
      {"deg", 0, kAng, kPi / 180},
      {"rad", 0, kAng},
      {"rad/s", 0, kSpin},
  };
  return table;
}

std::string unitsOf(Dimension d) {
  std::vector<std::string_view> symbols;
  for (const UnitInfo& u : unitTable())
    if (u.dimension == d && u.symbol.find('\xc2') == std::string_view::npos &&
        u.symbol.find('\xce') == std::string_view::npos)  // list the ASCII spellings only
      symbols.push_back(u.symbol);
  std::string out;
  for (std::size_t i = 0; i < symbols.size(); ++i) {
    if (i > 0) out += i + 1 == symbols.size() ? " or " : ", ";
    out += symbols[i];
  }
  return out;
}

std::variant<Real, std::string> parseQuantity(std::string_view text, const QuantityKind& kind) {
  const std::string_view s = trim(text);
  std::string_view number = s;
  if (!number.empty() && number.front() == '+') number.remove_prefix(1);
  double value = 0;
  const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), value);
  if (kind.dimension == Dimension{}) {
    double plain = 0;
    const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), plain);
    if (ec == std::errc() && end == number.data() + number.size())
      return fmt::format("'{}' is a string; write the number without quotes", text);
    return fmt::format("expected a number, got the string '{}'", text);
  }
  const std::string example = fmt::format(" such as '1 {}'", kind.unit);
  if (ec != std::errc() || end == number.data())
    return fmt::format("'{}' is not a quantity: write a number, or a number and a unit{}", text,
                       example);
  if (!std::isfinite(value)) return fmt::format("'{}' is not a finite number", text);
  const std::string_view unit = trim(number.substr(static_cast<std::size_t>(end - number.data())));
  if (unit.empty())
    return fmt::format("'{}' has no unit; write a plain number in {} or add a unit{}", text,
                       kind.unit, example);
  for (const UnitInfo& u : unitTable()) {
    if (u.symbol != unit) continue;
    if (!(u.dimension == kind.dimension))
      return fmt::format("'{}' is {}, but this key takes {} ({}): use {}", text,
                         withArticle(dimensionName(u.dimension)), withArticle(kind.name), kind.unit,
                         unitsOf(kind.dimension));
    if (u.pow10 == 0) return value * u.factor;
    return shiftDecimal(number.substr(0, static_cast<std::size_t>(end - number.data())), u.pow10) *
           u.factor;
  }
  return fmt::format("unknown unit '{}' in '{}': for {} use {}", unit, text, withArticle(kind.name),
                     unitsOf(kind.dimension));
}

}  // namespace debond
