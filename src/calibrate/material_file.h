// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The material file that `debond calibrate` writes, in the layout of
// scenarios/materials/*.toml: a [[material]] (density, contact modulus,
// stiffness ratio, friction) and one [[bonds.rule]] for the material's own
// group pair, preceded by a comment header that keeps the record of the
// calibration: the targets, what the last virtual test reached and the
// remaining error of each, whether each was met or shown out of reach, the
// reading of 2D (plane stress), the specimen and test settings, the number
// of tests and their wall time, and the command that produced the file.
#pragma once

#include <string>

#include "calibrate/search.h"
#include "calibrate/targets.h"

namespace debond {

/// The text of the material file. `commandLine` is quoted in the header.
std::string materialFileText(const CalibrationTargets& t, const CalibrationOutcome& out,
                             const std::string& commandLine);

/// One line per target: "modulus  target 60 GPa  achieved 59.9 GPa  error -0.2 %  met".
std::string describeCheck(const TargetCheck& c);

/// One line per virtual test: its parameters and what it measured.
std::string describeTest(const CalibrationTest& test);

}  // namespace debond
