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

#include <array>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "core/vec2.h"
#include "core/vec3.h"

namespace debond {

/// Largest particle or bond file read (bytes): room for the code's particle
/// limit (20 million) at ~25 bytes a row, far below what exhausts memory.
inline constexpr std::size_t kCsvMaxBytes = std::size_t(512) << 20;

/// Overlap beyond this fraction of the smaller radius is refused (the
/// scenario's specimen.max_overlap): a specimen under load overlaps by a
/// fraction of a per cent where its contacts carry force; much more is a
/// slip of units or a particle listed twice.
inline constexpr Real kCsvOverlapTolerance = 0.01;

/// One particle row (SI units: m, m/s, rad/s).
struct CsvParticle {
  Vec2 pos;
  Real radius = 0;
  std::string group;
  std::uint32_t tag = 0;  ///< the file's tag; its row position (from 0) when there is no tag column
  Vec2 vel;
  Real spin = 0;
  /// The disc density a file gives (unit: kg/m^3; LAMMPS data files), 0 = none.
  Real density = 0;
  int line = 0;  ///< line of the file it came from (1 = the header)
};

/// One sphere row of a 3D export (SI units: m, m/s, rad/s): what
/// `debond export` writes for a sphere world (docs/exchange.md, "3D runs").
struct CsvParticle3 {
  Vec3 pos;
  Real radius = 0;
  std::string group;
  std::uint32_t tag = 0;
  Vec3 vel;
  Vec3 spin;
  Real density = 0;  ///< the sphere's density (unit: kg/m^3), without density scaling
};

/// The optional per-bond coefficients of a bond list, in force units
/// (docs/exchange.md, "Per-bond coefficients"): each replaces, for its bond
/// only, what the bond's [[bonds.rule]] would derive.
enum class BondColumn : std::uint8_t {
  Kn,         ///< normal stiffness of the bond (unit: N/m), > 0
  Ks,         ///< shear stiffness of the bond (unit: N/m), > 0
  KRot,       ///< bending stiffness (unit: N m/rad), > 0; parallel_bond
  Fnc,        ///< tensile strength (unit: N), > 0
  Fsc,        ///< shear strength at zero normal force (unit: N), > 0
  MomentArm,  ///< moment's weight in the tensile test (unit: 1/m), >= 0; parallel_bond
  TanPhi,     ///< slope of the shear strength with the normal force, >= 0; parallel_bond
  UpMax,      ///< plastic displacement at which it breaks (unit: m), > 0; softening_bond
};
inline constexpr std::size_t kBondColumnCount = 8;
/// The columns' names in the file, in BondColumn order.
inline constexpr const char* kBondColumnNames[kBondColumnCount] = {
    "kn", "ks", "k_rot", "fn_c", "fs_c", "moment_arm", "tan_phi", "up_max"};

/// One bond row: the pair by the particles' tags, its kind label; `model`
/// and `state` as written by the export (empty when the file has no such column).
struct CsvBond {
  std::uint32_t tagI = 0, tagJ = 0;
  std::string kind;
  std::string model;
  std::string state;  ///< "intact", "yielded" or "broken"
  int line = 0;
  /// Per-bond coefficients by BondColumn; unset (no column, or an empty
  /// field) = the rule's value.
  std::array<std::optional<Real>, kBondColumnCount> coeff{};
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

/// Problems found in a specimen file, as "file:line: column 'c': message"
/// (no column part when `column` is empty); at most kSpecimenMaxErrors.
inline constexpr std::size_t kSpecimenMaxErrors = 20;
class SpecimenErrors {
 public:
  SpecimenErrors(std::string source, std::vector<std::string>& errors)
      : m_source(std::move(source)), m_errors(errors) {}
  bool full() const { return m_errors.size() >= kSpecimenMaxErrors; }
  std::size_t count() const { return m_errors.size(); }
  void error(int line, std::string_view column, const std::string& message);
  const std::string& source() const { return m_source; }

 private:
  std::string m_source;
  std::vector<std::string>& m_errors;
};

/// What every specimen format shares (the CSV lists here, the LAMMPS data
/// file of specimen_lammps.h): a finite real; a tag, an integer in [0, 2^32).
std::optional<Real> parseReal(SpecimenErrors& t, int line, std::string_view column,
                              std::string_view v);
std::optional<std::uint32_t> parseTag(SpecimenErrors& t, int line, std::string_view column,
                                      std::string_view v);
/// A group name that is one of `groups` (any non-empty name when `groups` is empty).
bool checkGroup(SpecimenErrors& t, int line, std::string_view column, const std::string& group,
                const std::vector<std::string>& groups);
/// Sorts the rows by tag; refuses a tag used twice and, if there is none,
/// two particles overlapping by more than overlapTolerance x the smaller radius.
void checkParticleRows(SpecimenErrors& t, std::vector<CsvParticle>& rows, Real overlapTolerance,
                       std::string_view tagColumn);
/// A bond's ends are tags of `particles` (sorted by tag), and two particles.
bool checkBondEnds(SpecimenErrors& t, const CsvParticles& particles, const CsvBond& b,
                   std::string_view columnI, std::string_view columnJ);
/// No pair bonded twice, in either order.
void checkBondPairs(SpecimenErrors& t, const std::vector<CsvBond>& rows);
/// The whole text of a regular file of at most maxBytes; empty with a message otherwise.
std::string readSpecimenText(const std::filesystem::path& path, std::size_t maxBytes,
                             std::vector<std::string>& errors);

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
/// tag_i, tag_j, kind required; model, state and the coefficient columns of
/// BondColumn optional (an empty coefficient field = not given). Refused
/// besides the above: a tag no particle has, a bond of a particle with
/// itself, a pair listed twice (in either order), a state other than intact,
/// yielded, broken, a coefficient that is not finite or out of its range,
/// more than 8 bonds per particle. Whether a coefficient applies to the
/// bond's model is for the set-up to check: only it knows the rule.
CsvBonds parseBondsCsv(std::string_view text, const std::string& source,
                       const CsvParticles& particles, std::size_t maxBytes = kCsvMaxBytes);

/// Read a file (a regular file of at most maxBytes) and parse it as above.
CsvParticles readParticlesCsv(const std::filesystem::path& path,
                              const CsvReadOptions& options = {});
CsvBonds readBondsCsv(const std::filesystem::path& path, const CsvParticles& particles,
                      std::size_t maxBytes = kCsvMaxBytes);

/// The files' text: x, y, radius, group, tag, vx, vy, spin and tag_i, tag_j,
/// kind, model, state and the coefficient columns (empty where unset),
/// every real with 17 significant digits (read back exactly).
std::string formatParticlesCsv(std::span<const CsvParticle> rows);
std::string formatBondsCsv(std::span<const CsvBond> rows);
/// The sphere list of a 3D export: x,y,z,radius,group,tag,vx,vy,vz,wx,wy,wz,density.
std::string formatParticlesCsv3(std::span<const CsvParticle3> rows);

}  // namespace debond
