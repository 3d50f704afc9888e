// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// LAMMPS data files (specimen_lammps.h). The file is read line by line: the
// first line is a title, then header lines ("N atoms", "xlo xhi", ...) up to
// the first section keyword, then sections, each running to the next
// keyword. `#` starts a comment, except that the comment of the Atoms line
// names the atom style. The rows it makes go through the checks of the CSV
// lists (specimen_csv.h): tags, groups, overlaps, bond ends and pairs.
#include "specimen/specimen_lammps.h"

#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

namespace debond {

namespace {

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

std::vector<std::string_view> words(std::string_view s) {
  std::vector<std::string_view> out;
  std::size_t k = 0;
  while (k < s.size()) {
    while (k < s.size() && (s[k] == ' ' || s[k] == '\t')) ++k;
    std::size_t e = k;
    while (e < s.size() && s[e] != ' ' && s[e] != '\t') ++e;
    if (e > k) out.push_back(s.substr(k, e - k));
    k = e;
  }
  return out;
}

std::optional<std::int64_t> integerOf(SpecimenErrors& t, int line, std::string_view what,
                                      std::string_view v, std::int64_t lo, std::int64_t hi) {
  std::int64_t x = 0;
  const auto [end, ec] = std::from_chars(v.data(), v.data() + v.size(), x);
  if (v.empty() || ec != std::errc() || end != v.data() + v.size() || x < lo || x > hi) {
    t.error(line, "",
            fmt::format("{} '{}' is not an integer from {} to {}", what,
                        std::string(v.substr(0, 40)), lo, hi));
    return std::nullopt;
  }
  return x;
}

struct Line {
  int number = 0;
  std::string_view text;     ///< without the comment, trimmed
  std::string_view comment;  ///< after '#', trimmed
};

enum class Section { None, Atoms, Velocities, Bonds, AtomLabels, BondLabels, Skipped };

/// The section a keyword line opens, or nullopt when the line is no keyword.
std::optional<Section> sectionOf(std::string_view s) {
  if (s == "Atoms") return Section::Atoms;
  if (s == "Velocities") return Section::Velocities;
  if (s == "Bonds") return Section::Bonds;
  if (s == "Atom Type Labels") return Section::AtomLabels;
  if (s == "Bond Type Labels") return Section::BondLabels;
  if (s == "Masses" || s == "Pair Coeffs" || s == "PairIJ Coeffs" || s == "Bond Coeffs")
    return Section::Skipped;
  return std::nullopt;
}

constexpr std::int64_t kMaxId = 0xffffffffLL;

}  // namespace

LammpsData parseLammpsData(std::string_view text, const std::string& source,
                           const LammpsReadOptions& options) {
  LammpsData out;
  out.particles.source = source;
  out.bonds.source = source;
  std::vector<std::string>& errors = out.particles.errors;
  SpecimenErrors t(source, errors);
  if (text.size() > options.csv.maxBytes) {
    errors.push_back(fmt::format("{}: the file has {} bytes, more than the limit of {} bytes",
                                 source, text.size(), options.csv.maxBytes));
    return out;
  }
  // Lines, comments split off; the title line dropped.
  std::vector<Line> lines;
  {
    std::size_t pos = 0;
    int number = 0;
    while (pos < text.size()) {
      std::size_t end = text.find('\n', pos);
      if (end == std::string_view::npos) end = text.size();
      std::string_view l = text.substr(pos, end - pos);
      pos = end + 1;
      if (++number == 1) continue;
      const std::size_t hash = l.find('#');
      Line line{number, trim(l.substr(0, hash)),
                hash == std::string_view::npos ? std::string_view() : trim(l.substr(hash + 1))};
      if (!line.text.empty()) lines.push_back(line);
    }
  }
  const int lastLine = static_cast<int>(std::count(text.begin(), text.end(), '\n')) + 1;
  // Header.
  std::optional<std::int64_t> atoms, bonds, atomTypes, bondTypes;
  std::map<std::string, int> seenHeader;
  std::size_t k = 0;
  for (; k < lines.size() && !sectionOf(lines[k].text) && !t.full(); ++k) {
    const Line& l = lines[k];
    const auto w = words(l.text);
    std::string key;
    // "N atoms": the words after the count; "lo hi xlo xhi": after the two numbers.
    const bool box =
        w.size() == 4 && ((w[2] == "xlo" && w[3] == "xhi") || (w[2] == "ylo" && w[3] == "yhi") ||
                          (w[2] == "zlo" && w[3] == "zhi"));
    const bool tilt = w.size() == 6 && w[3] == "xy" && w[4] == "xz" && w[5] == "yz";
    for (std::size_t i = box ? 2 : tilt ? 3 : 1; i < w.size(); ++i) {
      if (!key.empty()) key += ' ';
      key.append(w[i]);
    }
    if (seenHeader.count(key) && !key.empty()) {
      t.error(l.number, "", fmt::format("header '{}' given twice (line {})", key, seenHeader[key]));
      continue;
    }
    seenHeader[key] = l.number;
    const auto count = [&](std::optional<std::int64_t>& n, std::int64_t hi) {
      n = integerOf(t, l.number, "the count", w[0], 0, hi);
    };
    if (key == "atoms") {
      count(atoms, std::int64_t(options.csv.maxRows));
    } else if (key == "bonds") {
      count(bonds, std::int64_t(8 * options.csv.maxRows));
    } else if (key == "atom types") {
      count(atomTypes, 1 << 20);
    } else if (key == "bond types") {
      count(bondTypes, 1 << 20);
    } else if (key == "angles" || key == "dihedrals" || key == "impropers" ||
               key == "angle types" || key == "dihedral types" || key == "improper types" ||
               key == "ellipsoids" || key == "lines" || key == "triangles" || key == "bodies") {
      if (w[0] != "0")
        t.error(l.number, "",
                fmt::format("'{}': debond reads discs and bonds only; give 0 or leave the line out",
                            l.text));
    } else if (key == "extra bond per atom" || key == "extra special per atom" ||
               key == "extra angle per atom" || key == "extra dihedral per atom" ||
               key == "extra improper per atom") {
      integerOf(t, l.number, "the count", w[0], 0, std::numeric_limits<std::int64_t>::max());
    } else if (key == "xlo xhi" || key == "ylo yhi" || key == "zlo zhi") {
      // The box: not used (the particles give the specimen's extent), but numbers.
      for (std::size_t i = 0; i < 2 && i < w.size(); ++i) parseReal(t, l.number, "", w[i]);
    } else if (tilt) {
      for (std::size_t i = 0; i < 3; ++i) parseReal(t, l.number, "", w[i]);
    } else {
      t.error(l.number, "",
              fmt::format("unknown header line '{}' (expected e.g. 'N atoms', 'N bonds', "
                          "'N atom types', 'N bond types', 'xlo xhi')",
                          std::string(l.text.substr(0, 60))));
    }
  }
  if (!errors.empty()) return out;
  if (!atoms) {
    t.error(k < lines.size() ? lines[k].number : lastLine, "",
            "the header has no 'N atoms' line before the first section");
    return out;
  }
  if (*atoms > 0 && !atomTypes) {
    t.error(k < lines.size() ? lines[k].number : lastLine, "",
            "the header has no 'N atom types' line");
    return out;
  }
  out.hasBonds = bonds && *bonds > 0;
  if (out.hasBonds && !bondTypes) {
    t.error(k < lines.size() ? lines[k].number : lastLine, "",
            "the header counts bonds but has no 'N bond types' line");
    return out;
  }
  // Sections: the line that opens each, then its lines.
  struct Block {
    Section kind;
    int line;
    std::string_view comment;
    std::vector<Line> rows;
  };
  std::vector<Block> blocks;
  for (; k < lines.size(); ++k) {
    const Line& l = lines[k];
    if (std::isalpha(static_cast<unsigned char>(l.text.front()))) {
      const auto s = sectionOf(l.text);
      if (!s) {
        t.error(l.number, "",
                fmt::format("unknown section '{}' (read: Atoms, Velocities, Bonds, Atom Type "
                            "Labels, Bond Type Labels; skipped: Masses, Pair Coeffs, PairIJ "
                            "Coeffs, Bond Coeffs)",
                            std::string(l.text.substr(0, 60))));
        blocks.push_back({Section::Skipped, l.number, {}, {}});
        continue;
      }
      for (const Block& b : blocks)
        if (b.kind == *s && *s != Section::Skipped)
          t.error(l.number, "", fmt::format("section '{}' given twice (line {})", l.text, b.line));
      blocks.push_back({*s, l.number, l.comment, {}});
      continue;
    }
    if (blocks.empty()) {
      t.error(l.number, "", "a data line before any section");
      continue;
    }
    blocks.back().rows.push_back(l);
  }
  if (!errors.empty()) return out;
  const auto find = [&](Section s) -> const Block* {
    for (const Block& b : blocks)
      if (b.kind == s) return &b;
    return nullptr;
  };
  const auto countMatches = [&](const Block& b, std::int64_t n, std::string_view what) {
    if (std::int64_t(b.rows.size()) == n) return true;
    t.error(b.line, "",
            fmt::format("section '{}' has {} lines where the header counts {} {}", what,
                        b.rows.size(), n, what == "Velocities" ? "atoms" : what));
    return false;
  };
  // Type labels: from the file, else the scenario's lists.
  const auto labels = [&](Section s, std::int64_t types, const std::vector<std::string>& given,
                          const char* what, const char* key) {
    std::vector<std::string> names(std::size_t(std::max<std::int64_t>(types, 0)));
    const Block* b = find(s);
    if (!b) {
      for (std::size_t i = 0; i < names.size() && i < given.size(); ++i) names[i] = given[i];
      return names;
    }
    for (const Line& l : b->rows) {
      const auto w = words(l.text);
      if (w.size() != 2) {
        t.error(l.number, "", fmt::format("a {} label line is 'type label'", what));
        continue;
      }
      const auto type = integerOf(t, l.number, "the type", w[0], 1, types);
      if (!type) continue;
      std::string& name = names[std::size_t(*type - 1)];
      if (!name.empty())
        t.error(l.number, "", fmt::format("{} type {} is labelled twice", what, *type));
      name = std::string(w[1]);
    }
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i].empty())
        t.error(b->line, "", fmt::format("{} type {} has no label", what, i + 1));
    (void)key;
    return names;
  };
  const std::vector<std::string> groupOf = labels(Section::AtomLabels, atomTypes.value_or(0),
                                                  options.atomTypes, "atom", "specimen.atom_types");
  const std::vector<std::string> kindOf = labels(Section::BondLabels, bondTypes.value_or(0),
                                                 options.bondTypes, "bond", "specimen.bond_types");
  if (!errors.empty()) return out;

  // Atoms.
  const Block* atomBlock = find(Section::Atoms);
  if (!atomBlock) {
    t.error(lastLine, "", "the file has no Atoms section");
    return out;
  }
  if (!countMatches(*atomBlock, *atoms, "atoms")) return out;
  if (atomBlock->rows.empty()) {
    t.error(atomBlock->line, "", "the Atoms section lists no atoms");
    return out;
  }
  std::string style(atomBlock->comment);
  if (style.empty()) {
    // No style comment: the number of fields tells (image flags optional).
    const std::size_t n = words(atomBlock->rows.front().text).size();
    style = n == 7 || n == 10 ? "sphere" : n == 8 || n == 11 ? "bpm/sphere" : "";
  }
  if (style != "sphere" && style != "bpm/sphere") {
    t.error(atomBlock->line, "",
            fmt::format("atom style '{}': debond reads the atom styles sphere (atom-ID atom-type "
                        "diameter density x y z) and bpm/sphere (atom-ID molecule-ID atom-type "
                        "diameter density x y z); name it as 'Atoms # sphere'",
                        style.substr(0, 40)));
    return out;
  }
  out.style = style;
  const bool bpm = style == "bpm/sphere";
  const std::size_t fields = bpm ? 8 : 7;
  std::optional<Real> plane;
  for (const Line& l : atomBlock->rows) {
    if (t.full()) break;
    const auto w = words(l.text);
    if (w.size() != fields && w.size() != fields + 3) {
      t.error(l.number, "",
              fmt::format("{} fields where atom style {} has {} (or {} with image flags)", w.size(),
                          style, fields, fields + 3));
      continue;
    }
    CsvParticle p;
    p.line = l.number;
    const std::size_t o = bpm ? 1 : 0;  // the molecule ID
    const auto id = integerOf(t, l.number, "the atom ID", w[0], 1, kMaxId);
    if (bpm) integerOf(t, l.number, "the molecule ID", w[1], 0, kMaxId);
    const auto type = integerOf(t, l.number, "the atom type", w[1 + o], 1, *atomTypes);
    const auto d = parseReal(t, l.number, "", w[2 + o]);
    const auto rho = parseReal(t, l.number, "", w[3 + o]);
    const auto x = parseReal(t, l.number, "", w[4 + o]);
    const auto y = parseReal(t, l.number, "", w[5 + o]);
    const auto z = parseReal(t, l.number, "", w[6 + o]);
    if (!id || !type || !d || !rho || !x || !y || !z) continue;
    if (!(*d > 0) || !(*rho > 0)) {
      t.error(l.number, "",
              fmt::format("diameter {} m and density {} kg/m^3 must be > 0", *d, *rho));
      continue;
    }
    p.tag = static_cast<std::uint32_t>(*id);
    p.radius = 0.5 * *d;
    p.density = *rho;
    p.pos = {*x, *y};
    if (!plane) plane = *z;
    if (std::abs(*z - *plane) > kLammpsPlaneTolerance * p.radius) {
      t.error(l.number, "",
              fmt::format("z = {} m is not the plane of the first atom (z = {} m): debond is 2D; "
                          "every atom must have the same z (within {:g} of its radius)",
                          *z, *plane, kLammpsPlaneTolerance));
      continue;
    }
    if (w.size() == fields + 3) {
      bool fine = true, zero = true;
      for (std::size_t i = 0; i < 3; ++i) {
        const auto f =
            integerOf(t, l.number, "the image flag", w[fields + i], -(1LL << 31), (1LL << 31) - 1);
        fine &= f.has_value();
        zero &= f == std::int64_t(0);
      }
      if (!fine) continue;
      if (!zero) {
        t.error(l.number, "", "non-zero image flags: write the unwrapped positions");
        continue;
      }
    }
    const std::string& group = groupOf[std::size_t(*type - 1)];
    if (group.empty()) {
      t.error(l.number, "",
              fmt::format("atom type {} has no group: give an Atom Type Labels section or "
                          "specimen.atom_types in the scenario",
                          *type));
      continue;
    }
    if (!checkGroup(t, l.number, "", group, options.csv.groups)) continue;
    p.group = group;
    out.particles.rows.push_back(std::move(p));
  }
  if (!errors.empty()) return out;
  checkParticleRows(t, out.particles.rows, options.csv.overlapTolerance, "");
  if (!errors.empty()) return out;
  const auto rowOf = [&](std::uint32_t tag) -> CsvParticle* {
    auto& rows = out.particles.rows;
    const auto it =
        std::lower_bound(rows.begin(), rows.end(), tag,
                         [](const CsvParticle& p, std::uint32_t v) { return p.tag < v; });
    return it != rows.end() && it->tag == tag ? &*it : nullptr;
  };

  // Velocities: atom-ID vx vy vz wx wy wz; the plane's only.
  if (const Block* b = find(Section::Velocities); b && countMatches(*b, *atoms, "Velocities")) {
    std::vector<int> seen(out.particles.rows.size(), 0);
    for (const Line& l : b->rows) {
      if (t.full()) break;
      const auto w = words(l.text);
      if (w.size() != 7) {
        t.error(l.number, "",
                fmt::format("{} fields where a velocity line has 7 (atom-ID vx vy vz wx wy wz)",
                            w.size()));
        continue;
      }
      const auto id = integerOf(t, l.number, "the atom ID", w[0], 1, kMaxId);
      Real v[6] = {};
      bool fine = id.has_value();
      for (std::size_t i = 0; i < 6; ++i) {
        const auto x = parseReal(t, l.number, "", w[1 + i]);
        fine &= x.has_value();
        if (x) v[i] = *x;
      }
      if (!fine) continue;
      CsvParticle* p = rowOf(static_cast<std::uint32_t>(*id));
      if (!p) {
        t.error(l.number, "", fmt::format("no atom has ID {}", *id));
        continue;
      }
      int& first = seen[std::size_t(p - out.particles.rows.data())];
      if (first) {
        t.error(l.number, "", fmt::format("atom {} has a velocity on line {} already", *id, first));
        continue;
      }
      first = l.number;
      if (v[2] != 0 || v[3] != 0 || v[4] != 0) {
        t.error(l.number, "",
                "vz, wx and wy must be 0: debond is 2D (velocity in x and y, spin about z)");
        continue;
      }
      p->vel = {v[0], v[1]};
      p->spin = v[5];
    }
  }
  if (!errors.empty()) return out;

  // Bonds: bond-ID bond-type atom1 atom2.
  const Block* bondBlock = find(Section::Bonds);
  if (out.hasBonds && !bondBlock) {
    t.error(lastLine, "",
            fmt::format("the header counts {} bonds but there is no Bonds section", *bonds));
    return out;
  }
  if (bondBlock && !countMatches(*bondBlock, bonds.value_or(0), "bonds")) return out;
  if (bondBlock) {
    for (const Line& l : bondBlock->rows) {
      if (t.full()) break;
      const auto w = words(l.text);
      if (w.size() != 4) {
        t.error(
            l.number, "",
            fmt::format("{} fields where a bond line has 4 (bond-ID type atom1 atom2)", w.size()));
        continue;
      }
      const auto id = integerOf(t, l.number, "the bond ID", w[0], 1, kMaxId);
      const auto type = integerOf(t, l.number, "the bond type", w[1], 1, bondTypes.value_or(0));
      const auto a = integerOf(t, l.number, "the atom ID", w[2], 1, kMaxId);
      const auto b = integerOf(t, l.number, "the atom ID", w[3], 1, kMaxId);
      if (!id || !type || !a || !b) continue;
      CsvBond bond;
      bond.line = l.number;
      bond.tagI = static_cast<std::uint32_t>(*a);
      bond.tagJ = static_cast<std::uint32_t>(*b);
      bond.kind = kindOf[std::size_t(*type - 1)];
      if (bond.kind.empty()) {
        t.error(l.number, "",
                fmt::format("bond type {} has no kind: give a Bond Type Labels section or "
                            "specimen.bond_types in the scenario",
                            *type));
        continue;
      }
      if (!checkBondEnds(t, out.particles, bond, "", "")) continue;
      out.bonds.rows.push_back(std::move(bond));
    }
    if (errors.empty()) checkBondPairs(t, out.bonds.rows);
  }
  return out;
}

