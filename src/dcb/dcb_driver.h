// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// One DCB run (docs/virtual-tests.md section 4) into a fresh run folder, as
// `debond dcb` does it, with the run driver's conventions (run/run_driver.h):
// the scenario, the output folder, the specimen and the arm's tension test
// are checked first (nothing is written before they are known to be good),
// then the folder is made and the DCB runs. The arm's modulus is measured
// by a tension test of one arm (dcb/arm_tension.h), the DCB run
// (dcb/dcb_run.h) is compared with beam theory (dcb/beam_theory.h), and the
// folder gets scenario.toml, history.csv, interface.csv, beam_theory.csv,
// summary.json and the plots of scripts/plot_dcb.py. There is no checkpoint:
// a DCB run stopped part way is run again from the start.
#pragma once

#include <string>
#include <vector>

#include "dcb/arm_tension.h"
#include "dcb/dcb_run.h"
#include "run/run_driver.h"

namespace debond {

struct DcbRequest {
  std::string scenario;                ///< scenario file (type = "dcb")
  std::vector<std::string> overrides;  ///< "key.path=value", as --set
  std::string outDir;                  ///< empty: runs/<name>, with a free suffix
  bool force = false;                  ///< an existing outDir: take the next free suffix
  std::string sourceDir;               ///< where scripts/ lives (the plots); empty: the built-in
  Real opening = 0;                    ///< target opening (unit: m); 0 = 2 x [stop] displacement
  std::vector<Real> profiles;          ///< (unit: m); empty = 1/6, 2/6, ..., 1 of the opening
  Real quasiStaticFrom = 0.5e-3;       ///< kinetic / strain is checked from here (unit: m)
  Real rampTime = 0.5e-3;              ///< smooth start (unit: s); 0 = none
  bool plot = true;                    ///< draw the run's plots (scripts/plot_dcb.py)
};

/// The run's outcome; `arm` and `comparison` are filled once the run got that far.
struct DcbOutcome : RunOutcome {
  ArmTensionResult arm;
  DcbComparison comparison;
};

/// Exit codes as runScenario's: 0 done, 1 the run (or the arm's tension
/// test) failed, 2 bad input. The hooks' progress gets the DCB's samples
/// (fraction of the target opening, force, opening); its callback is not used.
DcbOutcome runDcbScenario(const DcbRequest& request, const RunHooks& hooks = {});

}  // namespace debond
