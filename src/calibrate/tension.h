// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The virtual tension test as a library (docs/virtual-tests.md sections 1-3, docs/models.md
// section 6): a specimen strip whose end strips ("grips", a few diameters
// each, given in the scenario as two [[boundary]] entries that fix vx) are
// pulled apart along x, sampled as it deforms, and the stress-strain curve
// reduced to modulus, Poisson's ratio, 0.2 % offset yield, peak, plateau end
// and failure strain. The grips are told apart by their x position, so a
// symmetric pull (both grips driven at -v and +v) and a pull against a held
// grip are handled alike.
// Measured per sample (engineering quantities, initial geometry):
//   strain  = (change of the grip separation) / gauge length, the gauge
//             length being the initial distance between the grips' inner
//             edges (the innermost grip centres);
//   stress  = (tension on the left grip + tension on the right grip) / 2
//             / (width t), each end's tension being the x force that the
//             specimen puts on that grip, positive when it pulls the grip in;
//   middle-third strains = the affine fit u = u0 + G x0 (least squares)
//             to the displacements of the particles in the middle third of
//             the gauge: axial = G_xx, lateral = G_yy (the mean change of
//             width over width, with every particle of the section counted,
//             not only the outermost layer, which is noisy in a random
//             packing).
// Decision: the modulus and Poisson's ratio are slopes against the
// middle-third axial strain, away from the grips, where the stress is
// uniaxial (the grips restrain the lateral contraction near the ends, which
// would make a grip-strain modulus depend on the specimen's aspect ratio);
// the grip-strain slope is reported beside it ("grip modulus"). Yield, peak,
// plateau and failure are read on the stress-grip strain curve, because after
// localisation only the grips see the whole elongation. 2D is read as plane
// stress: a sheet of thickness t, whose E and nu compare directly with 3D ones.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "scenario/scenario_def.h"
#include "setup/build_world.h"
#include "world/world.h"

