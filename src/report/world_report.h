// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// Read-only views of a World for the writers: the history row (energies,
// loading, bond counts by kind and state), the picture scene (discs by
// group, yielded bonds black, broken bonds red, walls), and the ParaView
// frames. Nothing here mutates the world.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "io/picture.h"
#include "io/vtu_writer.h"
#include "setup/build_world.h"
#include "world/world.h"
#include "world/world3.h"

namespace debond {

/// Names and values of the energy ledger's terms (unit: J), in the order and
/// with the names of history.csv and of summary.json's results.energy.
std::vector<std::string> energyColumns();
std::vector<double> energyValues(const EnergyLedger& e);

/// Columns of history.csv for this world (SI units in the names). `contacts`
/// and `wall_contacts` count the touching contacts (touchingContacts). Every wall
/// adds wall_<name>_fx_N and wall_<name>_fy_N (the force the particles push
/// on it) and wall_<name>_disp_m (its displacement along its direction of
/// motion, wallDisplacement).
std::vector<std::string> historyColumns(const World& w);

/// A wall's displacement along its direction of motion (unit: m).
Real wallDisplacement(const Wall& wall);

/// Loading displacement (unit: m): the loading wall's displacement along
/// its motion, else the blade's travel, else the mean displacement of the
/// driven particles along the loading direction.
Real loadingDisplacement(const World& w, const Loading& load, const std::vector<Vec2>& start);

/// Loading force (unit: N): the force the loading wall exerts on the
/// specimen along (x) and across (y) its motion; else the force the blade
/// exerts on the specimen (the cutting force is its x component), else the sum of the reactions
/// that keep the driven particles at their prescribed velocity, each resolved along (x) and across
/// (y) its own direction of motion: the force whose product with the rate of loadingDisplacement is
/// the power put in. One grip pulled against a held end gives the grip force; two grips pulled
/// apart give the sum of both (twice the force in the specimen).
Vec2 loadingForce(const World& w, const Loading& load);

/// Length of the interface (bonds of kind "interface") whose bonds are
/// broken, measured along x (unit: m).
Real debondedLength(const World& w);

/// Contacts whose surfaces overlap now: disc-disc contacts (a pair joined by
/// an intact bond that replaces the contact is not one) and disc-wall contacts.
struct TouchingContacts {
  std::uint64_t discs = 0;
  std::uint64_t walls = 0;
};
TouchingContacts touchingContacts(const World& w);

/// One history row, matching historyColumns. Refreshes the strain energy.
std::vector<double> historyRow(World& w, const Loading& load, const std::vector<Vec2>& start);

/// Picture of the specimen with bond-state markers and walls.
/// `view` crops (e.g. a close-up of the blade tip); `network` adds contact
/// force lines.
void writeWorldPicture(const World& w, const std::filesystem::path& pngPath,
                       const std::filesystem::path& svgPath, const std::string& title,
                       std::optional<PictureBox> view = {}, bool network = false);

/// One ParaView frame: particles_<k>.vtu and bonds_<k>.vtu, added to `index`.
void writeWorldVtu(const World& w, const std::filesystem::path& dir, int frame, PvdIndex& index);

/// The same frame for a sphere world: spheres with radius, velocity, spin,
/// group and average stress; bonds as lines with kind, state and normal force.
void writeWorldVtu(const World3& w, const std::filesystem::path& dir, int frame, PvdIndex& index);

}  // namespace debond
