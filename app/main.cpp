// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The `debond` command line: run, check, info.
#include <CLI/CLI.hpp>
#include <omp.h>

#include "app/commands.h"

#ifndef DEBOND_SOURCE_DIR
#define DEBOND_SOURCE_DIR "."
#endif

int main(int argc, char** argv) {
  CLI::App app{"debond: discrete element fracture of fibre composites (2D)"};
  app.require_subcommand(1);
  int threads = 0;
  app.add_option("--threads", threads, "OpenMP threads (default: all cores)");

  debond::RunOptions run;
  run.sourceDir = DEBOND_SOURCE_DIR;
  auto* runCmd = app.add_subcommand("run", "run a scenario into a new output folder");
  runCmd->add_option("scenario", run.scenario, "scenario file (TOML)")->required()->check(CLI::ExistingFile);
  runCmd->add_option("-o,--output", run.outDir, "output folder (default runs/<name>)");
  runCmd->add_option("--set", run.overrides, "override a key, e.g. --set blade.velocity=0.05");
  runCmd->add_flag("--force", run.force, "if the output folder exists, use the next free suffix");
  runCmd->add_option("--threads", threads, "OpenMP threads");

  std::string resumeDir;
  auto* resumeCmd = app.add_subcommand("resume", "continue a stopped run from its last checkpoint");
  resumeCmd->add_option("dir", resumeDir, "run folder")->required()->check(CLI::ExistingDirectory);
  resumeCmd->add_option("--threads", threads, "OpenMP threads");

  std::string checkFile;
  std::vector<std::string> checkSet;
  auto* checkCmd = app.add_subcommand("check", "validate a scenario and print it resolved");
  checkCmd->add_option("scenario", checkFile, "scenario file (TOML)")->required()->check(CLI::ExistingFile);
  checkCmd->add_option("--set", checkSet, "override a key");

  std::string infoDir;
  auto* infoCmd = app.add_subcommand("info", "summary of a finished run");
  infoCmd->add_option("dir", infoDir, "run folder")->required();

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  if (threads > 0) omp_set_num_threads(threads);
  if (*runCmd) return debond::runCommand(run);
  if (*resumeCmd) return debond::resumeCommand(resumeDir, run.sourceDir);
  if (*checkCmd) return debond::checkCommand(checkFile, checkSet);
  if (*infoCmd) return debond::infoCommand(infoDir);
  return 2;
}
