# SPDX-License-Identifier: MIT
# Tests of the output layer. Suites are named Io*, so `ctest -R Io` runs them.
# The VTU test reads its files back with python3-vtk9 through check_vtu.py
# (skipped when /usr/bin/python3 cannot import vtk).
set(DEBOND_TEST_LIBS debond_io)
debond_add_test_exe(debond_tests_io
  io/test_atomic_file.cpp
  io/test_csv_writer.cpp
  io/test_json_summary.cpp
  io/test_picture.cpp
  io/test_vtu_writer.cpp
)
target_compile_definitions(debond_tests_io PRIVATE
  DEBOND_IO_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/io")

# The history plotting script, run as the user runs it.
add_test(NAME IoPlotHistory.DrawsOverlaidCurves
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/io/test_plot_history.py
          ${PROJECT_SOURCE_DIR}/scripts/plot_history.py)
set_tests_properties(IoPlotHistory.DrawsOverlaidCurves PROPERTIES SKIP_RETURN_CODE 77 TIMEOUT 120)
