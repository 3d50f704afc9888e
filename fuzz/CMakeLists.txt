# SPDX-License-Identifier: MIT
# The scenario parser's fuzz target (configured with -DDEBOND_FUZZ=ON and
# clang; fuzz/run.sh does both). Everything it links is built with the
# address and undefined-behaviour sanitizers and libFuzzer's coverage.
add_executable(fuzz_scenario fuzz_scenario.cpp)
target_link_libraries(fuzz_scenario PRIVATE debond_scenario debond_options)
target_compile_options(fuzz_scenario PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_scenario PRIVATE -fsanitize=fuzzer)
