# Google Benchmark programs (not ctest tests). Run: ./hominglab_bench_sim
add_executable(hominglab_bench_sim sim_bench.cpp)
target_link_libraries(hominglab_bench_sim PRIVATE hl_sim benchmark::benchmark)
hominglab_warnings(hominglab_bench_sim)
