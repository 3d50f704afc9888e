// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// What the DCB test measures on a World (docs/virtual-tests.md section 4), read-only:
// the opening (the separation of the two pulled ends), the pulling force, the
// crack tip (the first intact interface bond from the left: the smallest x of
// an unbroken interface bond) and the interface forces ahead of it (Fig. 9).
// Positions along the interface are material: contact points in the initial
// configuration, so that the crack tip moves only when a bond breaks.
// The arms are told apart by the sign of the prescribed vertical velocity of
// their pulled particles, and the interface bonds are those joining a
// particle of the upper arm's group to one of the lower arm's, so the probe
// needs nothing from the scenario but its loading.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "bonds/bond_store.h"
#include "setup/build_world.h"
#include "world/world.h"

namespace debond {

/// The DCB's parts, found once at the start.
struct DcbGeometry {
  std::vector<std::uint32_t> upperEnd;  ///< tags of the pulled particles moving up (+y)
  std::vector<std::uint32_t> lowerEnd;  ///< tags of the pulled particles moving down (-y)
  std::vector<Vec2> start;              ///< initial positions by tag (unit: m)
  std::int32_t upperGroup = -1;         ///< group of the upper arm
  std::int32_t lowerGroup = -1;         ///< group of the lower arm
  std::size_t interfaceBonds = 0;       ///< bonds joining the two groups at the start
  Real loadLine = 0;                    ///< mean initial x of the pulled particles (unit: m)
  Real armThickness = 0;                ///< h of the upper arm: its extent in y (unit: m)
  Real length = 0;                      ///< extent of the specimen in x (unit: m)
  Real initialTip = 0;                  ///< crack tip at the start (unit: m)
  Real openingRate = 0;                 ///< v_upper - v_lower (unit: m/s), > 0
  std::vector<std::string> errors;      ///< empty when the world is a usable DCB
};

/// Find the arms, the interface and the load line. Errors when there are no
/// pulled particles in one of the directions, no interface bonds, or the
/// pulled particles of one arm span two groups.
DcbGeometry dcbGeometry(const World& w, const Loading& load);

/// Total opening: mean displacement in y of the upper pulled particles minus
/// that of the lower ones (unit: m).
Real dcbOpening(const World& w, const DcbGeometry& g);

/// Pulling forces (unit: N): the y reactions that keep each arm's end at its
/// velocity, each positive when it pulls its arm away from the other.
struct DcbForces {
  Real upper = 0;
  Real lower = 0;
  Real mean() const { return 0.5 * (upper + lower); }
};
DcbForces dcbForces(const World& w, const DcbGeometry& g);

/// Initial x of the first unbroken interface bond's contact point (unit: m),
/// or NaN when the interface is broken through.
Real dcbCrackTip(const World& w, const DcbGeometry& g);

/// One interface bond at one moment.
struct InterfaceBondSample {
  Real x = 0;            ///< contact point x in the initial configuration (unit: m)
  Real normalForce = 0;  ///< F^n (unit: N), > 0 compressive (docs/models.md section 1)
  Real shearForce = 0;   ///< F^s (unit: N)
  Real plasticDisp = 0;  ///< Up (unit: m)
  Real area = 0;         ///< (R_i + R_j) t, the interface a bond stands for (unit: m^2)
  BondStatus status = BondStatus::Intact;
};

/// Every interface bond, sorted by x.
std::vector<InterfaceBondSample> dcbInterface(const World& w, const DcbGeometry& g);

/// Counts of interface bonds by status: [intact, yielded, broken].
std::array<std::uint64_t, 3> dcbInterfaceCounts(const World& w, const DcbGeometry& g);

}  // namespace debond
