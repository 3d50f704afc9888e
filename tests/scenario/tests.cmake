# SPDX-License-Identifier: MIT
# Tests of the scenario parser. Suites are named Scenario*, so `ctest -R Scenario`
# runs them. The scenario files they read live in tests/scenario/good and bad.
# The bad files that parse but cannot be built need set-up too.
set(DEBOND_TEST_LIBS debond_scenario debond_setup)
debond_add_test_exe(debond_tests_scenario
  scenario/test_bad_scenarios.cpp
  scenario/test_bond_law_keys.cpp
  scenario/test_bond_model_names.cpp
  scenario/test_file_specimen.cpp
  scenario/test_hostile.cpp
  scenario/test_parse.cpp
  scenario/test_scenario3d.cpp
  scenario/test_units.cpp
)
target_compile_definitions(debond_tests_scenario PRIVATE
  DEBOND_SCENARIO_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}/scenario")
