# SPDX-License-Identifier: MIT
# Specimen generation: regions, random dense packing (advancing front),
# regular lattices, groups and fabric; particle and bond lists as CSV; 3D
# regions, sphere packing and lattices.
add_library(debond_specimen STATIC
  src/specimen/region.cpp
  src/specimen/advancing_front.cpp
  src/specimen/densify.cpp
  src/specimen/packing.cpp
  src/specimen/lattice.cpp
  src/specimen/groups.cpp
  src/specimen/specimen_csv.cpp
  src/specimen/specimen_lammps.cpp
  src/specimen/region3.cpp
  src/specimen/packing3.cpp
  src/specimen/lattice3.cpp
)
target_link_libraries(debond_specimen PUBLIC debond_options fmt::fmt)
