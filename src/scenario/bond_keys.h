// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Internal to the parser and the formatter: the keys of a [[bonds.rule]] that
// belong to its bond model, read and written through the keys() that each
// law's Params declares (laws/param_keys.h). Templates over a list of models
// (laws/law_table.h) so that the scenario layer names no law: readRule and
// writeBond use BondModels, a test may add a law of its own. A key of another
// model of the list is an error naming the first model that has it.
#pragma once

#include <fmt/format.h>

#include <algorithm>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "laws/law_table.h"
#include "laws/param_keys.h"
#include "scenario/reader.h"

namespace debond {

/// The quantity kind (unit table, messages) of a law's key unit.
constexpr const QuantityKind& quantityOf(ParamUnit u) {
  switch (u) {
    case ParamUnit::Number:
      return quantity::kNumber;
    case ParamUnit::Length:
      return quantity::kLength;
    case ParamUnit::Force:
      return quantity::kForce;
    case ParamUnit::Pressure:
      return quantity::kPressure;
    case ParamUnit::Stiffness:
      return quantity::kStiffness;
    case ParamUnit::StiffnessPerArea:
      return quantity::kStiffnessPerArea;
    case ParamUnit::EnergyPerArea:
      return quantity::kEnergyPerArea;
    case ParamUnit::AngleDeg:
      return quantity::kAngleDeg;
  }
  return quantity::kNumber;
}

/// The shortest decimal that reads back to v, and an angle (rad) as the
/// shortest number of degrees that does (else a "... rad" string): as
/// formatScenario writes every real (defined in format.cpp).
std::string formatReal(Real v);
std::string formatDegrees(Real rad);

namespace bond_keys {

/// Visitor: the names of a law's keys.
struct Names {
  std::vector<std::string_view> names;
  void key(const ParamKey& k, Real&) { names.push_back(k.name); }
  void exactlyOne(std::string_view, std::string_view) {}
  void needs(std::string_view, std::string_view, std::string_view) {}
};

template <class M>
std::vector<std::string_view> namesOf() {
  typename M::Params p{};
  Names v;
  M::Params::keys(v, p);
  return v.names;
}

/// Visitor: reads each key from the rule's table with its unit and range.
class Reader {
 public:
  explicit Reader(TableReader& r) : m_r(r) {}

  void key(const ParamKey& k, Real& field) {
    const QuantityKind& kind = quantityOf(k.unit);
    const bool valid = m_r.real(
        k.name, field, kind, Bounds::range(k.range.lo, k.range.hi, k.range.loOpen, k.range.hiOpen),
        k.need == ParamNeed::Required ? Need::Required : Need::Optional, k.hint);
    m_read.push_back({k.name, kind.unit, &field, valid});
  }

  /// Exactly one of two keys (both read) must be > 0; judged only when each
  /// is absent or valid.
  void exactlyOne(std::string_view a, std::string_view b) {
    const Read& ra = find(a);
    const Read& rb = find(b);
    if (!(ra.valid || !m_r.has(a)) || !(rb.valid || !m_r.has(b))) return;
    const Real va = *ra.value, vb = *rb.value;
    if (va > 0 && vb > 0)
      m_r.error(b, fmt::format("give '{}' or '{}', not both", a, b));
    else if (!(va > 0) && !(vb > 0) && !m_r.has(a) && !m_r.has(b))
      m_r.error(
          a, fmt::format("missing '{}' ({}) or '{}' ({}) {}", a, ra.unit, b, rb.unit, m_r.where()));
    else if (!(va > 0) && !(vb > 0))
      m_r.error(m_r.has(a) ? a : b, fmt::format("one of '{}' or '{}' must be > 0", a, b));
  }

  /// `key`, when given, needs `other` > 0; `why` says what the pair means.
  void needs(std::string_view key, std::string_view other, std::string_view why) {
    if (find(key).valid && !(*find(other).value > 0))
      m_r.error(key, fmt::format("{} needs '{}' ({})", key, other, why));
  }

