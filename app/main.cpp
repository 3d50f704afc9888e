// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The `debond` command line: run, resume, check, info, export, calibrate, tension,
// dcb, study.
#include <omp.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cstdlib>
#include <exception>

#include "app/calibrate_command.h"
#include "app/commands.h"
#include "dcb/dcb_driver.h"

#ifndef DEBOND_SOURCE_DIR
#define DEBOND_SOURCE_DIR "."
#endif

int main(int argc, char** argv) {
  CLI::App app{
      "debond: discrete element fracture of fibre composites, discs (2D) and spheres (3D)"};
  app.require_subcommand(1);
  int threads = 0;
  app.add_option("--threads", threads, "OpenMP threads (default: 1, or OMP_NUM_THREADS)");

  debond::RunOptions run;
  run.sourceDir = DEBOND_SOURCE_DIR;
  auto* runCmd = app.add_subcommand("run", "run a scenario into a new output folder");
  runCmd->add_option("scenario", run.scenario, "scenario file (TOML)")
      ->required()
      ->check(CLI::ExistingFile);
  runCmd->add_option("-o,--output", run.outDir, "output folder (default runs/<name>)");
  runCmd->add_option("--set", run.overrides, "override a key, e.g. --set blade.velocity=0.05");
  runCmd->add_flag("--force", run.force, "if the output folder exists, use the next free suffix");
  runCmd->add_flag("--profile", run.profile, "print the time spent in each stage of the step");
  runCmd->add_option("--threads", threads, "OpenMP threads");

  std::string resumeDir;
  auto* resumeCmd = app.add_subcommand("resume", "continue a stopped run from its last checkpoint");
  resumeCmd->add_option("dir", resumeDir, "run folder")->required()->check(CLI::ExistingDirectory);
  resumeCmd->add_option("--threads", threads, "OpenMP threads");
  resumeCmd->add_flag("--profile", run.profile, "print the time spent in each stage of the step");

  std::string checkFile;
  std::vector<std::string> checkSet;
  auto* checkCmd = app.add_subcommand("check", "validate a scenario and print it resolved");
  checkCmd->add_option("scenario", checkFile, "scenario file (TOML)")
      ->required()
      ->check(CLI::ExistingFile);
  checkCmd->add_option("--set", checkSet, "override a key");

  std::string infoDir;
  auto* infoCmd =
      app.add_subcommand("info", "summary of a finished run, or the counts of a world file");
  infoCmd->add_option("dir", infoDir, "run folder, or a world file (.dbw)")->required();

  debond::ExportOptions exportOpt;
  auto* exportCmd =
      app.add_subcommand("export", "write a run's latest state as particles.csv and bonds.csv");
  exportCmd->add_option("dir", exportOpt.runDir, "run folder")
      ->required()
      ->check(CLI::ExistingDirectory);
  exportCmd->add_option("--format", exportOpt.format, "file format (csv)")
      ->required()
      ->check(CLI::IsMember({"csv", "lammps"}));
  exportCmd->add_option("-o,--output", exportOpt.outDir,
                        "folder to write to (default: the run folder)");

  debond::CalibrateOptions calibrate;
  auto* calibrateCmd = app.add_subcommand(
      "calibrate", "calibrate a material's micro-parameters by virtual tension tests");
  calibrateCmd->add_option("targets", calibrate.targets, "targets file (TOML, docs/calibration.md)")
      ->required()
      ->check(CLI::ExistingFile);
  calibrateCmd->add_option("-o,--output", calibrate.output, "material file to write");
  calibrateCmd->add_flag("-q,--quiet", calibrate.quiet, "no line per virtual test");
  debond::TensionCommandOptions tension;
  tension.sourceDir = DEBOND_SOURCE_DIR;
  auto* tensionCmd = app.add_subcommand("tension", "run one virtual tension test of a scenario");
  tensionCmd->add_option("scenario", tension.scenario, "scenario file (TOML, type tension)")
      ->required()
      ->check(CLI::ExistingFile);
  tensionCmd->add_option("-o,--output", tension.outDir, "output folder (default runs/<name>)");
  tensionCmd->add_option("--set", tension.overrides, "override a key");
  tensionCmd->add_option("--strain", tension.strain,
                         "target grip strain (default: the scenario's [stop])");
  tensionCmd
      ->add_option("--window", tension.window,
                   "elastic window: LO HI fractions of the peak stress (default 0.1 0.5)")
      ->expected(2);
  tensionCmd->add_option("--ramp-strain", tension.rampStrain,
                         "ramp the grip speed up over this strain (default 0)");
  tensionCmd->add_flag("--force", tension.force,
                       "if the output folder exists, use the next free suffix");

  debond::DcbRequest dcb;
  dcb.sourceDir = DEBOND_SOURCE_DIR;
  double dcbOpeningMm = 0, dcbFromMm = 0.5, dcbRampMs = 0.5;
  std::vector<double> dcbProfilesMm;
  auto* dcbCmd = app.add_subcommand(
      "dcb", "run a double cantilever beam: arm tension test, DCB, beam theory (paper Figs. 7-9)");
  dcbCmd->add_option("scenario", dcb.scenario, "scenario file (TOML, type dcb)")
      ->required()
      ->check(CLI::ExistingFile);
  dcbCmd->add_option("-o,--output", dcb.outDir, "output folder (default runs/<name>)");
  dcbCmd->add_option("--set", dcb.overrides, "override a key");
  dcbCmd->add_flag("--force", dcb.force, "if the output folder exists, use the next free suffix");
  dcbCmd->add_option("--opening", dcbOpeningMm,
                     "target opening in mm (default: 2 x [stop] displacement)");
  dcbCmd->add_option("--profiles", dcbProfilesMm,
                     "openings in mm for the interface forces (default: sixths of the target)");
  dcbCmd
      ->add_option("--quasi-static-from", dcbFromMm,
                   "opening in mm from which kinetic/strain is checked")
      ->capture_default_str();
  dcbCmd
      ->add_option("--ramp", dcbRampMs,
                   "smooth start: time in ms over which the pulled ends reach their velocity")
      ->capture_default_str();
  dcbCmd->add_flag("!--no-plot", dcb.plot, "do not draw the plots");
  dcbCmd->add_option("--threads", threads, "OpenMP threads");

  debond::StudyOptions study;
  study.sourceDir = DEBOND_SOURCE_DIR;
  auto* studyCmd =
      app.add_subcommand("study", "run a parameter study: many runs, one table, overlaid curves");
  studyCmd->add_option("study", study.studyFile, "study file (TOML, docs/studies.md)")
      ->required()
      ->check(CLI::ExistingFile);
  studyCmd->add_option("-o,--output", study.outDir, "study folder (default runs/<study name>)");
  studyCmd->add_option("-j,--jobs", study.jobs, "runs at a time (default: one per core)")
      ->check(CLI::Range(1, 4096));
  studyCmd->add_option("--set", study.overrides, "override a key in every run");
  studyCmd->add_flag("--dry-run", study.dryRun, "validate and list the runs; run nothing");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : 2;
  }
  // One thread unless asked: at the paper's 7 600 particles the fork/join of
  // a parallel step costs more than it gains on a 2-core machine (DESIGN.md).
  if (threads > 0)
    omp_set_num_threads(threads);
  else if (!std::getenv("OMP_NUM_THREADS"))
    omp_set_num_threads(1);
  // Whatever a command could not do (a full disk, a folder that vanished)
  // ends it with a message and exit code 1, never with a signal.
  try {
    if (*runCmd) return debond::runCommand(run);
    if (*resumeCmd) return debond::resumeCommand(resumeDir, run.sourceDir, run.profile);
    if (*checkCmd) return debond::checkCommand(checkFile, checkSet);
    if (*infoCmd) return debond::infoCommand(infoDir);
    if (*exportCmd) return debond::exportCommand(exportOpt);
    if (*calibrateCmd) {
      calibrate.commandLine = "debond";  // the program's name, not the path it was started by
      for (int k = 1; k < argc; ++k) calibrate.commandLine += " " + std::string(argv[k]);
      return debond::calibrateCommand(calibrate);
    }
    if (*tensionCmd) return debond::tensionCommand(tension);
    if (*dcbCmd) {
      dcb.opening = dcbOpeningMm * 1e-3;
      dcb.quasiStaticFrom = dcbFromMm * 1e-3;
      dcb.rampTime = dcbRampMs * 1e-3;
      for (double p : dcbProfilesMm) dcb.profiles.push_back(p * 1e-3);
      return debond::runDcbScenario(dcb, debond::terminalHooks()).code;
    }
    if (*studyCmd) return debond::studyCommand(study);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "debond: error: %s\n", e.what());
    return 1;
  }
  return 2;
}
