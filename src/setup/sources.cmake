# SPDX-License-Identifier: MIT
# ScenarioDef -> World: specimen, groups, bonds, boundaries, walls, blade.
add_library(debond_setup STATIC
  src/setup/build_world.cpp
  src/setup/blade.cpp
)
target_link_libraries(debond_setup PUBLIC debond_core debond_specimen)
