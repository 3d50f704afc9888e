# SPDX-License-Identifier: MIT
# `debond_dcb`: the DCB study in one command (app/dcb_main.cpp).
add_executable(debond_dcb app/dcb_main.cpp)
target_link_libraries(debond_dcb PRIVATE debond_dcb_core debond_io debond_scenario CLI11::CLI11)
target_compile_definitions(debond_dcb PRIVATE DEBOND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
