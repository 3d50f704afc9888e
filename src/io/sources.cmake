# SPDX-License-Identifier: MIT
# The output layer: CSV history, VTU/PVD, PNG/SVG pictures, summary.json and
# the atomic file helpers. It reads plain views and never links the engine.
add_library(debond_io STATIC
  src/io/atomic_file.cpp
  src/io/csv_writer.cpp
  src/io/json_summary.cpp
  src/io/picture.cpp
  src/io/vtu_writer.cpp
)
target_link_libraries(debond_io PUBLIC debond_options PkgConfig::CAIRO nlohmann_json::nlohmann_json fmt::fmt)