namespace debond {

/// Which particles are grips and which are measured, found once at the start.
struct TensionGeometry {
  std::vector<std::uint32_t> leftGrip, rightGrip;  ///< tags of the grip particles
  std::vector<std::uint32_t> middle;  ///< tags of the free particles in the middle third
  std::vector<Vec2> start;            ///< initial position by tag (unit: m)
  Real width = 0;                     ///< stress width (unit: m), > 0
  Real thickness = 1;                 ///< out-of-plane thickness t (unit: m)
  Real gaugeLength = 0;               ///< initial distance between the grips' inner edges (unit: m)
  Real separationRate = 0;            ///< v_right - v_left (unit: m/s), > 0 in tension
  std::vector<std::string> errors;    ///< empty when the specimen is usable
};

/// Finds the grips among the fixed-vx particles of `load` (driven and held),
/// splitting them by x about the specimen's centre, and the middle third of
/// the gauge. `width` (unit: m) is the stress width; 0 takes the particles'
/// extent in y (max y + r - min y + r).
TensionGeometry tensionGeometry(const World& w, const Loading& load, Real width = 0);

/// One sample of the test.
struct TensionSample {
  Real time = 0;  ///< (unit: s)
  std::int64_t step = 0;
  Real strain = 0;             ///< grip strain (no unit), > 0 in tension
  Real stress = 0;             ///< engineering stress (unit: Pa), > 0 in tension
  Real axialStrainMiddle = 0;  ///< G_xx of the middle third (no unit)
  Real lateralStrain = 0;      ///< G_yy of the middle third (no unit), < 0 when it narrows
  Real forceLeft = 0;          ///< tension on the left grip (unit: N)
  Real forceRight = 0;         ///< tension on the right grip (unit: N)
  Real kineticOverStrain = 0;  ///< quasi-static check (no unit)
  std::uint64_t yielded = 0;   ///< bonds yielded so far (all kinds)
  std::uint64_t broken = 0;    ///< bonds broken so far (all kinds)
  EnergyLedger energy{};       ///< the world's energy ledger, strain energy refreshed
};

/// Measure the current state of `w` (refreshes the strain energy).
TensionSample measureTension(World& w, const TensionGeometry& g);

/// The strain window over which the elastic slopes are fitted.
struct TensionWindow {
  enum class Basis {
    PeakStress,  ///< samples before the peak with stress in [lo, hi] x peak stress
    Strain,      ///< samples with grip strain in [lo, hi]
  };
  Basis basis = Basis::PeakStress;
  Real lo = 0.1;  ///< fraction of the peak stress, or grip strain
  Real hi = 0.5;  ///< fraction of the peak stress, or grip strain
};

/// How yield, plateau end and failure are read off the curve.
struct TensionCriteria {
  Real yieldOffset = 0.002;    ///< offset of the yield line (no unit): 0.2 %
  Real plateauFraction = 0.9;  ///< plateau ends where the stress falls below this x peak
  Real failureFraction = 0.1;  ///< failed where the stress falls below this x peak
};

/// What one tension test gives. Quantities not reached are NaN, with the
/// matching `has...` flag false.
struct TensionResult {
  Real modulus = 0;                 ///< slope of stress vs middle-third strain (unit: Pa)
  Real gripModulus = 0;             ///< slope of stress vs grip strain (unit: Pa)
  Real poisson = 0;                 ///< -d(lateral)/d(axial), middle third (no unit)
  Real linearity = 0;               ///< R^2 of the stress fit in the window, in [0, 1]
  int windowSamples = 0;            ///< samples in the fitted window
  Real windowLo = 0, windowHi = 0;  ///< grip strains spanned by the window (no unit)
  bool hasYield = false;
  Real yieldStress = 0;  ///< 0.2 % offset yield (unit: Pa)
  Real yieldStrain = 0;  ///< grip strain at yield (no unit)
  Real peakStress = 0;   ///< (unit: Pa)
  Real peakStrain = 0;   ///< grip strain at the peak (no unit)
  bool hasPlateauEnd = false;
  Real plateauStrain = 0;  ///< grip strain where the stress drops below plateauFraction x peak
  bool failed = false;
  Real failureStrain = 0;  ///< grip strain where the stress drops below failureFraction x peak
  // Filled by runTension only.
  std::vector<TensionSample> samples;
  std::size_t particleCount = 0;
  std::int64_t steps = 0;
  Real timeStep = 0;                 ///< (unit: s)
  Real wallSeconds = 0;              ///< wall-clock time of the run (unit: s)
  Real gaugeLength = 0;              ///< (unit: m)
  Real width = 0;                    ///< (unit: m)
  Real porosity = 0;                 ///< packing porosity reached (scenario runs only)
  Real coordination = 0;             ///< mean coordination of the packing (scenario runs only)
  std::string status = "completed";  ///< or what stopped the run early
  std::vector<std::string> errors;   ///< empty when the test and its analysis are valid
  bool ok() const { return errors.empty(); }
};

/// Reduce a stress-strain record to the quantities above.
TensionResult analyseTension(const std::vector<TensionSample>& samples,
                             const TensionWindow& window = {},
                             const TensionCriteria& criteria = {});

struct TensionOptions {
  Real targetStrain = 0;      ///< stop at this grip strain; 0 = the scenario's [stop]
  bool stopAtFailure = true;  ///< stop once the stress has dropped below failureFraction x peak
  Real maxStrain = 0.5;       ///< never pull beyond this grip strain (no unit)
  int samples = 200;          ///< samples up to the target (else the maximum) strain, >= 10
  /// Grip speed ramp: the grips start at rest and reach their prescribed
  /// speed smoothly (half a cosine) over the time the full speed would take
  /// to reach this grip strain (the strain at the ramp's end is half of it).
  /// It keeps the stress wave of a sudden start out of the elastic slope
  /// (a few wave transits of the gauge are enough). 0 = full speed from the
  /// first step, as a scenario's prescribed velocity.
  Real rampStrain = 0;
  /// Stress width (unit: m); 0 = the specimen rectangle's height (scenario
  /// runs), else the particles' extent in y.
  Real width = 0;
  TensionWindow window;
  TensionCriteria criteria;
  /// Called after each sample (progress); may be empty.
  std::function<void(const TensionSample&)> onSample;
};

/// Run the test on a world that is ready to step (initialize() done).
TensionResult runTension(World& w, const TensionGeometry& g, const TensionOptions& options);

/// Build the scenario's world (buildWorld) and run the test on it. Errors of
/// the scenario or of the run come back in `errors`.
TensionResult runTension(const ScenarioDef& def, const TensionOptions& options);

/// Same, keeping the built world (for pictures of the broken specimen).
TensionResult runTension(const ScenarioDef& def, const TensionOptions& options, BuildResult& built);

}  // namespace debond
