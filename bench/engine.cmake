add_executable(debond_bench bench_main.cpp)
target_link_libraries(debond_bench PRIVATE debond_scenes CLI11::CLI11)
add_executable(debond_bond_stage_bench bond_stage_bench.cpp)
target_link_libraries(debond_bond_stage_bench PRIVATE debond_scenes CLI11::CLI11)
# The yardstick B1 is compared with: a bare parallel-bond and leapfrog loop.
add_executable(debond_naive_bond_kernel naive_bond_kernel.cpp)
target_compile_options(debond_naive_bond_kernel PRIVATE -O3 -march=native -ffast-math)
# The sphere engine: B1-3D and B2-3D, and the B2-3D specimen for LAMMPS.
add_executable(debond_bench3d engine3_bench.cpp)
target_link_libraries(debond_bench3d PRIVATE debond_core CLI11::CLI11)
# B1 on a random packing with bonds breaking a few at a time, against the same
# packing with unbreakable bonds.
add_executable(debond_break_bench break_bench.cpp)
target_link_libraries(debond_break_bench PRIVATE debond_specimen debond_core CLI11::CLI11)
