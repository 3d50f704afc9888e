// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// From a 3D ScenarioDef (world.dimension = 3) to a World3 ready to step, in
// the order of the 2D set-up (setup/build_world.h): specimen (random sphere
// packing, lattice or saved sphere world), groups by region, contact laws
// by material, bonds by rule between touching spheres, boundary conditions,
// walls (whose default stiffness follows the stiffest contact), and the
// Loading record the run driver measures.
#pragma once

#include <string>
#include <vector>

#include "scenario/scenario_def.h"
#include "setup/build_world.h"
#include "specimen/packing3.h"
#include "specimen/region3.h"
#include "world/world3.h"

namespace debond {

/// Figures of the 3D specimen, measured after it is made.
struct PackingReport3 {
  SpherePackStats stats;         ///< porosity, contacts, coordination (specimen/packing3.h)
  Real bondCoordination = 0;     ///< 2 bonds / spheres
  bool overBoundingBox = false;  ///< a saved specimen: measured over the spheres' bounding box
};

struct BuildResult3 {
  World3 world;
  Loading loading;  ///< the same record as 2D; `bladeWall` is always -1
  PackingReport3 packing;
  std::vector<GroupDensity> groups;  ///< one per group, in the scenario's order
  std::string specimen;              ///< the specimen before loading, as a world file
  std::vector<std::string> errors;   ///< empty on success; each names file:line and key
  std::vector<std::string> notes;    ///< facts worth printing (counts)
};

/// Region of the scenario as a specimen Region3.
Region3 toRegion3(const Region3Def& def);

/// Build the sphere world. Errors come back in `errors`; nothing is written.
BuildResult3 buildWorld3(const ScenarioDef& def);

}  // namespace debond
