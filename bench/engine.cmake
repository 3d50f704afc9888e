add_executable(debond_bench bench_main.cpp)
target_link_libraries(debond_bench PRIVATE debond_scenes CLI11::CLI11)
