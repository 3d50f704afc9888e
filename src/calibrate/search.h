// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The calibration search (docs/virtual-tests.md section 5, docs/models.md section 6):
// virtual tension tests repeated with adjusted micro-parameters until the
// targets are met or shown out of reach. It rests on two exact scalings of
// a quasi-static bonded assembly:
//   * all stiffnesses x s  ->  E x s, nu unchanged (the bond and contact
//     moduli are scaled together, their ratio kept), so E/Eb and nu are
//     functions of the stiffness ratio kratio = kn/ks alone;
//   * all strengths and Up_max x l (softening bonds)  ->  the curve
//     sigma(eps) becomes l sigma(eps / l), so the yield stress over the bond
//     strength and the ratio q = (plateau end - yield strain) / yield strain
//     are functions of rho = Up_max / sigma_c alone.
// Phase 1 (elastic tests, to a small strain): secant steps on nu(ln kratio),
// bracketed once the target is straddled (Illinois), and for each kratio
// the bond modulus Eb = E_target / (E/Eb)(kratio), E/Eb interpolated in
// ln kratio from the tests so far (exact once kratio stops moving). In 2D
// nu is bounded (1/3 for a hexagonal lattice; a random packing differs): if
// the target lies beyond nu at an end of the kratio range, that end is kept,
// nu reported as the closest reached and the target marked out of reach.
// Phase 2 (softening bonds, tests to failure): the same two-level search on
// rho (secant on ln q vs ln rho) and sigma_c = Y_target / (Y/sigma_c)(rho).
// The last test of the search ran with the parameters written out, so every
// achieved value reported is a measured one.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "calibrate/targets.h"
#include "calibrate/tension.h"

namespace debond {

/// One virtual test of the search.
struct CalibrationTest {
  int index = 0;      ///< 1-based
  std::string phase;  ///< "elastic" or "strength"
  MicroParams params;
  TensionResult result;  ///< samples dropped after analysis
};

/// One target against what the last test reached.
struct TargetCheck {
  std::string name;  ///< "modulus", "poisson", "yield_stress", "plateau_strain"
  Real target = 0;
  Real achieved = 0;  ///< NaN when the test did not reach it
  Real error = 0;     ///< relative (modulus, yield, plateau) or absolute (poisson)
  bool relative = true;
  Real tolerance = 0;
  bool met = false;
  bool reachable = true;  ///< false when shown out of reach
  std::string note;       ///< why not met, if it is not
};

struct CalibrationOutcome {
  MicroParams params;   ///< the parameters of the last test, written out
  TensionResult final;  ///< the test of those parameters (with its samples)
  int finalTest = 0;    ///< its 1-based index in `tests`
  std::vector<TargetCheck> checks;
  std::vector<CalibrationTest> tests;
  Real wallSeconds = 0;             ///< (unit: s)
  std::vector<std::string> errors;  ///< a test that could not run or be analysed
  bool allMet() const {
    for (const auto& c : checks)
      if (!c.met) return false;
    return errors.empty() && !checks.empty();
  }
};

/// Run the search. `onTest` (may be empty) is called after every test.
CalibrationOutcome calibrate(const CalibrationTargets& targets,
                             const std::function<void(const CalibrationTest&)>& onTest = {});

}  // namespace debond
