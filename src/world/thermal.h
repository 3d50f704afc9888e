// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The thermal residual-stress stage of the sphere world (docs/models.md,
// "Thermal stage"): a temperature change dT applied in equal increments
// before loading, each followed by damped relaxation. An increment changes
// every sphere's radius by dR = alpha_g R dT_inc (alpha_g of its group's
// material); the linear contacts see it through their overlap, and every
// intact or yielded bond, whose normal force is accumulated incrementally,
// gets the normal displacement increment dRi + dRj once, through its state:
// Fn += kn (dRi + dRj). Masses, inertias and the bonds' radii, areas and
// stiffnesses stay as installed. Also here: the mean radial pressure between
// two groups around an axis, the measure of the interface's residual
// clamping (and of the normal pressure behind a friction plateau).
#pragma once

#include <cstdint>
#include <span>

#include "core/vec3.h"

namespace debond {

struct World3;

struct ThermalStageSettings {
  Real deltaT = 0;                 ///< temperature change (unit: K); < 0 cools
  std::int64_t increments = 10;    ///< equal temperature steps, >= 1
  std::int64_t relaxSteps = 1000;  ///< damped steps after each increment, >= 0
  /// > 0: a relaxation ends early once the kinetic energy is below this
  /// fraction of the strain energy (checked every 100 steps); 0 = never early.
  Real kineticRatio = 0;
};

struct ThermalStageResult {
  std::uint32_t status = 0;      ///< the StepStatus bits of all its steps (failure: stopped)
  std::int64_t steps = 0;        ///< time steps taken
  std::int64_t increments = 0;   ///< increments applied
  Real kinetic = 0, strain = 0;  ///< energies at the end (unit: J)
  Real largestRadiusChange = 0;  ///< max |R_end / R_start - 1| over the spheres
};

/// One temperature increment dT (unit: K): each sphere's radius grows by
/// alphaOfGroup[group] R dT, each bond not broken gets Fn += kn (dRi + dRj).
/// Groups past the end of alphaOfGroup have alpha 0. Flags a neighbour rebuild.
/// Returns the largest |dR| / R.
Real applyThermalIncrement(World3& w, std::span<const Real> alphaOfGroup, Real dT);

/// The whole stage: `increments` increments of deltaT / increments, each
/// followed by `relaxSteps` steps with the world's damping, the walls and
/// the prescribed velocities at rest (restored afterwards; fixed components
/// stay fixed). The energy ledger restarts after each increment and at the
/// end (the residual strain energy is the loading's initial energy), and the
/// world's time is set back to where it was, so that loading starts at it.
ThermalStageResult runThermalStage(World3& w, const ThermalStageSettings& s,
                                   std::span<const Real> alphaOfGroup);

/// The mean radial pressure that the spheres of group `outer` exert on those
/// of group `inner` across their interface, around the axis through
/// `axisPoint` along `axisDir` (normalised here), over the interactions whose
/// contact point has its axial coordinate s = (x_c - axisPoint) . axisDir in
/// [sMin, sMax]. Every bond not broken and every touching contact between the
/// two groups counts: its force on the inner sphere F, with e_r the unit
/// radial direction at the contact point, gives
///   p = -sum(F . e_r) / (2 pi a (sMax - sMin))     (> 0 compressive)
/// with a = `radius` when > 0, else the mean radial distance of the counted
/// contact points.
struct RadialPressure {
  Real pressure = 0;                    ///< (unit: Pa), > 0 compressive
  Real radialForce = 0;                 ///< -sum F . e_r (unit: N)
  Real radius = 0;                      ///< a used (unit: m)
  Real meanContactRadius = 0;           ///< mean radial distance of the contact points (unit: m)
  std::size_t bonds = 0, contacts = 0;  ///< interactions counted
};
RadialPressure radialInterfacePressure(const World3& w, std::int32_t inner, std::int32_t outer,
                                       Vec3 axisPoint, Vec3 axisDir, Real sMin, Real sMax,
                                       Real radius = 0);

}  // namespace debond
