// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// TableReader (reader.h): the typed getters and their messages. Integers are
// accepted where a real is expected (TOML "1" for "1.0"), never the other way
// round. Quantity strings go through parseQuantity (units.h); a dimensionless
// key accepts numbers only.
#include "scenario/reader.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "scenario/suggest.h"

namespace debond {

void DiagnosticSink::add(const toml::source_region& where, std::string key, std::string message) {
  Diagnostic d;
  d.file = where.path ? *where.path : m_topFile;
  d.line = static_cast<int>(where.begin.line);
  d.column = static_cast<int>(where.begin.column);
  d.key = std::move(key);
  d.message = std::move(message);
  m_list.push_back(std::move(d));
}

namespace {

std::string formatBound(double v) { return fmt::format("{:.6g}", v); }

}  // namespace

bool Bounds::contains(double v) const {
  const bool aboveLo = loOpen ? v > lo : v >= lo;
  const bool belowHi = hiOpen ? v < hi : v <= hi;
  return aboveLo && belowHi;
}

std::string Bounds::describe() const {
  const bool noLo = std::isinf(lo), noHi = std::isinf(hi);
  if (noLo && noHi) return "finite";
  if (noHi) return fmt::format("{} {}", loOpen ? ">" : ">=", formatBound(lo));
  if (noLo) return fmt::format("{} {}", hiOpen ? "<" : "<=", formatBound(hi));
  return fmt::format("in {}{}, {}{}", loOpen ? "(" : "[", formatBound(lo), formatBound(hi),
                     hiOpen ? ")" : "]");
}

std::string typeName(const toml::node& n) {
  switch (n.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a float";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    default:
      return "nothing";
  }
}

bool toReal(const toml::node& n, const QuantityKind& kind, Real& out, std::string& error) {
  if (n.is_integer() || n.is_floating_point()) {
    const double v = n.value<double>().value_or(0) * kind.plainScale;
    if (!std::isfinite(v)) {
      error = "must be a finite number";
      return false;
    }
    out = v;
    return true;
  }
  if (const auto* s = n.as_string()) {
    auto q = parseQuantity(s->get(), kind);
    if (const auto* msg = std::get_if<std::string>(&q)) {
      error = *msg;
      return false;
    }
    out = std::get<Real>(q);
    return true;
  }
  if (kind.unit.empty())
    error = fmt::format("expected a number, got {}", typeName(n));
  else
    error = fmt::format(
        "expected {} {} (a number in {}, or a string such as '1 {}'), got {}",
        std::string_view("aeiou").find(kind.name.front()) != std::string_view::npos ? "an" : "a",
        kind.name, kind.unit, kind.unit, typeName(n));
  return false;
}

std::string TableReader::keyPath(std::string_view key) const {
  return m_path.empty() ? std::string(key) : m_path + "." + std::string(key);
}

std::string TableReader::where() const {
  return m_path.empty() ? "at the top level" : "in [" + m_path + "]";
}

SourcePos TableReader::position(std::string_view key) const {
  const toml::node* n = key.empty() ? nullptr : m_table.get(key);
  const toml::source_region& where = n ? n->source() : m_table.source();
  SourcePos p;
  p.file = where.path ? *where.path : m_sink.topFile();
  p.line = static_cast<int>(where.begin.line);
  p.column = static_cast<int>(where.begin.column);
  p.key = key.empty() ? m_path : keyPath(key);
  return p;
}

const toml::node* TableReader::node(std::string_view key) {
  if (std::find(m_known.begin(), m_known.end(), key) == m_known.end()) m_known.emplace_back(key);
  return m_table.get(key);
}

void TableReader::error(std::string_view key, std::string message) {
  const toml::node* n = m_table.get(key);
  m_sink.add(n ? n->source() : m_table.source(), keyPath(key), std::move(message));
}

bool TableReader::require(std::string_view key) {
  if (node(key)) return true;
  m_sink.add(m_table.source(), keyPath(key),
             fmt::format("missing required key '{}' {}", key, where()));
  return false;
}

bool TableReader::real(std::string_view key, Real& out, const QuantityKind& kind, Bounds b,
                       Need need, std::string_view hint) {
  const toml::node* n = need == Need::Required ? (require(key) ? node(key) : nullptr) : node(key);
  if (!n) return false;
  Real v = 0;
  std::string message;
  if (!toReal(*n, kind, v, message)) {
    error(key, message + std::string(hint));
    return false;
  }
  if (!b.contains(v)) {
    // Say the value in the unit the user wrote for plain numbers (degrees for *_deg keys).
    error(key, fmt::format("must be {}, got {}", b.scaled(1 / kind.plainScale).describe(),
                           v / kind.plainScale));
    return false;
  }
  out = v;
  return true;
}

bool TableReader::integer(std::string_view key, std::int64_t& out, Bounds b, Need need) {
  const toml::node* n = need == Need::Required ? (require(key) ? node(key) : nullptr) : node(key);
  if (!n) return false;
  const auto v = n->value_exact<std::int64_t>();
  if (!v) {
    error(key, fmt::format("expected an integer, got {}", typeName(*n)));
    return false;
  }
  if (!b.contains(static_cast<double>(*v))) {
    error(key, fmt::format("must be {}, got {}", b.describe(), *v));
    return false;
  }
  out = *v;
  return true;
}

bool TableReader::boolean(std::string_view key, bool& out) {
  const toml::node* n = node(key);
  if (!n) return false;
  const auto v = n->value_exact<bool>();
  if (!v) {
    error(key, fmt::format("expected true or false, got {}", typeName(*n)));
    return false;
  }
  out = *v;
  return true;
}

bool TableReader::text(std::string_view key, std::string& out, Need need) {
  const toml::node* n = need == Need::Required ? (require(key) ? node(key) : nullptr) : node(key);
  if (!n) return false;
  const auto* s = n->as_string();
  if (!s) {
    error(key, fmt::format("expected a string, got {}", typeName(*n)));
    return false;
  }
  out = s->get();
  return true;
}

bool TableReader::vector(std::string_view key, Real* out, std::size_t count,
                         const QuantityKind& kind, Need need) {
  const toml::node* n = need == Need::Required ? (require(key) ? node(key) : nullptr) : node(key);
  if (!n) return false;
  const auto* a = n->as_array();
  if (!a || a->size() != count) {
    // A vector of the other dimension is most likely a scenario of the other dimension.
    const bool other = a && a->size() == (count == 2 ? 3 : 2);
    error(key, fmt::format("expected {} ({} components, {} each), got {}{}",
                           count == 2 ? "[x, y]" : "[x, y, z]", count, kind.name,
                           a ? fmt::format("{} elements", a->size()) : typeName(*n),
                           !other       ? ""
                           : count == 2 ? " (3 components are for world.dimension = 3)"
                                        : " (a 3D scenario, world.dimension = 3, takes 3)"));
    return false;
  }
  Real values[3] = {0, 0, 0};
  bool ok = true;
  for (std::size_t i = 0; i < count; ++i) {
    std::string message;
    if (!toReal(*a->get(i), kind, values[i], message)) {
      m_sink.add(a->get(i)->source(), indexPath(keyPath(key), i), message);
      ok = false;
    }
  }
  if (ok) std::copy(values, values + count, out);
  return ok;
}

bool TableReader::vec2(std::string_view key, Vec2& out, const QuantityKind& kind, Need need) {
  Real xy[2] = {0, 0};
  if (!vector(key, xy, 2, kind, need)) return false;
  out = {xy[0], xy[1]};
  return true;
}

bool TableReader::vec3(std::string_view key, Vec3& out, const QuantityKind& kind, Need need) {
  Real xyz[3] = {0, 0, 0};
  if (!vector(key, xyz, 3, kind, need)) return false;
  out = {xyz[0], xyz[1], xyz[2]};
  return true;
}

bool TableReader::realList(std::string_view key, std::vector<Real>& out, const QuantityKind& kind,
                           Bounds b) {
  const toml::node* n = node(key);
  if (!n) return false;
  const auto* a = n->as_array();
  if (!a) {
    error(key, fmt::format("expected an array of {} values, got {}", kind.name, typeName(*n)));
    return false;
  }
  std::vector<Real> values;
  bool ok = true;
  for (std::size_t i = 0; i < a->size(); ++i) {
    Real v = 0;
    std::string message;
    if (!toReal(*a->get(i), kind, v, message))
      ok = false;
    else if (!b.contains(v)) {
      message = fmt::format("must be {}, got {}", b.scaled(1 / kind.plainScale).describe(),
                            v / kind.plainScale);
      ok = false;
    }
    if (!message.empty()) m_sink.add(a->get(i)->source(), indexPath(keyPath(key), i), message);
    values.push_back(v);
  }
  if (ok) out = std::move(values);
  return ok;
}

bool TableReader::stringList(std::string_view key, std::vector<std::string>& out, Need need) {
  const toml::node* n = need == Need::Required ? (require(key) ? node(key) : nullptr) : node(key);
  if (!n) return false;
  const auto* a = n->as_array();
  if (!a) {
    error(key, fmt::format("expected an array of strings, got {}", typeName(*n)));
    return false;
  }
  std::vector<std::string> values;
  bool ok = true;
  for (std::size_t i = 0; i < a->size(); ++i) {
    if (const auto* s = a->get(i)->as_string()) {
      values.push_back(s->get());
    } else {
      m_sink.add(a->get(i)->source(), indexPath(keyPath(key), i),
                 fmt::format("expected a string, got {}", typeName(*a->get(i))));
      ok = false;
    }
  }
  if (ok) out = std::move(values);
  return ok;
}

const toml::table* TableReader::subtable(std::string_view key, Need need) {
  const toml::node* n = need == Need::Required ? (require(key) ? node(key) : nullptr) : node(key);
  if (!n) return nullptr;
  if (!n->is_table()) {
    error(key, fmt::format("expected a table, got {}", typeName(*n)));
    return nullptr;
  }
  return n->as_table();
}

const toml::array* TableReader::array(std::string_view key, Need need) {
  const toml::node* n = need == Need::Required ? (require(key) ? node(key) : nullptr) : node(key);
  if (!n) return nullptr;
  if (!n->is_array()) {
    error(key, fmt::format("expected an array, got {}", typeName(*n)));
    return nullptr;
  }
  return n->as_array();
}

void TableReader::notHere(std::string_view key, std::string reason) {
  m_elsewhere.emplace_back(std::string(key), std::move(reason));
}

std::string TableReader::badChoiceMessage(const std::string& value,
                                          const std::vector<std::string>& names) {
  std::string list;
  for (std::size_t i = 0; i < names.size(); ++i)
    list += (i == 0 ? "'" : i + 1 == names.size() ? " or '" : ", '") + names[i] + "'";
  const std::string best = closestMatch(value, names);
  return fmt::format("'{}' is not one of {}{}", shown(value), list,
                     best.empty() ? "" : "; did you mean '" + best + "'?");
}

void TableReader::finish() {
  for (auto&& [k, v] : m_table) {
    const std::string_view name = k.str();
    if (std::find(m_known.begin(), m_known.end(), name) != m_known.end()) continue;
    const auto other = std::find_if(m_elsewhere.begin(), m_elsewhere.end(),
                                    [&](const auto& e) { return e.first == name; });
    if (other != m_elsewhere.end()) {
      m_sink.add(k.source(), keyPath(name),
                 fmt::format("key '{}' does not apply {}", name, other->second));
      continue;
    }
    m_sink.add(
        k.source(), keyPath(shown(name)),
        fmt::format("unknown key '{}' {}{}", shown(name), where(), didYouMean(name, m_known)));
  }
}

}  // namespace debond
