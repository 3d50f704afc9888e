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

# The commit a build comes from, for summary.json (read when configuring;
# only this one file depends on it).
execute_process(COMMAND git describe --always --dirty WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE DEBOND_GIT_HASH OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
if(NOT DEBOND_GIT_HASH)
  set(DEBOND_GIT_HASH "unknown")
endif()
set_source_files_properties(src/io/json_summary.cpp PROPERTIES
                            COMPILE_DEFINITIONS "DEBOND_GIT_HASH=\"${DEBOND_GIT_HASH}\"")
