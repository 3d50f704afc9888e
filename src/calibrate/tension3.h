// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The virtual tension test of a sphere world (World3): tension.h in 3D. A
// bar (a box or a cylinder along x) whose end sections, the grips, have a
// prescribed vx (the spheres with kFixVx, split by x about the bar's centre;
// whatever else the scenario fixes stays fixed, the calibration specimen
// leaves vy, vz and the spins free as the 2D test does) is pulled apart
// along x. Per sample:
//   strain  = (change of the grip separation) / gauge length, the gauge
//             length being the distance between the innermost grip centres;
//   stress  = (tension on the left grip + tension on the right grip) / 2 / A,
//             A the cross-section: the box's y-z face or the cylinder's
//             pi r^2 (scenario runs), else the spheres' y-z extent;
//   middle-third strains = the affine fit u = u0 + G (x0 - mean x0) (least
//             squares, 3 x 3) to the displacements of the free spheres in
//             the middle third of the gauge: axial G_xx, lateral G_yy and G_zz.
// The reduction is analyseTension's (modulus and Poisson's ratio against
// G_xx, yield, peak, plateau and failure on the grip strain), run once with
// G_yy and once with G_zz as the lateral strain: nu_y and nu_z are both
// reported, and `poisson` is their mean.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "calibrate/tension.h"
#include "scenario/scenario_def.h"
#include "setup/build_world3.h"
#include "world/world3.h"

namespace debond {

/// The grips and the middle third of a sphere bar, found once at the start.
struct TensionGeometry3 {
  std::vector<std::uint32_t> leftGrip, rightGrip;  ///< tags of the grip spheres
  std::vector<std::uint32_t> middle;               ///< tags of the free spheres in the middle third
  std::vector<Vec3> start;                         ///< initial position by tag (unit: m)
  Real area = 0;                                   ///< stress cross-section A (unit: m^2), > 0
  Real gaugeLength = 0;             ///< distance between the innermost grip centres (unit: m)
  Real separationRate = 0;          ///< v_right - v_left (unit: m/s), > 0 in tension
  std::vector<std::string> errors;  ///< empty when the specimen is usable
};

/// Finds the grips among the spheres whose vx is fixed, splitting them by x
/// about the bar's centre, and the middle third of the gauge. `area` (unit:
/// m^2) is the stress cross-section; 0 takes the spheres' extent in y times
/// their extent in z (each max + r - min + r).
TensionGeometry3 tensionGeometry3(const World3& w, Real area = 0);

/// One sample: the 2D sample's quantities (lateralStrain is G_yy) and G_zz.
struct TensionSample3 : TensionSample {
  Real lateralStrainZ = 0;  ///< G_zz of the middle third (no unit), < 0 when it thins
};

/// Measure the current state of `w` (refreshes the strain energy).
TensionSample3 measureTension3(World3& w, const TensionGeometry3& g);

/// What a 3D test gives: TensionResult with `poisson` the mean of nu_y and
/// nu_z, `width` the square root of the cross-section, and the two ratios.
struct TensionResult3 : TensionResult {
  Real poissonY = 0;                 ///< -d G_yy / d G_xx (no unit)
  Real poissonZ = 0;                 ///< -d G_zz / d G_xx (no unit)
  Real area = 0;                     ///< (unit: m^2)
  std::vector<Real> lateralStrainZ;  ///< G_zz per sample of `samples` (runTension3 only)
};

/// Reduce a 3D record (see above).
TensionResult3 analyseTension3(const std::vector<TensionSample3>& samples,
                               const TensionWindow& window = {},
                               const TensionCriteria& criteria = {});

/// Run the test on a sphere world ready to step (initialize() done).
/// TensionOptions::width is not used: the cross-section is the geometry's.
TensionResult3 runTension3(World3& w, const TensionGeometry3& g, const TensionOptions& options);

/// Build the scenario's sphere world (buildWorld3) and run the test on it,
/// the cross-section from the specimen region (a box, or a cylinder along x),
/// the target strain from [stop] unless the options give one. Errors of the
/// scenario or of the run come back in `errors`; `built` keeps the world.
TensionResult3 runTension3(const ScenarioDef& def, const TensionOptions& options,
                           BuildResult3& built);
TensionResult3 runTension3(const ScenarioDef& def, const TensionOptions& options);

/// The cross-section of a 3D specimen region pulled along x: a box's y-z
/// face, a cylinder along x's pi r^2; 0 for any other shape.
Real crossSection3(const Region3Def& region);

}  // namespace debond
