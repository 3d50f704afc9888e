# SPDX-License-Identifier: MIT
# One test executable per layer, so that a layer's tests build on their own.
# Each folder lists its sources in tests.cmake; a missing one is a configure
# error, never a suite that silently vanishes.
function(debond_add_test_exe name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE ${DEBOND_TEST_LIBS} GTest::gtest_main debond_options)
  # ctest runs tests side by side on few cores: one OpenMP thread each (the
  # determinism tests ask for their thread counts themselves), so that no
  # thread spins at a barrier waiting for a core another test holds.
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES TIMEOUT 300 ENVIRONMENT "OMP_NUM_THREADS=1")
endfunction()

include(unit/tests.cmake)
include(physics/tests.cmake)
include(specimen/tests.cmake)
include(io/tests.cmake)
include(scenario/tests.cmake)
include(microbond/tests.cmake)
include(runs/tests.cmake)
include(calibrate/tests.cmake)
include(dcb/tests.cmake)
include(report/tests.cmake)
include(setup/tests.cmake)
include(layers/tests.cmake)
include(exchange/tests.cmake)
include(consumer/tests.cmake)
include(repo/tests.cmake)
