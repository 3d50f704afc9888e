# SPDX-License-Identifier: MIT
# ScenarioDef -> World: specimen, groups, bonds, boundaries, walls, blade;
# World -> particle and bond lists.
add_library(debond_setup STATIC
  src/setup/build_world.cpp
  src/setup/build_world3.cpp
  src/setup/blade.cpp
  src/setup/microbond3.cpp
  src/setup/bond_columns.cpp
  src/setup/specimen_export.cpp
)
target_link_libraries(debond_setup PUBLIC debond_core debond_specimen)
