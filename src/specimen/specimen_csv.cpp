// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The particle and bond lists (specimen_csv.h). One small table reader does
// both: it skips comments, reads the header against the known columns, then
// hands each row's fields to the caller, which checks its values. Reading
// stops after kSpecimenMaxErrors messages, so a wrong file gives a screenful, not a
// million lines.
#include "specimen/specimen_csv.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>
#include <system_error>

namespace debond {

namespace {

constexpr const char* kBondColumnUnits[kBondColumnCount] = {"N/m", "N/m", "N m/rad", "N",
                                                            "N",   "1/m", "none",    "m"};

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

/// A value as the messages show it: at most 40 characters, printable.
std::string shownValue(std::string_view v) {
  std::string out;
  for (char c : v.substr(0, 40)) out += (c >= 32 && c < 127) ? c : '?';
  if (v.size() > 40) out += "...";
  return out;
}

struct Column {
  std::string name;
  bool required = false;
};

}  // namespace

void SpecimenErrors::error(int line, std::string_view column, const std::string& message) {
  if (full()) return;
  m_errors.push_back(column.empty()
                         ? fmt::format("{}:{}: {}", m_source, line, message)
                         : fmt::format("{}:{}: column '{}': {}", m_source, line, column, message));
  if (full())
    m_errors.push_back(fmt::format("{}: further errors not shown (the first {} are above)",
                                   m_source, kSpecimenMaxErrors));
}

namespace {

/// A header and its rows; every message goes through `error`.
class Table : public SpecimenErrors {
 public:
  Table(std::string_view text, std::string source, std::vector<std::string>& errors)
      : SpecimenErrors(std::move(source), errors), m_text(text) {}

  /// Reads the header against `columns`; `index[k]` = the field of column
  /// k, or -1 when absent. False when the header is unusable.
  bool header(const std::vector<Column>& columns, std::vector<int>& index) {
    index.assign(columns.size(), -1);
    std::vector<std::string_view> fields;
    if (!nextLine(fields)) {
      error(std::max(m_line, 1), "",
            "the file is empty: it needs a header line naming its columns");
      return false;
    }
    bool fine = true;
    m_width = fields.size();
    for (std::size_t f = 0; f < fields.size(); ++f) {
      const std::string_view name = fields[f];
      const auto c = std::find_if(columns.begin(), columns.end(),
                                  [&](const Column& k) { return k.name == name; });
      if (c == columns.end()) {
        std::string known;
        for (const Column& k : columns) known += (known.empty() ? "" : ", ") + k.name;
        error(m_line, shownValue(name),
              fmt::format("unknown column (field {}; the columns are: {})", f + 1, known));
        fine = false;
      } else if (index[std::size_t(c - columns.begin())] >= 0) {
        error(m_line, name,
              fmt::format("column given twice (fields {} and {})",
                          index[std::size_t(c - columns.begin())] + 1, f + 1));
        fine = false;
      } else {
        index[std::size_t(c - columns.begin())] = static_cast<int>(f);
      }
    }
    for (std::size_t k = 0; k < columns.size(); ++k)
      if (columns[k].required && index[k] < 0) {
        error(m_line, columns[k].name, "missing required column");
        fine = false;
      }
    m_headerLine = m_line;
    return fine;
  }

  /// The next data row, with as many fields as the header; false at the end.
  bool row(std::vector<std::string_view>& fields) {
    while (nextLine(fields)) {
      if (fields.size() == m_width) return true;
      error(m_line, "",
            fmt::format("{} fields where the header (line {}) names {}", fields.size(),
                        m_headerLine, m_width));
      if (full()) return false;
    }
    return false;
  }

  int line() const { return m_line; }

