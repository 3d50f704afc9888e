# Bond-law tests (single bonds driven through prescribed displacements).
set(DEBOND_TEST_LIBS debond_core)
debond_add_test_exe(debond_tests_laws physics/test_bond_laws.cpp)

# Bonded assemblies through the engine (beams, bars, breakage, energy).
set(DEBOND_TEST_LIBS debond_scenes)
debond_add_test_exe(debond_tests_assemblies physics/test_bonded_assemblies.cpp)
