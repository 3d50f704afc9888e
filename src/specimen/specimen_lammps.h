// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// A specimen as a LAMMPS data file (docs/exchange.md, "LAMMPS data files"):
// atom styles sphere and bpm/sphere, 2D (one z for all), read into the same
// particle and bond rows as the CSV lists of specimen_csv.h, so that set-up
// treats both alike, and written from such rows for LAMMPS's read_data.
#pragma once

#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "specimen/specimen_csv.h"

namespace debond {

/// |z - z of the first atom| beyond this fraction of the atom's radius is
/// refused: the specimen must lie in one plane.
inline constexpr Real kLammpsPlaneTolerance = 1e-6;

struct LammpsReadOptions {
  CsvReadOptions csv;                  ///< the known groups, the limits, the overlap tolerance
  std::vector<std::string> atomTypes;  ///< group of atom type k + 1, when the file has no labels
  std::vector<std::string> bondTypes;  ///< bond kind of bond type k + 1, likewise
};

struct LammpsData {
  std::string style;       ///< "sphere" or "bpm/sphere"
  CsvParticles particles;  ///< tags = atom IDs; `density` set; errors of the whole file
  CsvBonds bonds;          ///< tags = atom IDs; kind = the bond type's label
  bool hasBonds = false;   ///< the header counts bonds (> 0)
};

/// Parse a data file's text. Refused, each at its line: a header line or
/// section it does not know, an atom style other than sphere and bpm/sphere,
/// a count that disagrees with its section, a missing Atoms section (or Bonds
/// section when the header counts bonds), a value that is not a finite
/// number or integer, an atom ID used twice or out of [1, 2^32), a type
/// outside 1 .. the header's types, a type without a label (and no
/// scenario list), a group the scenario does not declare, a diameter or
/// density <= 0, atoms out of one plane, a velocity or spin out of the plane,
/// a bond naming an unknown atom or an atom itself, a pair bonded twice,
/// overlapping particles.
LammpsData parseLammpsData(std::string_view text, const std::string& source,
                           const LammpsReadOptions& options);
LammpsData readLammpsData(const std::filesystem::path& path, const LammpsReadOptions& options);

/// The text of a data file of atom style bpm/sphere (with Bonds when there
/// are bonds): atom ID = tag + 1, type labels from `groups` and `kinds` (type
/// k + 1 is name k), diameter 2 r, the rows' density, z = 0, a box of the
/// particles' extent, the rows' velocities and spins; every real with 17
/// significant digits.
std::string formatLammpsData(std::span<const CsvParticle> particles, std::span<const CsvBond> bonds,
                             const std::vector<std::string>& groups,
                             const std::vector<std::string>& kinds, std::string_view title);

}  // namespace debond
