// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Internal to the parser: typed reading of one TOML table with validation.
// A TableReader is made for each table of the scenario; every getter names a
// key, records it as known, converts the value (numbers, quantity strings
// with units, vectors, choices) and reports wrong types, missing required
// keys and values out of range to the DiagnosticSink, at the value's file,
// line and column. finish() then reports every key of the table that no
// getter asked for, with the nearest known key suggested. Getters return true
// only when the key was present and valid, so that callers can check
// combinations of keys. Nothing here throws on user input.
#pragma once

#include <toml++/toml.h>

#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "core/vec3.h"
#include "scenario/parse.h"
#include "scenario/units.h"

namespace debond {

/// Collects diagnostics; nodes without a source position (none should be
/// left after loading) are reported against the top file.
class DiagnosticSink {
 public:
  explicit DiagnosticSink(std::string topFile) : m_topFile(std::move(topFile)) {}
  void add(const toml::source_region& where, std::string key, std::string message);
  void add(Diagnostic d) { m_list.push_back(std::move(d)); }
  bool empty() const { return m_list.empty(); }
  std::vector<Diagnostic>& list() { return m_list; }
  const std::string& topFile() const { return m_topFile; }

 private:
  std::string m_topFile;
  std::vector<Diagnostic> m_list;
};

/// A numeric range with open or closed ends, for messages like "must be in (0, 0.5)".
struct Bounds {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool loOpen = false, hiOpen = false;

  static Bounds any() { return {}; }
  static Bounds positive() { return {0, std::numeric_limits<double>::infinity(), true, false}; }
  static Bounds nonNegative() { return {0, std::numeric_limits<double>::infinity(), false, false}; }
  static Bounds range(double lo, double hi, bool loOpen, bool hiOpen) {
    return {lo, hi, loOpen, hiOpen};
  }
  bool contains(double v) const;
  /// The same range in another unit (bounds times f > 0), for messages.
  Bounds scaled(double f) const { return {lo * f, hi * f, loOpen, hiOpen}; }
  std::string describe() const;  ///< "> 0", ">= 0", "in [0, 1)"
};

enum class Need { Optional, Required };

/// The TOML type of a node in words ("a string", "an array").
std::string typeName(const toml::node& n);

/// A number or quantity string as SI, or an error message.
bool toReal(const toml::node& n, const QuantityKind& kind, Real& out, std::string& error);

class TableReader {
 public:
  /// `path` is the key path of the table ("specimen", "bonds.rule[0]"; "" for the root).
  TableReader(DiagnosticSink& sink, const toml::table& table, std::string path)
      : m_sink(sink), m_table(table), m_path(std::move(path)) {}

  const toml::table& table() const { return m_table; }
  DiagnosticSink& sink() { return m_sink; }
  std::string keyPath(std::string_view key) const;
  /// "in [specimen]", or "at the top level".
  std::string where() const;
  bool has(std::string_view key) const { return m_table.contains(key); }

  /// Where `key` is (its value; the table when absent or when `key` is
  /// empty), with its key path, for set-up's messages.
  SourcePos position(std::string_view key = {}) const;
  /// The node of a key (nullptr when absent), marking the key as known.
  const toml::node* node(std::string_view key);
  /// An error about `key`: at its value when present, else at the table.
  void error(std::string_view key, std::string message);
  /// Reports "missing required key" when absent; marks the key known.
  bool require(std::string_view key);

  bool real(std::string_view key, Real& out, const QuantityKind& kind, Bounds b = {},
            Need need = Need::Optional, std::string_view hint = {});
  bool integer(std::string_view key, std::int64_t& out, Bounds b = Bounds::nonNegative(),
               Need need = Need::Optional);
  bool boolean(std::string_view key, bool& out);
  bool text(std::string_view key, std::string& out, Need need = Need::Optional);
  bool vec2(std::string_view key, Vec2& out, const QuantityKind& kind, Need need = Need::Optional);
  /// [x, y, z]: the vectors of a 3D scenario (world.dimension = 3).
  bool vec3(std::string_view key, Vec3& out, const QuantityKind& kind, Need need = Need::Optional);
  bool realList(std::string_view key, std::vector<Real>& out, const QuantityKind& kind, Bounds b);
  bool stringList(std::string_view key, std::vector<std::string>& out, Need need = Need::Optional);
  const toml::table* subtable(std::string_view key, Need need = Need::Optional);
  const toml::array* array(std::string_view key, Need need = Need::Optional);

  /// A string that must be one of `options`; unknown values get a suggestion.
  template <class E>
  bool choice(std::string_view key, E& out, const std::vector<std::pair<std::string, E>>& options,
              Need need = Need::Optional) {
    std::string value;
    if (!text(key, value, need)) return false;
    for (const auto& [name, e] : options)
      if (name == value) {
        out = e;
        return true;
      }
    std::vector<std::string> names;
    for (const auto& o : options) names.push_back(o.first);
    error(key, badChoiceMessage(value, names));
    return false;
  }

  /// A key that belongs to a variant not chosen here (another bond model or
  /// shape): if present, finish() says it does not apply, and why.
  void notHere(std::string_view key, std::string reason);
  /// Reports the keys that no getter asked for.
  void finish();

  static std::string badChoiceMessage(const std::string& value,
                                      const std::vector<std::string>& names);

 private:
  DiagnosticSink& m_sink;
  const toml::table& m_table;
  std::string m_path;
  std::vector<std::string> m_known;
  std::vector<std::pair<std::string, std::string>> m_elsewhere;

  bool vector(std::string_view key, Real* out, std::size_t count, const QuantityKind& kind,
              Need need);
};

/// Key path of an array element: "material[2]".
inline std::string indexPath(const std::string& path, std::size_t i) {
  return path + "[" + std::to_string(i) + "]";
}

}  // namespace debond
