# SPDX-License-Identifier: MIT
# Packing benchmark: the microbond specimen and a 100 000-disc rectangle.
add_executable(debond_pack_bench pack_bench.cpp)
target_link_libraries(debond_pack_bench PRIVATE debond_specimen)
# Sphere packing benchmark: 100 000 spheres in a box, one core.
add_executable(debond_packing3_bench packing3_bench.cpp)
target_link_libraries(debond_packing3_bench PRIVATE debond_specimen)
