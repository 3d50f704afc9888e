# SPDX-License-Identifier: MIT
# The DCB test (docs/virtual-tests.md section 4): measurements on a DCB world, the
# arms' tension test, the run loop and the comparison with beam theory, and
# the run of one DCB scenario into a run folder (dcb_driver, on the run driver's
# conventions: debond dcb).
add_library(debond_dcb_core STATIC
  src/dcb/dcb_probe.cpp
  src/dcb/arm_tension.cpp
  src/dcb/dcb_run.cpp
  src/dcb/dcb_driver.cpp
)
target_link_libraries(debond_dcb_core PUBLIC debond_setup debond_scenario debond_run
  PRIVATE fmt::fmt)
