// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The calibration targets file (docs/calibration.md): a material's
// macroscopic targets (docs/models.md section 6: E, nu and, for softening bonds,
// the 0.2 % offset yield stress and the strain at the end of the plastic
// plateau), the specimen the virtual tension tests run on, the test settings
// and the starting guesses of the micro-parameters. Parsed with the scenario
// layer's TableReader, so that units, ranges, unknown keys and their
// suggestions behave exactly as in scenario files. Also here: the
// micro-parameters under search and the ScenarioDef of one virtual test
// built from them (no TOML round trip: the test runs the same buildWorld as
// every scenario).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "calibrate/tension.h"
#include "scenario/parse.h"
#include "scenario/scenario_def.h"

namespace debond {

/// The specimen of the virtual tests: a rectangle [0, length] x [0, width],
/// random dense packing, grips of `gripLength` at each end pulled apart at
/// +-velocity. With dimension 3: a box [0, length] x [0, width] x [0, height]
/// of spheres, a random packing or a lattice (tension3.h).
struct CalibrationSpecimen {
  int dimension = 2;  ///< 2: discs; 3: spheres
  /// 3D only: "random", "simple_cubic" or "fcc".
  std::string kind = "random";
  Real radius = 0;          ///< 3D lattices: sphere radius (unit: m), > 0
  Real height = 0;          ///< 3D: extent in z (unit: m); 0 = width
  Real length = 1e-3;       ///< (unit: m), > 0
  Real width = 28.4e-6;     ///< (unit: m), > 0
  Real radiusMin = 1e-6;    ///< (unit: m), > 0
  Real radiusMax = 1.5e-6;  ///< (unit: m), >= radiusMin
  Real porosity = 0.16;     ///< target porosity: 2D in (0, 0.5); 3D default 0.38, in [0.35, 0.7]
  std::uint64_t seed = 1;
  Real gapTolerance = 0.1e-6;  ///< bond installation gap (unit: m), >= 0
  Real gripLength = 0;         ///< (unit: m); 0 = 3 mean diameters
  Real velocity = 0.1;         ///< speed of each grip (unit: m/s), > 0
  Real thickness = 1;          ///< t (unit: m), > 0
  Real localDamping = 0.7;     ///< in [0, 1)
  Real timeStepSafety = 0.5;   ///< in (0, 1]
};

/// The micro-parameters the search adjusts (and those it keeps).
struct MicroParams {
  Real bondModulus = 0;       ///< bond modulus Eb or Ec of the bond (unit: Pa)
  Real contactRatio = 1;      ///< contact modulus / bond modulus, kept fixed
  Real stiffnessRatio = 1;    ///< kn/ks of the bond and of the contact
  Real tensile = 0;           ///< parallel: sigma_c; softening: tensile stress sigma_c (unit: Pa)
  Real shear = 0;             ///< parallel: tau_c; softening: tau_c (unit: Pa)
  Real maxPlasticDisp = 0;    ///< softening: Up_max (unit: m)
  Real radiusMultiplier = 1;  ///< parallel: lambda, kept
  Real momentFactor = 1;      ///< parallel: beta, kept
};

struct CalibrationTargets {
  std::string file;  ///< path of the targets file
  // [material]
  std::string name;           ///< material name written ("glass")
  std::string model;          ///< "parallel_bond" or "softening_bond"
  std::string group;          ///< bond rule groups [group, group]
  std::string kind;           ///< bond rule kind label
  Real density = 2500;        ///< (unit: kg/m^3)
  Real friction = 0.5;        ///< mu of the linear contact
  Real thermalExpansion = 0;  ///< alpha, written with the material (unit: 1/K); not calibrated
  // [targets] and [tolerance]
  Real modulus = 0;               ///< E (unit: Pa), > 0
  Real poisson = 0;               ///< nu (no unit)
  Real yieldStress = 0;           ///< softening: 0.2 % offset yield (unit: Pa)
  Real plateauStrain = 0;         ///< softening: strain where the plateau ends (no unit)
  Real modulusTolerance = 0.01;   ///< relative
  Real poissonTolerance = 0.005;  ///< absolute
  Real yieldTolerance = 0.02;     ///< relative
  Real plateauTolerance = 0.05;   ///< relative
  // [specimen]
  CalibrationSpecimen specimen;
  // [test]
  Real elasticStrain = 1e-3;  ///< grip strain of the elastic tests
  Real rampStrain = 3e-4;     ///< grip speed ramp (TensionOptions::rampStrain)
  Real maxStrain = 0.1;       ///< softening: the strength tests stop here at the latest
  int maxTests = 20;          ///< virtual tests in all, >= 2
  int samples = 200;          ///< samples per test
  TensionWindow window;       ///< elastic window
  TensionCriteria criteria;
  Real stiffnessRatioMin = 1;  ///< search range of kn/ks
  Real stiffnessRatioMax = 20;
  // [start]
  MicroParams start;

  bool softening() const { return model == "softening_bond"; }
};

struct TargetsParse {
  std::optional<CalibrationTargets> targets;  ///< present only when `errors` is empty
  std::vector<Diagnostic> errors;
};

/// Read and validate a targets file. Never throws.
TargetsParse parseTargets(const std::string& path);

/// The scenario of one virtual tension test with these micro-parameters.
ScenarioDef tensionScenario(const CalibrationTargets& t, const MicroParams& p);

/// The [[material]] and [[bonds.rule]] of these micro-parameters.
MaterialDef materialDef(const CalibrationTargets& t, const MicroParams& p);
BondDef bondDef(const CalibrationTargets& t, const MicroParams& p);

/// Options of one virtual test: elastic (to elasticStrain) or to failure.
TensionOptions tensionOptions(const CalibrationTargets& t, bool toFailure);

}  // namespace debond
