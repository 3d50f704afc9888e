// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Read-only views of a sphere world (World3) for the run's writers: the
// history row (loading displacement and force, energies, bond counts by kind
// and state, contact counts, each wall's force). The 2D views are in
// report/world_report.h; the columns follow the same names where the
// quantity is the same.
#pragma once

#include <string>
#include <vector>

#include "core/vec3.h"
#include "setup/build_world.h"
#include "world/world3.h"

namespace debond {

/// Columns of a sphere world's history.csv (SI units in the names): time_s,
/// step, disp_m and force_N (along the loading direction, as 2D's disp_m and
/// force_x_N), disp_{x,y,z}_m and force_{x,y,z}_N (their components), the
/// energy columns and kinetic_over_strain, <kind>_{intact,yielded,broken},
/// contacts, wall_contacts, and per wall wall_<name>_{fx,fy,fz}_N (the force
/// the spheres push on it) and wall_<name>_disp_m (along its velocity).
std::vector<std::string> historyColumns(const World3& w);

/// A wall's displacement along its velocity (unit: m); 0 for a wall at rest.
Real wallDisplacement(const Wall3& wall);

/// Direction of motion of a driven sphere (its prescribed velocity,
/// normalised); false when it does not move.
bool drivenDirection3(const World3& w, std::uint32_t tag, Vec3& along);

/// Loading displacement (unit: m): the loading wall's displacement along its
/// velocity, else the mean displacement of the driven spheres, each along
/// its own direction of motion.
Real loadingDisplacement(const World3& w, const Loading& load, const std::vector<Vec3>& start);

/// The loading displacement as a vector (unit: m): the loading wall's
/// displacement, else the mean displacement of the driven spheres.
Vec3 loadingDisplacementVector(const World3& w, const Loading& load,
                               const std::vector<Vec3>& start);

/// The force the loading source exerts on the specimen (unit: N): `along`
/// its motion (a platen pressing in, a grip pulling out read positive; over
/// driven spheres each resolved along its own direction, so two grips pulled
/// apart add up: the force conjugate to loadingDisplacement), and `vector`,
/// its x, y, z components (the sum of the reactions on the driven spheres;
/// two opposite grips cancel there).
struct LoadingForce3 {
  Real along = 0;
  Vec3 vector;
};
LoadingForce3 loadingForce(const World3& w, const Loading& load);

/// Sphere-sphere contacts whose surfaces overlap now (a pair whose intact
/// bond replaces the contact is not one), and sphere-wall contacts that act.
struct TouchingContacts3 {
  std::uint64_t spheres = 0;
  std::uint64_t walls = 0;
};
TouchingContacts3 touchingContacts(const World3& w);

/// One history row, matching historyColumns. Refreshes the strain energy.
std::vector<double> historyRow(World3& w, const Loading& load, const std::vector<Vec3>& start);

}  // namespace debond