 private:
  /// Splits the next line that is not blank or a comment.
  bool nextLine(std::vector<std::string_view>& fields) {
    while (m_pos < m_text.size()) {
      std::size_t end = m_text.find('\n', m_pos);
      if (end == std::string_view::npos) end = m_text.size();
      const std::string_view line = trim(m_text.substr(m_pos, end - m_pos));
      m_pos = end + 1;
      ++m_line;
      if (line.empty() || line.front() == '#') continue;
      fields.clear();
      std::size_t start = 0;
      while (true) {
        const std::size_t comma = line.find(',', start);
        fields.push_back(trim(line.substr(
            start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
        if (comma == std::string_view::npos) break;
        start = comma + 1;
      }
      return true;
    }
    return false;
  }

  std::string_view m_text;
  std::size_t m_pos = 0;
  int m_line = 0;
  int m_headerLine = 0;
  std::size_t m_width = 0;
};

/// A finite real, or a message.
std::optional<Real> realOf(Table& t, std::string_view column, std::string_view v) {
  return parseReal(t, t.line(), column, v);
}

std::optional<std::uint32_t> tagOf(Table& t, std::string_view column, std::string_view v) {
  return parseTag(t, t.line(), column, v);
}

}  // namespace

std::optional<Real> parseReal(SpecimenErrors& t, int line, std::string_view column,
                              std::string_view v) {
  Real x = 0;
  const char* first = v.data();
  if (!v.empty() && v.front() == '+') ++first;
  const auto [end, ec] = std::from_chars(first, v.data() + v.size(), x);
  if (v.empty() || ec != std::errc() || end != v.data() + v.size()) {
    t.error(line, column, fmt::format("'{}' is not a number", shownValue(v)));
    return std::nullopt;
  }
  if (!std::isfinite(x)) {
    t.error(line, column, fmt::format("'{}' is not a finite number", shownValue(v)));
    return std::nullopt;
  }
  return x;
}

std::optional<std::uint32_t> parseTag(SpecimenErrors& t, int line, std::string_view column,
                                      std::string_view v) {
  std::uint64_t x = 0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
  if (v.empty() || ec != std::errc() || end != v.data() + v.size() || x > 0xffffffffu) {
    t.error(line, column,
            fmt::format("'{}' is not a tag (an integer from 0 to 4294967295)", shownValue(v)));
    return std::nullopt;
  }
  return static_cast<std::uint32_t>(x);
}

namespace {

bool tooLarge(std::size_t size, std::size_t maxBytes, const std::string& source,
              std::vector<std::string>& errors) {
  if (size <= maxBytes) return false;
  errors.push_back(fmt::format("{}: the file has {} bytes, more than the limit of {} bytes", source,
                               size, maxBytes));
  return true;
}

/// Overlaps beyond the tolerance. Cells of side 2 r_max (two overlapping
/// discs lie in the same or neighbouring cells), found by sorting the
/// particles by cell: no grid over the bounding box, however sparse.
void checkOverlaps(SpecimenErrors& t, const std::vector<CsvParticle>& rows, Real tolerance) {
  Real rMax = 0, x0 = rows.front().pos.x, y0 = rows.front().pos.y;
  for (const CsvParticle& p : rows) {
    rMax = std::max(rMax, p.radius);
    x0 = std::min(x0, p.pos.x);
    y0 = std::min(y0, p.pos.y);
  }
  const Real h = 2 * rMax;
  const auto cellOf = [&](Real v, Real v0) {
    return static_cast<std::int64_t>(std::min(std::floor((v - v0) / h), Real(1e15)));
  };
  struct Entry {
    std::int64_t cx, cy;
    std::uint32_t row;
    bool operator<(const Entry& o) const { return cx != o.cx ? cx < o.cx : cy < o.cy; }
  };
  std::vector<Entry> cells(rows.size());
  for (std::uint32_t k = 0; k < rows.size(); ++k)
    cells[k] = {cellOf(rows[k].pos.x, x0), cellOf(rows[k].pos.y, y0), k};
  std::sort(cells.begin(), cells.end(),
            [](const Entry& a, const Entry& b) { return a < b || (!(b < a) && a.row < b.row); });
  for (std::size_t a = 0; a < cells.size() && !t.full(); ++a) {
    const CsvParticle& p = rows[cells[a].row];
    for (std::int64_t dx = -1; dx <= 1; ++dx)
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const Entry key{cells[a].cx + dx, cells[a].cy + dy, 0};
        const auto [lo, hi] = std::equal_range(cells.begin(), cells.end(), key);
        for (auto it = lo; it != hi && !t.full(); ++it) {
          if (std::size_t(it - cells.begin()) <= a) continue;  // each pair once
          const CsvParticle& q = rows[it->row];
          const Real overlap = p.radius + q.radius - length(q.pos - p.pos);
          if (!(overlap > tolerance * std::min(p.radius, q.radius))) continue;
          const CsvParticle& first = p.line < q.line ? p : q;
          const CsvParticle& second = p.line < q.line ? q : p;
          t.error(second.line, "",
                  fmt::format("particle (tag {}) overlaps particle of line {} (tag {}) by "
                              "{:.6g} m, {:.3g} of the smaller radius; at most {:g} is allowed "
                              "(specimen.max_overlap)",
                              second.tag, first.line, first.tag, overlap,
                              overlap / std::min(p.radius, q.radius), tolerance));
        }
      }
  }
}

}  // namespace

std::string readSpecimenText(const std::filesystem::path& path, std::size_t maxBytes,
                             std::vector<std::string>& errors) {
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (status.type() == std::filesystem::file_type::not_found) {
    errors.push_back(fmt::format("{}: the file does not exist", path.string()));
    return {};
  }
  if (!std::filesystem::is_regular_file(status)) {
    errors.push_back(fmt::format("{}: not a regular file", path.string()));
    return {};
  }
  const auto size = std::filesystem::file_size(path, ec);
  if (ec) {
    errors.push_back(fmt::format("{}: cannot read its size: {}", path.string(), ec.message()));
    return {};
  }
  if (tooLarge(size, maxBytes, path.string(), errors)) return {};
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in.good() && !in.eof()) {
    errors.push_back(fmt::format("{}: cannot be read", path.string()));
    return {};
  }
  return text.str();
}

void checkParticleRows(SpecimenErrors& t, std::vector<CsvParticle>& rows, Real overlapTolerance,
                       std::string_view tagColumn) {
  std::stable_sort(rows.begin(), rows.end(),
                   [](const CsvParticle& a, const CsvParticle& b) { return a.tag < b.tag; });
  const std::size_t before = t.count();
  for (std::size_t k = 1; k < rows.size() && !t.full(); ++k)
    if (rows[k].tag == rows[k - 1].tag) {
      const CsvParticle& a = rows[k - 1];
      const CsvParticle& b = rows[k];
      t.error(std::max(a.line, b.line), tagColumn,
              fmt::format("{} {} is already used on line {}", tagColumn.empty() ? "id" : "tag",
                          b.tag, std::min(a.line, b.line)));
    }
  if (t.count() != before) return;
  checkOverlaps(t, rows, overlapTolerance);
}

bool checkGroup(SpecimenErrors& t, int line, std::string_view column, const std::string& group,
                const std::vector<std::string>& groups) {
  if (group.empty()) {
    t.error(line, column, "the group name is empty");
    return false;
  }
  if (groups.empty() || std::find(groups.begin(), groups.end(), group) != groups.end()) return true;
  std::string known;
  for (const auto& g : groups) known += (known.empty() ? "'" : ", '") + g + "'";
  t.error(line, column,
          fmt::format("unknown group '{}': declare it as a [[group]] of the scenario "
                      "(defined: {})",
                      shownValue(group), known));
  return false;
}

bool checkBondEnds(SpecimenErrors& t, const CsvParticles& particles, const CsvBond& b,
                   std::string_view columnI, std::string_view columnJ) {
  const auto known = [&](std::uint32_t tag) {
    const auto it =
        std::lower_bound(particles.rows.begin(), particles.rows.end(), tag,
                         [](const CsvParticle& p, std::uint32_t v) { return p.tag < v; });
    return it != particles.rows.end() && it->tag == tag;
  };
  const char* what = columnI.empty() ? "id" : "tag";
  bool fine = true;
  for (const auto& [tag, column] : {std::pair{b.tagI, columnI}, std::pair{b.tagJ, columnJ}})
    if (!known(tag)) {
      t.error(b.line, column,
              fmt::format("no particle of {} has {} {}", particles.source, what, tag));
      fine = false;
    }
  if (fine && b.tagI == b.tagJ) {
    t.error(b.line, columnJ, fmt::format("a bond of particle {} with itself", b.tagI));
    fine = false;
  }
  return fine;
}

void checkBondPairs(SpecimenErrors& t, const std::vector<CsvBond>& rows) {
  std::vector<std::pair<std::uint64_t, int>> pairs;  // (lo << 32 | hi, line)
  pairs.reserve(rows.size());
  for (const CsvBond& b : rows) {
    const std::uint64_t lo = std::min(b.tagI, b.tagJ), hi = std::max(b.tagI, b.tagJ);
    pairs.emplace_back(lo << 32 | hi, b.line);
  }
  std::stable_sort(pairs.begin(), pairs.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (std::size_t k = 1; k < pairs.size() && !t.full(); ++k)
    if (pairs[k].first == pairs[k - 1].first)
      t.error(std::max(pairs[k].second, pairs[k - 1].second), "",
              fmt::format("the pair of tags {} and {} is already bonded on line {}",
                          pairs[k].first >> 32, pairs[k].first & 0xffffffffu,
                          std::min(pairs[k].second, pairs[k - 1].second)));
}

CsvParticles parseParticlesCsv(std::string_view text, const std::string& source,
                               const CsvReadOptions& options) {
  CsvParticles out;
  out.source = source;
  if (tooLarge(text.size(), options.maxBytes, source, out.errors)) return out;
  Table t(text, source, out.errors);
  enum { X, Y, Radius, Group, Tag, Vx, Vy, SpinColumn };
  const std::vector<Column> columns = {{"x", true},     {"y", true},    {"radius", true},
                                       {"group", true}, {"tag", false}, {"vx", false},
                                       {"vy", false},   {"spin", false}};
  std::vector<int> at;
  if (!t.header(columns, at)) return out;
  std::vector<std::string_view> f;
  while (!t.full() && t.row(f)) {
    if (out.rows.size() == options.maxRows) {
      t.error(t.line(), "", fmt::format("more than {} particles, the limit", options.maxRows));
      break;
    }
    CsvParticle p;
    p.line = t.line();
    p.tag = static_cast<std::uint32_t>(out.rows.size());
    bool fine = true;
    auto real = [&](int column, Real& value) {
      if (at[column] < 0) return;
      const auto v = realOf(t, columns[column].name, f[std::size_t(at[column])]);
      if (v) value = *v;
      fine &= v.has_value();
    };
    real(X, p.pos.x);
    real(Y, p.pos.y);
    real(Radius, p.radius);
    real(Vx, p.vel.x);
    real(Vy, p.vel.y);
    real(SpinColumn, p.spin);
    if (fine && !(p.radius > 0)) {
      t.error(p.line, "radius", fmt::format("radius {} must be > 0 (unit: m)", p.radius));
      fine = false;
    }
    p.group = std::string(f[std::size_t(at[Group])]);
    fine &= checkGroup(t, p.line, "group", p.group, options.groups);
    if (at[Tag] >= 0) {
      const auto tag = tagOf(t, "tag", f[std::size_t(at[Tag])]);
      if (tag) p.tag = *tag;
      fine &= tag.has_value();
    }
    if (fine) out.rows.push_back(std::move(p));
  }
  if (!out.errors.empty()) return out;
  if (out.rows.empty()) {
    t.error(t.line(), "", "the file lists no particles (only a header)");
    return out;
  }
  checkParticleRows(t, out.rows, options.overlapTolerance, "tag");
  return out;
}

CsvBonds parseBondsCsv(std::string_view text, const std::string& source,
                       const CsvParticles& particles, std::size_t maxBytes) {
  CsvBonds out;
  out.source = source;
  if (tooLarge(text.size(), maxBytes, source, out.errors)) return out;
  Table t(text, source, out.errors);
  enum { TagI, TagJ, Kind, Model, State, FirstCoeff };
  std::vector<Column> columns = {
      {"tag_i", true}, {"tag_j", true}, {"kind", true}, {"model", false}, {"state", false}};
  for (const char* name : kBondColumnNames) columns.push_back({name, false});
  std::vector<int> at;
  if (!t.header(columns, at)) return out;
  std::vector<std::string_view> f;
  // A disc has at most six touching neighbours of its size: three bonds a
  // particle; far more is not a bond list of this specimen.
  const std::size_t maxRows = 8 * particles.rows.size();
  while (!t.full() && t.row(f)) {
    if (out.rows.size() == maxRows) {
      t.error(t.line(), "",
              fmt::format("more than {} bonds, 8 per particle of {}", maxRows, particles.source));
      break;
    }
    CsvBond b;
    b.line = t.line();
    const auto ti = tagOf(t, "tag_i", f[std::size_t(at[TagI])]);
    const auto tj = tagOf(t, "tag_j", f[std::size_t(at[TagJ])]);
    if (!ti || !tj) continue;
    b.tagI = *ti;
    b.tagJ = *tj;
    bool fine = checkBondEnds(t, particles, b, "tag_i", "tag_j");
    b.kind = std::string(f[std::size_t(at[Kind])]);
    if (b.kind.empty()) {
      t.error(b.line, "kind", "the bond kind label is empty");
      fine = false;
    }
    if (at[Model] >= 0) b.model = std::string(f[std::size_t(at[Model])]);
    if (at[State] >= 0) {
      b.state = std::string(f[std::size_t(at[State])]);
      if (b.state != "intact" && b.state != "yielded" && b.state != "broken") {
        t.error(b.line, "state",
                fmt::format("'{}' is not a bond state (intact, yielded or broken)",
                            shownValue(b.state)));
        fine = false;
      }
    }
    for (std::size_t k = 0; k < kBondColumnCount; ++k) {
      const int field = at[FirstCoeff + k];
      if (field < 0 || f[std::size_t(field)].empty()) continue;
      const auto v = realOf(t, kBondColumnNames[k], f[std::size_t(field)]);
      if (!v) {
        fine = false;
        continue;
      }
      const auto c = static_cast<BondColumn>(k);
      const bool zeroAllowed = c == BondColumn::MomentArm || c == BondColumn::TanPhi;
      if (zeroAllowed ? !(*v >= 0) : !(*v > 0)) {
        t.error(b.line, kBondColumnNames[k],
                fmt::format("{} must be {} 0 (unit: {})", *v, zeroAllowed ? ">=" : ">",
                            kBondColumnUnits[k]));
        fine = false;
        continue;
      }
      b.coeff[k] = *v;
    }
    if (!fine) continue;
    out.rows.push_back(std::move(b));
  }
  if (!out.errors.empty()) return out;
  checkBondPairs(t, out.rows);
  return out;
}

CsvParticles readParticlesCsv(const std::filesystem::path& path, const CsvReadOptions& options) {
  CsvParticles out;
  out.source = path.string();
  const std::string text = readSpecimenText(path, options.maxBytes, out.errors);
  if (!out.errors.empty()) return out;
  return parseParticlesCsv(text, path.string(), options);
}

CsvBonds readBondsCsv(const std::filesystem::path& path, const CsvParticles& particles,
                      std::size_t maxBytes) {
  CsvBonds out;
  out.source = path.string();
  const std::string text = readSpecimenText(path, maxBytes, out.errors);
  if (!out.errors.empty()) return out;
  return parseBondsCsv(text, path.string(), particles, maxBytes);
}

std::string formatParticlesCsv(std::span<const CsvParticle> rows) {
  std::string out = "x,y,radius,group,tag,vx,vy,spin\n";
  for (const CsvParticle& p : rows)
    out += fmt::format("{:.17g},{:.17g},{:.17g},{},{},{:.17g},{:.17g},{:.17g}\n", p.pos.x, p.pos.y,
                       p.radius, p.group, p.tag, p.vel.x, p.vel.y, p.spin);
  return out;
}

std::string formatParticlesCsv3(std::span<const CsvParticle3> rows) {
  std::string out = "x,y,z,radius,group,tag,vx,vy,vz,wx,wy,wz,density\n";
  for (const CsvParticle3& p : rows)
    out += fmt::format(
        "{:.17g},{:.17g},{:.17g},{:.17g},{},{},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},"
        "{:.17g}\n",
        p.pos.x, p.pos.y, p.pos.z, p.radius, p.group, p.tag, p.vel.x, p.vel.y, p.vel.z, p.spin.x,
        p.spin.y, p.spin.z, p.density);
  return out;
}

std::string formatBondsCsv(std::span<const CsvBond> rows) {
  std::string out = "tag_i,tag_j,kind,model,state";
  for (const char* name : kBondColumnNames) out += fmt::format(",{}", name);
  out += '\n';
  for (const CsvBond& b : rows) {
    out += fmt::format("{},{},{},{},{}", b.tagI, b.tagJ, b.kind, b.model, b.state);
    for (const auto& v : b.coeff) out += v ? fmt::format(",{:.17g}", *v) : std::string(",");
    out += '\n';
  }
  return out;
}

}  // namespace debond
