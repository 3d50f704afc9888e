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

# The commit a build comes from, for summary.json: a header regenerated at
# every build when the commit (or its dirty mark) changes; only
# json_summary.cpp includes it.
set(DEBOND_GIT_HEADER ${CMAKE_BINARY_DIR}/generated/debond_git_version.h)
add_custom_target(debond_git_version
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${DEBOND_GIT_HEADER}
          -P ${PROJECT_SOURCE_DIR}/cmake/git_version.cmake
  BYPRODUCTS ${DEBOND_GIT_HEADER}
  COMMENT "Reading the git commit")
add_dependencies(debond_io debond_git_version)
target_include_directories(debond_io PRIVATE ${CMAKE_BINARY_DIR}/generated)
