// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The vocabulary with which a bond law describes its scenario keys, so that
// each law owns its keys: its Params has
//   template <class V> static void keys(V& v, Params& p)
// which calls v.key(ParamKey{...}, p.field) once per key, in the order the
// keys are read and written back, then v.exactlyOne(a, b) for two keys of
// which exactly one must be > 0 (0 counts as not given, as in validate()),
// and v.needs(key, other, why) for a key that is only meaningful with
// another. The scenario layer reads the keys with a visitor over its table
// reader (units, bounds, file:line errors), the formatter writes them back
// with another; neither knows any law by name. Nothing here depends on TOML.
#pragma once

#include <limits>
#include <string_view>

#include "core/vec2.h"

namespace debond {

/// The physical kind of a key's value; the scenario layer maps each to its
/// unit table (a quantity string must have this dimension).
enum class ParamUnit {
  Number,            ///< dimensionless
  Length,            ///< m
  Force,             ///< N
  Pressure,          ///< Pa
  Stiffness,         ///< N/m
  StiffnessPerArea,  ///< Pa/m
  EnergyPerArea,     ///< J/m^2
  AngleDeg,          ///< stored in rad, a plain number is in degrees
};

/// Allowed values of a key, in SI (radians for angles), open or closed ends.
struct ParamRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool loOpen = false, hiOpen = false;

  static constexpr ParamRange positive() {
    return {0, std::numeric_limits<double>::infinity(), true, false};
  }
  static constexpr ParamRange nonNegative() {
    return {0, std::numeric_limits<double>::infinity(), false, false};
  }
  static constexpr ParamRange between(double lo, double hi, bool loOpen, bool hiOpen) {
    return {lo, hi, loOpen, hiOpen};
  }
};

/// Whether a scenario must give the key.
enum class ParamNeed { Optional, Required };

/// One scenario key of a bond law.
struct ParamKey {
  std::string_view name;  ///< the scenario key, e.g. "tensile_strength"
  ParamUnit unit = ParamUnit::Number;
  ParamRange range = ParamRange::nonNegative();
  ParamNeed need = ParamNeed::Optional;
  std::string_view hint = {};    ///< appended to a wrong-value message ("; ... are stresses")
  std::string_view symbol = {};  ///< the written-back comment of a dimensionless key ("beta")
};

/// The stiffness keys of the laws whose stiffness is a modulus or a direct
/// stiffness (in `stiffnessUnit`), with an optional shear stiffness and a
/// stiffness ratio: modulus, stiffness, shear_stiffness, stiffness_ratio.
template <class V, class P>
void stiffnessKeys(V& v, P& p, ParamUnit stiffnessUnit) {
  v.key({.name = "modulus", .unit = ParamUnit::Pressure}, p.modulus);
  v.key({.name = "stiffness", .unit = stiffnessUnit}, p.normalStiffness);
  v.exactlyOne("modulus", "stiffness");
  v.key({.name = "shear_stiffness", .unit = stiffnessUnit}, p.shearStiffness);
  v.key({.name = "stiffness_ratio", .range = ParamRange::positive(), .symbol = "Kn / Ks"},
        p.stiffnessRatio);
}

}  // namespace debond
