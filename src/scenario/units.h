// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Quantity strings in scenario files ("1.5 um", "60 GPa", "100 J/m^2"): a
// small, fixed table of unit symbols, each with its factor to SI and its
// dimension (exponents of length, mass, time and angle), and the quantity
// kinds that scenario keys declare (a length key, a pressure key, ...). A
// string is accepted for a key only when its unit has the key's dimension;
// N/m and J/m^2 share one dimension, so either is accepted for both. Plain
// numbers are in the key's plain unit: SI, except `*_deg` keys (degrees).
// No unit algebra: a unit not in the table is an error listing the table.
#pragma once

#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "core/vec2.h"

namespace debond {

/// Exponents of length (m), mass (kg), time (s) and plane angle (rad).
struct Dimension {
  int length = 0, mass = 0, time = 0, angle = 0;
  friend constexpr bool operator==(Dimension, Dimension) = default;
};

/// What a scenario key holds: its name for messages, its SI unit, its
/// dimension, and the factor that turns a plain number into SI.
struct QuantityKind {
  std::string_view name;  ///< "length", "pressure", ... ("number" when dimensionless)
  std::string_view unit;  ///< SI unit written in docs and messages ("" when none)
  Dimension dimension;
  Real plainScale = 1;  ///< a plain number times this is SI (pi/180 for degrees)
};

namespace quantity {
inline constexpr QuantityKind kNumber{"number", "", {}};
inline constexpr QuantityKind kLength{"length", "m", {1, 0, 0, 0}};
inline constexpr QuantityKind kTime{"time", "s", {0, 0, 1, 0}};
inline constexpr QuantityKind kVelocity{"velocity", "m/s", {1, 0, -1, 0}};
inline constexpr QuantityKind kAcceleration{"acceleration", "m/s^2", {1, 0, -2, 0}};
inline constexpr QuantityKind kPressure{"pressure", "Pa", {-1, 1, -2, 0}};
inline constexpr QuantityKind kForce{"force", "N", {1, 1, -2, 0}};
inline constexpr QuantityKind kStiffness{"stiffness", "N/m", {0, 1, -2, 0}};
inline constexpr QuantityKind kEnergyPerArea{"energy per area", "J/m^2", {0, 1, -2, 0}};
inline constexpr QuantityKind kStiffnessPerArea{"stiffness per area", "Pa/m", {-2, 1, -2, 0}};
inline constexpr QuantityKind kDensity{"density", "kg/m^3", {-3, 1, 0, 0}};
inline constexpr QuantityKind kRate{"rate", "1/s", {0, 0, -1, 0}};
inline constexpr QuantityKind kAngleDeg{"angle", "deg", {0, 0, 0, 1}, kPi / 180};
inline constexpr QuantityKind kAngularVelocity{"angular velocity", "rad/s", {0, 0, -1, 1}};
}  // namespace quantity

/// One entry of the unit table. Decimal units shift the number's decimal
/// exponent before it is converted to binary, so "50 um" is exactly the
/// double nearest 5e-5 (50 * 1e-6 would not be); others multiply.
struct UnitInfo {
  std::string_view symbol;  ///< as written after the number ("um", "GPa")
  int pow10;                ///< value in SI = number x 10^pow10 x factor
  Dimension dimension;
  Real factor = 1;  ///< non-decimal factor (degrees: pi/180)
};

/// The whole unit table, in the order the docs list it.
const std::vector<UnitInfo>& unitTable();

/// The symbols of every unit with this dimension, as "m, mm, um or nm".
std::string unitsOf(Dimension d);

/// Parses a quantity string such as "1.5 um" or "60GPa" for a key of kind
/// `kind`: returns the value in SI, or a message saying what is wrong
/// (not a number, no unit, unknown unit, or a unit of another dimension).
std::variant<Real, std::string> parseQuantity(std::string_view text, const QuantityKind& kind);

}  // namespace debond
