// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// `debond export RUN_DIR --format csv|lammps [-o OUT_DIR]`: the run's latest
// state (checkpoint.dbw while a run is stopped part way, final.dbw once it has
// finished, else specimen.dbw, the specimen before loading) as particles.csv
// and bonds.csv (a sphere world's with z and the vector velocity and spin),
// or as the LAMMPS data file specimen.data (discs only; docs/exchange.md). An existing file is
// never overwritten: each file is written whole under a temporary name and then linked to its name,
// which fails if the name exists.
#include <fmt/format.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "app/commands.h"
#include "io/atomic_file.h"
#include "scenario/parse.h"
#include "setup/specimen_export.h"
#include "specimen/specimen_lammps.h"
#include "world/world_file.h"

namespace debond {

namespace fs = std::filesystem;

namespace {

/// A name the CSV files cannot hold as it is (their fields are split at
/// commas and trimmed; a `#` would start a comment line).
bool unsafeName(const std::string& s) {
  return s.empty() || s.find_first_of(",\n\r\"") != std::string::npos || s.front() == ' ' ||
         s.front() == '\t' || s.back() == ' ' || s.back() == '\t' || s.front() == '#';
}

bool taken(const fs::path& p) {
  std::error_code ec;
  return fs::symlink_status(p, ec).type() != fs::file_type::not_found;
}

/// Writes `content` to `path` unless it exists: false (nothing written) if it does.
bool writeNew(const fs::path& path, const std::string& content) {
  fs::path tmp = path;
  tmp += ".partial";
  writeFileAtomic(tmp, content);
  const int rc = ::link(tmp.c_str(), path.c_str());
  const int err = errno;
  ::unlink(tmp.c_str());
  if (rc == 0) return true;
  if (err == EEXIST) return false;
  throw std::runtime_error(
      fmt::format("cannot create '{}': {}", path.string(), std::strerror(err)));
}

/// particles.csv and bonds.csv into `out`, neither if either exists:
/// exit 0 with the summary line, else 2.
int writeCsvPair(const fs::path& out, const std::string& particlesText,
                 const std::string& bondsText, const std::string& what) {
  const fs::path particles = out / "particles.csv", bonds = out / "bonds.csv";
  for (const fs::path& p : {particles, bonds})
    if (taken(p)) {
      fmt::print(stderr,
                 "debond: {} exists; export never overwrites a file: remove it or name another "
                 "folder with -o\n",
                 p.string());
      return 2;
    }
  fs::create_directories(out);
  if (!writeNew(particles, particlesText) || !writeNew(bonds, bondsText)) {
    fmt::print(stderr,
               "debond: a file appeared in {} while exporting; export never overwrites a "
               "file\n",
               out.string());
    return 2;
  }
  fmt::print("exported {} to {} and {}\n", what, particles.string(), bonds.string());
  return 0;
}

bool unsafeNames(const std::string& source, const std::vector<std::string>& groups,
                 const std::vector<std::string>& kinds) {
  for (const auto* names : {&groups, &kinds})
    for (const std::string& n : *names)
      if (unsafeName(n)) {
        fmt::print(stderr,
                   "debond: {}: the name '{}' cannot be written to a CSV field (a comma, quote, "
                   "line break, leading '#' or surrounding blanks)\n",
                   source, n);
        return true;
      }
  return false;
}

/// particles.csv and bonds.csv of a sphere world (docs/exchange.md, "3D runs").
int exportSpheres(const ExportOptions& opt, const fs::path& dir, const fs::path& source,
                  const World3& w, Real densityScale) {
  if (opt.format != "csv") {
    fmt::print(stderr,
               "debond: {} is a 3D (sphere) run: export writes it as CSV only (--format csv); "
               "a LAMMPS data file is written for disc worlds\n",
               source.string());
    return 2;
  }
  if (unsafeNames(source.string(), w.groupNames, w.bondKindNames)) return 2;
  const SpecimenRows3 rows = specimenRows(w, densityScale);
  const fs::path out = opt.outDir.empty() ? dir : fs::path(opt.outDir);
  return writeCsvPair(
      out, formatParticlesCsv3(rows.particles), formatBondsCsv(rows.bonds),
      fmt::format("{} spheres and {} bonds from {} (step {}, t = {:g} s)", rows.particles.size(),
                  rows.bonds.size(), source.string(), w.stepCount, w.time));
}

}  // namespace

int exportCommand(const ExportOptions& opt) {
  const fs::path dir(opt.runDir);
  fs::path source;
  for (const char* name : {"checkpoint.dbw", "final.dbw", "specimen.dbw"})
    if (source.empty() && fs::is_regular_file(dir / name)) source = dir / name;
  if (source.empty()) {
    fmt::print(stderr,
               "debond: {} has no checkpoint.dbw, final.dbw or specimen.dbw: not a run folder\n",
               opt.runDir);
    return 2;
  }
  World w;
  World3 sphereWorld;
  bool threeD = false;
  if (const std::string err = loadWorld(source, w); !err.empty()) {
    if (!loadWorld(source, sphereWorld).empty()) {
      fmt::print(stderr, "debond: {}\n", err);
      return 2;
    }
    threeD = true;
  }
  // The masses of a run carry its density scaling; the exported densities
  // are the materials' (the run's resolved scenario says the scale).
  Real densityScale = 1;
  if (fs::is_regular_file(dir / "scenario.toml")) {
    const ParseResult parsed = parseScenario((dir / "scenario.toml").string(), {});
    if (parsed.scenario)
      densityScale = parsed.scenario->densityScale;
    else if (opt.format == "lammps")
      fmt::print(stderr,
                 "debond: warning: {} does not parse (its files moved?): the densities written "
                 "include any density scaling of the run\n",
                 (dir / "scenario.toml").string());
  }
  if (threeD) return exportSpheres(opt, dir, source, sphereWorld, densityScale);
  const SpecimenRows rows = specimenRows(w, densityScale);
  if (unsafeNames(source.string(), w.groupNames, w.bondKindNames)) return 2;
  for (const auto* names : {&w.groupNames, &w.bondKindNames})
    for (const std::string& n : *names)
      if (opt.format == "lammps" && (n.find_first_of(" \t") != std::string::npos ||
                                     std::isdigit(static_cast<unsigned char>(n.front())))) {
        fmt::print(stderr,
                   "debond: {}: the name '{}' cannot be a LAMMPS type label (a blank, or a digit "
                   "first)\n",
                   source.string(), n);
        return 2;
      }
  const fs::path out = opt.outDir.empty() ? dir : fs::path(opt.outDir);
  if (opt.format == "lammps") {
    const fs::path data = out / "specimen.data";
    if (taken(data)) {
      fmt::print(stderr,
                 "debond: {} exists; export never overwrites a file: remove it or name another "
                 "folder with -o\n",
                 data.string());
      return 2;
    }
    fs::create_directories(out);
    const std::string title = fmt::format(
        "LAMMPS data file from debond: {} (step {}, t = {:g} s), 2D, thickness {:.17g} m",
        source.string(), w.stepCount, w.time, w.settings.thickness);
    if (!writeNew(data, formatLammpsData(rows.particles, rows.bonds, w.groupNames, w.bondKindNames,
                                         title))) {
      fmt::print(stderr, "debond: {} appeared while exporting; export never overwrites a file\n",
                 data.string());
      return 2;
    }
    fmt::print("exported {} particles and {} bonds from {} (step {}, t = {:g} s) to {}\n",
               rows.particles.size(), rows.bonds.size(), source.string(), w.stepCount, w.time,
               data.string());
    return 0;
  }
  return writeCsvPair(
      out, formatParticlesCsv(rows.particles), formatBondsCsv(rows.bonds),
      fmt::format("{} particles and {} bonds from {} (step {}, t = {:g} s)", rows.particles.size(),
                  rows.bonds.size(), source.string(), w.stepCount, w.time));
}

}  // namespace debond
