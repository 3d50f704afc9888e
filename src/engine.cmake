# SPDX-License-Identifier: MIT
# The engine: core math, particles, contact detection, laws, bonds, walls,
# energy and the world step.
add_library(debond_core STATIC
  src/particles/integrate.cpp
  src/collide/cell_grid.cpp
  src/collide/contact_stage.cpp
  src/walls/wall_stage.cpp
  src/walls/wall_geometry3.cpp
  src/world/world.cpp
  src/world/world3.cpp
  src/world/invariants.cpp
  src/world/spatial_order.cpp
  src/world/install.cpp
  src/world/world_file.cpp
  src/world/thermal.cpp
)
target_link_libraries(debond_core PUBLIC debond_options OpenMP::OpenMP_CXX fmt::fmt)

# Scene builders shared by tests and benchmarks.
add_library(debond_scenes STATIC scenes/scenes.cpp)
target_link_libraries(debond_scenes PUBLIC debond_core)
