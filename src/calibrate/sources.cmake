# SPDX-License-Identifier: MIT
# Virtual tension tests and the automatic calibration of micro-parameters
# (docs/models.md section 6): the test as a library, the targets file, the search
# and the material file it writes.
add_library(debond_calibrate STATIC
  src/calibrate/tension.cpp
  src/calibrate/tension3.cpp
  src/calibrate/targets.cpp
  src/calibrate/search.cpp
  src/calibrate/material_file.cpp
)
target_link_libraries(debond_calibrate PUBLIC debond_setup debond_scenario
  PRIVATE tomlplusplus::tomlplusplus fmt::fmt)
