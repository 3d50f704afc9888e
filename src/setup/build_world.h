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

struct BuildResult {
  World world;
  Loading loading;
  PackingReport packing;
  std::string specimen;               ///< the specimen before loading, as a world file
  std::vector<std::string> errors;    ///< empty on success
  std::vector<std::string> notes;     ///< facts worth printing (counts, speed-ups)
};

/// Region of the scenario as a specimen Region.
Region toRegion(const RegionDef& def);

/// Build the world. Errors (e.g. a region that holds no particles) come back
/// in `errors`; nothing is written anywhere.
BuildResult buildWorld(const ScenarioDef& def);

}  // namespace debond