 private:
  struct Read {
    std::string_view key, unit;
    const Real* value;
    bool valid;  ///< present and valid
  };
  const Read& find(std::string_view key) const {
    // keys() names only its own keys: a miss is a law's mistake, caught by its test.
    return *std::find_if(m_read.begin(), m_read.end(), [&](const Read& r) { return r.key == key; });
  }
  TableReader& m_r;
  std::vector<Read> m_read;
};

/// Visitor: writes each key back as (key, value, unit comment), leaving out
/// a key whose value and default are both 0 (0 = not given).
template <class Line>
class Writer {
 public:
  Writer(std::vector<Real> defaults, Line& line) : m_defaults(std::move(defaults)), m_line(line) {}
  void key(const ParamKey& k, Real& v) {
    const Real d = m_defaults[m_next++];
    if (v == 0 && d == 0) return;
    if (k.unit == ParamUnit::AngleDeg)
      m_line(k.name, formatDegrees(v), quantityOf(k.unit).unit);
    else
      m_line(k.name, formatReal(v),
             k.unit == ParamUnit::Number ? k.symbol : quantityOf(k.unit).unit);
  }
  void exactlyOne(std::string_view, std::string_view) {}
  void needs(std::string_view, std::string_view, std::string_view) {}

 private:
  std::vector<Real> m_defaults;
  std::size_t m_next = 0;
  Line& m_line;
};

/// Visitor: the values of the keys, in order (the defaults for Writer).
struct Values {
  std::vector<Real> values;
  void key(const ParamKey&, Real& v) { values.push_back(v); }
  void exactlyOne(std::string_view, std::string_view) {}
  void needs(std::string_view, std::string_view, std::string_view) {}
};

}  // namespace bond_keys

/// The `model` choices of a rule: every model's kName, in the list's order.
template <class List>
std::vector<std::pair<std::string, std::string>> bondModelChoices() {
  std::vector<std::pair<std::string, std::string>> out;
  List::forEach([&](auto tag) {
    const std::string name(decltype(tag)::Model::kName);
    out.emplace_back(name, name);
  });
  return out;
}

/// Reads the keys of model `model` (a name of List, or "" when the rule's
/// model was missing or wrong) into `out`. Keys of the list's other models
/// are refused naming their model; without a model every model's keys are
/// accepted quietly, since they cannot be judged. Returns true when `model`
/// is one of the list's (then `out` holds its Params, valid or not: the
/// errors went to the reader).
template <class List>
bool readBondLawKeys(TableReader& r, std::string_view model, typename List::Params& out) {
  // Every key of the list, with the first model that has it.
  std::vector<std::pair<std::string_view, std::string_view>> all;
  std::vector<std::string_view> own;
  List::forEach([&](auto tag) {
    using M = typename decltype(tag)::Model;
    for (std::string_view k : bond_keys::namesOf<M>()) {
      if (std::none_of(all.begin(), all.end(), [&](const auto& e) { return e.first == k; }))
        all.emplace_back(k, M::kName);
      if (M::kName == model) own.push_back(k);
    }
  });
  bool found = false;
  List::forEach([&](auto tag) {
    using M = typename decltype(tag)::Model;
    if (found || M::kName != model) return;
    found = true;
    for (const auto& [k, owner] : all)
      if (std::find(own.begin(), own.end(), k) == own.end())
        r.notHere(k, fmt::format("to model '{}' (it is a key of {})", model, owner));
    typename M::Params p{};
    bond_keys::Reader v(r);
    M::Params::keys(v, p);
    out = p;
  });
  if (!found)
    for (const auto& e : all) r.node(e.first);
  return found;
}

/// Writes the keys of the law whose parameters `params` holds, as
/// line(key, value text, unit comment) in the order of its keys().
template <class Variant, class Line>
void writeBondLawKeys(const Variant& params, Line&& line) {
  std::visit(
      [&](const auto& given) {
        using P = std::decay_t<decltype(given)>;
        P defaults{};
        bond_keys::Values d;
        P::keys(d, defaults);
        P p = given;
        bond_keys::Writer<std::remove_reference_t<Line>> w(std::move(d.values), line);
        P::keys(w, p);
      },
      params);
}

}  // namespace debond
