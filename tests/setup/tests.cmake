set(DEBOND_TEST_LIBS debond_run)
debond_add_test_exe(debond_tests_setup3 setup/test_build_world3.cpp setup/test_run3d.cpp)
target_compile_definitions(debond_tests_setup3 PRIVATE
  DEBOND_RUNS_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}/runs")
