// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The modulus of one DCB arm, measured in the same code before the DCB runs
// (docs/virtual-tests.md section 4: "E the arms' modulus measured in the same code").
// The arm is built alone from the DCB scenario: the specimen is the arm
// group's region, packed the same way, with the bond rules within that group
// only. Its left-end column is held (vx = vy = 0), its right-end column is
// pulled along +x, slowly, to a small strain, then held until the motion has
// died out (with local damping 0.7, whatever the DCB uses: the measurement
// is static). Then
//   stress = (tension on the left grip + tension on the right grip) / 2 / (h t)
//   strain = du_x/dx, the least-squares slope of the axial displacement
//            against the initial x of the particles in the middle third
//   E      = stress / strain
// with h the arm's extent in y and t the out-of-plane thickness. The grip
// strain (change of grip separation over the initial separation) is given
// beside it as a check of uniformity.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "scenario/scenario_def.h"

namespace debond {

struct ArmTensionOptions {
  Real strain = 1e-4;  ///< grip strain to pull to (no unit), small and > 0
  /// Duration of the pull and of the hold, each in units of (columns x the
  /// stability time step), which is a lower bound of the time an axial wave
  /// takes to cross the arm; 40 is about ten crossings for parallel bonds.
  Real rampLength = 40;
};

struct ArmTensionResult {
  Real modulus = 0;            ///< stress / middle-third strain (unit: Pa)
  Real gripModulus = 0;        ///< stress / grip strain (unit: Pa)
  Real stress = 0;             ///< (unit: Pa), > 0 in tension
  Real strain = 0;             ///< middle-third du_x/dx (no unit)
  Real gripStrain = 0;         ///< (no unit)
  Real armThickness = 0;       ///< h (unit: m)
  Real gaugeLength = 0;        ///< initial distance between the grip centres (unit: m)
  Real kineticOverStrain = 0;  ///< at the measurement: the quasi-static check (no unit)
  std::size_t particleCount = 0;
  std::int64_t steps = 0;
  Real timeStep = 0;                ///< (unit: s)
  double wallSeconds = 0;           ///< (unit: s)
  std::vector<std::string> errors;  ///< empty when the measurement is valid
  bool ok() const { return errors.empty(); }
};

/// Measure the modulus of the DCB's arm made of group `group` (a name of the
/// scenario's [[group]], which must have a region).
ArmTensionResult measureArmModulus(const ScenarioDef& dcb, const std::string& group,
                                   const ArmTensionOptions& options = {});

}  // namespace debond
