# SPDX-License-Identifier: MIT
# Specimen generation: regions, packing, lattices, groups and fabric.
set(DEBOND_TEST_LIBS debond_specimen)
debond_add_test_exe(debond_tests_specimen
  specimen/test_region.cpp
  specimen/test_packing.cpp
  specimen/test_lattice.cpp
  specimen/test_groups.cpp
  specimen/test_specimen_csv.cpp
)
# 3D regions, sphere packing and sphere lattices.
debond_add_test_exe(debond_tests_specimen3 specimen/test_packing3.cpp)
