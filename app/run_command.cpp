// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// `debond run` and `debond resume`: the command line's side of the library's
// run driver (run/run_driver.h), which does the work and prints the report.
#include "app/commands.h"
#include "run/run_driver.h"

namespace debond {

int runCommand(const RunOptions& opt) {
  RunRequest request;
  request.scenario = opt.scenario;
  request.overrides = opt.overrides;
  request.outDir = opt.outDir;
  request.force = opt.force;
  request.sourceDir = opt.sourceDir;
  return runScenario(request, terminalHooks(opt.profile)).code;
}

int resumeCommand(const std::string& runDir, const std::string& sourceDir, bool profile) {
  return resumeRun(runDir, sourceDir, terminalHooks(profile)).code;
}

}  // namespace debond
