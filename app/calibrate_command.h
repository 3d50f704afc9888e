// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// `debond calibrate` (targets file -> calibrated material file) and
// `debond tension` (one virtual tension test of a scenario, with its
// stress-strain record and pictures). Both live in calibrate_command.cpp.
#pragma once

#include <string>
#include <vector>

namespace debond {

struct CalibrateOptions {
  std::string targets;      ///< targets file (TOML, docs/calibration.md)
  std::string output;       ///< material file to write; empty = print only
  std::string commandLine;  ///< the command as typed, written into the file's header
  bool quiet = false;       ///< no progress lines
};

struct TensionCommandOptions {
  std::string scenario;
  std::vector<std::string> overrides;  ///< "key.path=value"
  std::string outDir;                  ///< default runs/<name>
  bool force = false;                  ///< an existing -o folder gets the next free suffix
  double strain = 0;                   ///< target grip strain; 0 = the scenario's [stop]
  double rampStrain = 0;               ///< grip speed ramp (TensionOptions::rampStrain)
  std::vector<double> window;          ///< elastic window [lo, hi], fractions of the peak stress
  std::string sourceDir;               ///< where scripts/ lives
};

/// Exit codes: 0 done, 1 the run failed or missed its targets, 2 bad input.
int calibrateCommand(const CalibrateOptions& opt);
int tensionCommand(const TensionCommandOptions& opt);

}  // namespace debond
