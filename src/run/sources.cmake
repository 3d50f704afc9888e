# SPDX-License-Identifier: MIT
# The run driver: a scenario run into a run folder, resume, run state.
add_library(debond_run STATIC
  src/run/run_driver.cpp
  src/run/run_state.cpp
)
target_link_libraries(debond_run PUBLIC debond_report debond_scenario)
# The plot script of a run: in the source tree, else where it is installed.
include(GNUInstallDirs)
target_compile_definitions(debond_run PRIVATE DEBOND_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DEBOND_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/debond")
