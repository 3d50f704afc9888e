# SPDX-License-Identifier: MIT
# The CLI.
add_executable(debond app/main.cpp app/run_command.cpp app/check_info.cpp app/calibrate_command.cpp
  app/export_command.cpp app/study_command.cpp)
target_link_libraries(debond PRIVATE debond_run debond_dcb_core debond_calibrate CLI11::CLI11)
target_compile_definitions(debond PRIVATE DEBOND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
