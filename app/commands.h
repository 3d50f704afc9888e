// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The commands of the `debond` program, one file each.
#pragma once

#include <string>
#include <vector>

namespace debond {

struct ParseResult;

/// Prints a failed parse's diagnostics (file:line:column: key: message) and
/// returns exit code 2: bad input, nothing run or written.
int reportScenarioErrors(const ParseResult& parsed);

struct RunOptions {
  std::string scenario;
  std::string outDir;
  std::vector<std::string> overrides;  ///< "key.path=value"
  bool force = false;
  bool profile = false;   ///< print the time per step stage at the end
  std::string sourceDir;  ///< where scripts/ lives
};

/// Exit codes: 0 done, 1 the run failed, 2 bad input.
int runCommand(const RunOptions& opt);
int resumeCommand(const std::string& runDir, const std::string& sourceDir, bool profile = false);
int checkCommand(const std::string& scenario, const std::vector<std::string>& overrides);
int infoCommand(const std::string& runDir);

struct ExportOptions {
  std::string runDir;
  std::string format = "csv";
  std::string outDir;  ///< empty = the run folder
};

/// Writes the run's latest state as particles.csv and bonds.csv; 2 when the
/// folder holds no world file or a file to write exists.
int exportCommand(const ExportOptions& opt);

struct StudyOptions {
  std::string studyFile;
  std::string outDir;                  ///< empty = runs/<study name>
  std::vector<std::string> overrides;  ///< --set for every run, after the study's own
  int jobs = 0;                        ///< runs at a time; 0 = one per core
  bool dryRun = false;                 ///< validate and list the runs, write nothing
  std::string sourceDir;               ///< where scripts/ lives
};

/// A parameter study (docs/studies.md). Exit codes: 0 every run completed,
/// 1 a run failed (the others still ran), 2 a bad study file (nothing written).
int studyCommand(const StudyOptions& opt);

}  // namespace debond
