# SPDX-License-Identifier: MIT
# Specimens in and out as plain particle and bond lists: the round trip
# export -> kind = "csv" and the set-up's refusals of a list.
set(DEBOND_TEST_LIBS debond_scenario debond_setup)
debond_add_test_exe(debond_tests_exchange
  exchange/test_round_trip.cpp
  exchange/test_bond_columns.cpp
  exchange/test_lammps.cpp
  exchange/test_reorder.cpp
)
