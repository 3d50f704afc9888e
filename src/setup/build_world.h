// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// From a ScenarioDef to a World ready to step: specimen (packing or
// lattice), groups by region, contact laws by material, bonds by group pair,
// boundary conditions, walls and the microbond blade. Everything a run needs
// to know about its loading (which wall is the blade, which particles are
// pulled) comes back in a Loading record, so the driver never re-reads the
// scenario's geometry.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "scenario/scenario_def.h"
#include "specimen/packing.h"
#include "specimen/region.h"
#include "world/world.h"

namespace debond {

/// What the run measures as its loading displacement and force.
struct Loading {
  int bladeWall = -1;                 ///< index of the blade wall, or -1
  int wall = -1;                      ///< wall named by [loading] source (takes precedence), or -1
  std::vector<std::uint32_t> driven;  ///< particles with a prescribed velocity (by tag)
  std::vector<std::uint32_t> held;    ///< particles fixed at zero velocity (by tag)
  Real speed = 0;                     ///< loading speed (unit: m/s)
};

/// Density of one group of the specimen, after packing. A packed assembly
/// is lighter than its discs: bulk density = disc density x solid fraction.
struct GroupDensity {
  std::string name;
  std::size_t particles = 0;
  /// Disc area / the group's area of the specimen region (2D), 1 - its
  /// porosity; NaN where the region is not known.
  Real solidFraction = 0;
  Real discDensity = 0;   ///< (unit: kg/m^3), before density scaling
  Real bulkDensity = 0;   ///< discDensity x solidFraction (unit: kg/m^3); NaN where not known
  bool fromBulk = false;  ///< `bulk_density` was given: the disc density follows from it
};

struct BuildResult {
  World world;
  Loading loading;
  PackingReport packing;
  std::vector<GroupDensity> groups;  ///< one per group, in the scenario's order
  std::string specimen;              ///< the specimen before loading, as a world file
  std::vector<std::string> errors;   ///< empty on success
  std::vector<std::string> notes;    ///< facts worth printing (counts, speed-ups)
};

/// Region of the scenario as a specimen Region.
Region toRegion(const RegionDef& def);

/// Linear contact between the particles of two materials: moduli (or
/// stiffnesses) in series, the smaller friction, the mean stiffness ratio
/// (docs/models.md section 3). Both dimensions use it.
LinearContactParams combineMaterials(const MaterialDef& a, const MaterialDef& b);

/// "file:line:col: key: message" for a problem set-up finds with a table or
/// key of the scenario ("file: message" when only the file is known).
std::string describeAt(const SourcePos& p, std::string_view message);

/// Build the world. Errors (e.g. a region that holds no particles) come back
/// in `errors`; nothing is written anywhere.
BuildResult buildWorld(const ScenarioDef& def);

}  // namespace debond
