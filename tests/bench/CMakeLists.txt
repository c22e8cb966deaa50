# Google Benchmark programs (not ctest tests). Run: ./hominglab_bench_sim
add_executable(hominglab_bench_sim sim_bench.cpp)
target_link_libraries(hominglab_bench_sim PRIVATE hl_sim benchmark::benchmark)
hominglab_warnings(hominglab_bench_sim)

# Homing methods: time per call at 25, 100 and 1000 correspondences; PredSearchEDA/gradient ratio.
add_executable(hominglab_bench_homing homing_bench.cpp)
target_link_libraries(hominglab_bench_homing PRIVATE hl_homing benchmark::benchmark)
hominglab_warnings(hominglab_bench_homing)

# Features: extraction vs plain cv::SIFT, matching at 500/2000 features, cache hit.
add_executable(hominglab_bench_features features_bench.cpp)
target_link_libraries(hominglab_bench_features PRIVATE hl_features hl_sim benchmark::benchmark)
hominglab_warnings(hominglab_bench_features)

# Whole-image methods: MinWarping per pair at 288 x 48 and 720 x 150, the RIDF, one image difference.
add_executable(hominglab_bench_holistic holistic_bench.cpp)
target_link_libraries(hominglab_bench_holistic PRIVATE hl_holistic hl_sim benchmark::benchmark)
hominglab_warnings(hominglab_bench_holistic)
