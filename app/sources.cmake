# SPDX-License-Identifier: MIT
# Output adapters (world -> history, pictures, VTU) and the CLI.
add_library(debond_report STATIC src/report/world_report.cpp)
target_link_libraries(debond_report PUBLIC debond_setup debond_io)

add_executable(debond app/main.cpp app/run_command.cpp app/check_info.cpp app/calibrate_command.cpp
  app/export_command.cpp app/study_command.cpp)
target_link_libraries(debond PRIVATE debond_report debond_scenario debond_calibrate CLI11::CLI11)
target_compile_definitions(debond PRIVATE DEBOND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
