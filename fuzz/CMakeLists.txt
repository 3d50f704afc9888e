# SPDX-License-Identifier: MIT
# The fuzz targets of the scenario parser and of the specimen readers (configured with -DDEBOND_FUZZ=ON and
# clang; fuzz/run.sh does both). Everything it links is built with the
# address and undefined-behaviour sanitizers and libFuzzer's coverage.
add_executable(fuzz_scenario fuzz_scenario.cpp)
target_link_libraries(fuzz_scenario PRIVATE debond_scenario debond_options)
target_compile_options(fuzz_scenario PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_scenario PRIVATE -fsanitize=fuzzer)

# The readers of particle and bond lists and LAMMPS data files, alone.
add_library(debond_specimen_files STATIC ${PROJECT_SOURCE_DIR}/src/specimen/specimen_csv.cpp
  ${PROJECT_SOURCE_DIR}/src/specimen/specimen_lammps.cpp)
target_link_libraries(debond_specimen_files PUBLIC debond_options fmt::fmt)
add_executable(fuzz_specimen fuzz_specimen.cpp)
target_link_libraries(fuzz_specimen PRIVATE debond_specimen_files)
target_compile_options(fuzz_specimen PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_specimen PRIVATE -fsanitize=fuzzer)
