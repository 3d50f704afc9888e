# SPDX-License-Identifier: MIT
# The virtual tension test against the hexagonal-lattice closed forms, the
# reduction of stress-strain records, and the calibration search on small
# specimens (each test a few seconds; the whole executable well under a
# minute in Release).
set(DEBOND_TEST_LIBS debond_calibrate)
debond_add_test_exe(debond_tests_calibrate
  calibrate/test_tension.cpp
  calibrate/test_calibration.cpp
  calibrate/test_tension3.cpp
  calibrate/test_calibration3.cpp
)
target_compile_definitions(debond_tests_calibrate PRIVATE DEBOND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
