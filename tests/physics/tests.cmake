# Bond-law tests (single bonds driven through prescribed displacements).
set(DEBOND_TEST_LIBS debond_core)
debond_add_test_exe(debond_tests_laws physics/test_bond_laws.cpp)

# Bonded assemblies through the engine (beams, bars, breakage, energy).
set(DEBOND_TEST_LIBS debond_scenes)
debond_add_test_exe(debond_tests_assemblies physics/test_bonded_assemblies.cpp)

# The mass of packed assemblies: bulk density and the bar wave speed
# sqrt(E / rho_bulk) (needs the scenario builder and the tension test).
set(DEBOND_TEST_LIBS debond_calibrate)
debond_add_test_exe(debond_tests_wave physics/test_wave_speed.cpp)

# The 3D laws: the contact frame's carry through a full turn, the 3D bonds and
# the 3D linear contact against closed forms.
set(DEBOND_TEST_LIBS debond_core)
debond_add_test_exe(debond_tests_laws3d physics/test_laws_3d.cpp)

# The sphere engine (World3) against closed forms and conservation laws.
set(DEBOND_TEST_LIBS debond_core)
debond_add_test_exe(debond_tests_engine3 physics/test_engine_3d.cpp)

# Bonded sphere assemblies through World3: a parallel-bonded chain (bending,
# torsion, tension), a preloaded pair turned a full turn, a simple cubic
# lattice of contact bonds, a softening bond broken in tension and in shear.
set(DEBOND_TEST_LIBS debond_core)
debond_add_test_exe(debond_tests_bonded3 physics/test_bonded_3d.cpp)

# A warmed-up World3 step allocates nothing (its own executable: it counts
# operator new).
set(DEBOND_TEST_LIBS debond_core)
debond_add_test_exe(debond_tests_allocation3 physics/test_no_allocation_3d.cpp)

# The thermal stage of World3 (a bonded pair held and free, the radial
# pressure measure, the fibre-in-matrix Lame check).
set(DEBOND_TEST_LIBS debond_core)
debond_add_test_exe(debond_tests_thermal3 physics/test_thermal_3d.cpp)
