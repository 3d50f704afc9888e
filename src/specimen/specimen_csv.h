// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// A specimen as plain text (docs/exchange.md): a particle list and a bond
// list, each a CSV file with a header line naming its columns. This layer
// reads and writes plain rows and knows nothing of the World; set-up
// (setup/build_world.cpp) turns the rows into one, and setup/specimen_export.h
// turns a World back into rows. Every refusal names the file, the line and
// the column it comes from.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/vec2.h"

namespace debond {

/// Largest particle or bond file read (bytes): room for the code's particle
/// limit (20 million) at ~25 bytes a row, far below what exhausts memory.
inline constexpr std::size_t kCsvMaxBytes = std::size_t(512) << 20;

/// Overlap beyond this fraction of the smaller radius is refused: a packed
/// specimen touches, it does not interpenetrate.
inline constexpr Real kCsvOverlapTolerance = 1e-3;

/// One particle row (SI units: m, m/s, rad/s).
struct CsvParticle {
  Vec2 pos;
  Real radius = 0;
  std::string group;
  std::uint32_t tag = 0;  ///< the file's tag; its row position (from 0) when there is no tag column
  Vec2 vel;
  Real spin = 0;
  int line = 0;  ///< line of the file it came from (1 = the header)
};

/// One bond row: the pair by the particles' tags, its kind label; `model`
/// and `state` as written by the export (empty when the file has no such column).
struct CsvBond {
  std::uint32_t tagI = 0, tagJ = 0;
  std::string kind;
  std::string model;
  std::string state;  ///< "intact", "yielded" or "broken"
  int line = 0;
};

struct CsvParticles {
  std::string source;               ///< the file named in the messages
  std::vector<CsvParticle> rows;    ///< sorted by tag
  std::vector<std::string> errors;  ///< "file:line: column 'x': message"; empty on success
};

struct CsvBonds {
  std::string source;
  std::vector<CsvBond> rows;  ///< in the file's order
  std::vector<std::string> errors;
};

struct CsvReadOptions {
  std::vector<std::string> groups;  ///< the known group names; empty = any name
  std::size_t maxBytes = kCsvMaxBytes;
  std::size_t maxRows = 20'000'000;  ///< the code's particle limit
  Real overlapTolerance = kCsvOverlapTolerance;
};

/// Parse the text of a particle file. Columns x, y, radius, group are
/// required; tag, vx, vy, spin optional; any order; `#` lines and blank
/// lines are skipped. Refused: a missing, unknown or repeated column, a row
/// with the wrong number of fields, a value that is not a finite number, a
/// radius <= 0, a tag that is not an integer in [0, 2^32), a repeated tag,
/// a group not in `groups`, two particles overlapping by more than
/// overlapTolerance x the smaller radius, an empty file, a text over
/// maxBytes, more than maxRows particles.
CsvParticles parseParticlesCsv(std::string_view text, const std::string& source,
                               const CsvReadOptions& options = {});

/// Parse the text of a bond file against the particles it joins. Columns
/// tag_i, tag_j, kind required; model, state optional. Refused besides the
/// above: a tag no particle has, a bond of a particle with itself, a pair
/// listed twice (in either order), a state other than intact, yielded, broken,
/// more than 8 bonds per particle.
CsvBonds parseBondsCsv(std::string_view text, const std::string& source,
                       const CsvParticles& particles, std::size_t maxBytes = kCsvMaxBytes);

/// Read a file (a regular file of at most maxBytes) and parse it as above.
CsvParticles readParticlesCsv(const std::filesystem::path& path,
                              const CsvReadOptions& options = {});
CsvBonds readBondsCsv(const std::filesystem::path& path, const CsvParticles& particles,
                      std::size_t maxBytes = kCsvMaxBytes);

/// The files' text: x, y, radius, group, tag, vx, vy, spin and tag_i, tag_j,
/// kind, model, state, every real with 17 significant digits (read back exactly).
std::string formatParticlesCsv(std::span<const CsvParticle> rows);
std::string formatBondsCsv(std::span<const CsvBond> rows);

}  // namespace debond