LammpsData readLammpsData(const std::filesystem::path& path, const LammpsReadOptions& options) {
  LammpsData out;
  out.particles.source = out.bonds.source = path.string();
  const std::string text = readSpecimenText(path, options.csv.maxBytes, out.particles.errors);
  if (!out.particles.errors.empty()) return out;
  return parseLammpsData(text, path.string(), options);
}

std::string formatLammpsData(std::span<const CsvParticle> particles, std::span<const CsvBond> bonds,
                             const std::vector<std::string>& groups,
                             const std::vector<std::string>& kinds, std::string_view title) {
  Real x0 = 0, x1 = 0, y0 = 0, y1 = 0, r = 0;
  for (std::size_t k = 0; k < particles.size(); ++k) {
    const CsvParticle& p = particles[k];
    if (k == 0) {
      x0 = x1 = p.pos.x;
      y0 = y1 = p.pos.y;
    }
    x0 = std::min(x0, p.pos.x - p.radius);
    x1 = std::max(x1, p.pos.x + p.radius);
    y0 = std::min(y0, p.pos.y - p.radius);
    y1 = std::max(y1, p.pos.y + p.radius);
    r = std::max(r, p.radius);
  }
  const auto typeOf = [](const std::vector<std::string>& names, const std::string& n) {
    return std::size_t(std::find(names.begin(), names.end(), n) - names.begin()) + 1;
  };
  std::string out = fmt::format("{}\n\n{} atoms\n{} atom types\n", title, particles.size(),
                                std::max<std::size_t>(groups.size(), 1));
  if (!bonds.empty()) out += fmt::format("{} bonds\n{} bond types\n", bonds.size(), kinds.size());
  out +=
      fmt::format("\n{:.17g} {:.17g} xlo xhi\n{:.17g} {:.17g} ylo yhi\n{:.17g} {:.17g} zlo zhi\n",
                  x0, x1, y0, y1, -r, r);
  out += "\nAtom Type Labels\n\n";
  for (std::size_t k = 0; k < groups.size(); ++k) out += fmt::format("{} {}\n", k + 1, groups[k]);
  if (!bonds.empty()) {
    out += "\nBond Type Labels\n\n";
    for (std::size_t k = 0; k < kinds.size(); ++k) out += fmt::format("{} {}\n", k + 1, kinds[k]);
  }
  out += "\nAtoms # bpm/sphere\n\n";
  for (const CsvParticle& p : particles)
    out += fmt::format("{} 1 {} {:.17g} {:.17g} {:.17g} {:.17g} 0\n", std::uint64_t(p.tag) + 1,
                       typeOf(groups, p.group), 2 * p.radius, p.density, p.pos.x, p.pos.y);
  out += "\nVelocities\n\n";
  for (const CsvParticle& p : particles)
    out += fmt::format("{} {:.17g} {:.17g} 0 0 0 {:.17g}\n", std::uint64_t(p.tag) + 1, p.vel.x,
                       p.vel.y, p.spin);
  if (!bonds.empty()) {
    out += "\nBonds\n\n";
    for (std::size_t k = 0; k < bonds.size(); ++k)
      out += fmt::format("{} {} {} {}\n", k + 1, typeOf(kinds, bonds[k].kind),
                         std::uint64_t(bonds[k].tagI) + 1, std::uint64_t(bonds[k].tagJ) + 1);
  }
  return out;
}

}  // namespace debond
