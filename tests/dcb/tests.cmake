# SPDX-License-Identifier: MIT
# The DCB test (docs/virtual-tests.md section 4) at coarse resolution, against beam
# theory; suites are named Dcb*, so `ctest -R Dcb` runs them.
set(DEBOND_TEST_LIBS debond_dcb_core debond_scenario)
debond_add_test_exe(debond_tests_dcb dcb/test_dcb.cpp)
target_compile_definitions(debond_tests_dcb PRIVATE
  DEBOND_PAPER_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios/paper")
