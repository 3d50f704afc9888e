# SPDX-License-Identifier: MIT
# Output adapters: world -> history rows, pictures, VTU.
add_library(debond_report STATIC src/report/world_report.cpp src/report/world_report3.cpp
  src/report/picture3.cpp src/report/interface3.cpp)
target_link_libraries(debond_report PUBLIC debond_setup debond_io)
