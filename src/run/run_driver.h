// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// The run driver: a scenario run into a fresh run folder, and the resume of
// a stopped one, as `debond run` / `debond resume` and the Python module do
// them. A run parses and validates first (nothing is written before the
// scenario and the world are known to be good), makes the folder, then
// steps, records the history, takes the pictures at the stages it detects,
// writes checkpoints atomically, and finishes with summary.json, the final
// state and the plot. A resumed run writes the same files an uninterrupted
// one does.
#pragma once

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

namespace debond {

struct World;
struct World3;
struct ScenarioDef;

/// Where the run stands, after each step.
struct RunProgress {
  double fraction = 0;        ///< of the stop condition
  std::int64_t steps = 0;     ///< steps of this run so far
  double force = 0;           ///< the loading force's x component (unit: N)
  double displacement = 0;    ///< the loading displacement (unit: m)
  bool last = false;          ///< the run's final report
  const char* quantity = "";  ///< what the force is, e.g. "cutting force [N]"
};

/// How a run talks to its caller. The defaults print the run's report to
/// stdout and its problems to stderr, with no progress bar.
struct RunHooks {
  std::FILE* out = stdout;  ///< the report lines; nullptr: quiet
  std::FILE* err = stderr;  ///< problems and warnings; nullptr: quiet (see RunOutcome)
  /// Called after every step (and once at the end, with last = true).
  std::function<void(const RunProgress&)> progress;
  /// Called every `callbackEvery` steps with the world and the run's step
  /// count; returning false ends the run there (summary status "stopped").
  std::int64_t callbackEvery = 0;
  std::function<bool(World&, std::int64_t)> callback;
  /// The same for a sphere world (world.dimension = 3).
  std::function<bool(World3&, std::int64_t)> callback3;
  bool profile = false;  ///< report the time per step stage at the end
};

/// The CLI's hooks: a progress bar (or log lines on a pipe) on stderr.
RunHooks terminalHooks(bool profile = false);

struct RunRequest {
  std::string scenario;                ///< scenario file
  std::vector<std::string> overrides;  ///< "key.path=value", as --set
  std::string outDir;                  ///< empty: runs/<name>, with a free suffix
  bool force = false;                  ///< an existing outDir: take the next free suffix
  std::string sourceDir;               ///< where scripts/ lives (the plot); empty: the built-in
};

struct RunOutcome {
  int code = 0;                       ///< 0 done, 1 the run failed, 2 bad input
  std::filesystem::path dir;          ///< the run folder (empty if none was made)
  std::vector<std::string> messages;  ///< the problems, as printed to `err`

  RunOutcome& fail(int exitCode) {
    code = exitCode;
    return *this;
  }
};

/// A run: the scenario parsed (request.scenario, request.overrides), then
/// runScenarioDef. The world is discs (World) or spheres (World3) by the
/// scenario's world.dimension.
RunOutcome runScenario(const RunRequest& request, const RunHooks& hooks = {});
/// A run of a scenario already parsed (or made in code); request.scenario
/// only names the scenario file in the report and summary.json.
RunOutcome runScenarioDef(const ScenarioDef& def, const RunRequest& request,
                          const RunHooks& hooks = {});
/// Resume: the run folder's scenario.toml parsed, then resumeRunDef.
RunOutcome resumeRun(const std::filesystem::path& dir, const std::string& sourceDir = {},
                     const RunHooks& hooks = {});
/// Resume with the scenario given; the checkpoint's own signature says
/// whether it is a disc or a sphere world.
RunOutcome resumeRunDef(const std::filesystem::path& dir, const ScenarioDef& def,
                        const std::string& sourceDir = {}, const RunHooks& hooks = {});

/// Whether the file starts with the sphere world's signature (a 3D world file).
bool isSphereWorldFile(const std::filesystem::path& path);

/// Why a run could not write to `base`, or an empty string: a name with a
/// NUL byte, an existing folder (unless `suffix`: the next free name is then
/// taken), or a file standing where a folder must be.
std::string outputFolderProblem(const std::filesystem::path& base, bool suffix);

/// Makes the fresh run folder `base` (and its parents), or with `suffix` the
/// next free name beside it. Returns the folder, or an empty path and the
/// reason in `problem` (with the --force hint where a name was taken since
/// outputFolderProblem and `forceGiven` is false).
std::filesystem::path makeFreshRunFolder(const std::filesystem::path& base, bool suffix,
                                         bool forceGiven, std::string& problem);

/// Where the plot scripts' scripts/ folder is: `sourceDir` when given, else
/// the source tree of the build, else the installed copy (P/share/debond).
std::string scriptsRoot(const std::string& sourceDir);

}  // namespace debond
