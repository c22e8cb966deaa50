# Correspondences: each concept its own test program so they build independently.
hominglab_add_test(features_extract_test
  SOURCES extract_test.cpp extract_descriptors_test.cpp extract_fixtures.cpp sim_views.cpp
  DEPS hl_features hl_sim LABELS features)
# gtest lists (and runs) suites in the order their files register them, so a split program
# names its files in the order its suites had in one file.
hominglab_add_test(features_match_test
  SOURCES match_test.cpp epipolar_test.cpp match_edge_test.cpp nearest_whole_test.cpp match_fixtures.cpp sim_views.cpp
  DEPS hl_pipeline hl_features hl_sim LABELS features)
hominglab_add_test(features_cache_test
  SOURCES cache_blob_test.cpp cache_test.cpp cache_fixtures.cpp sim_views.cpp
  DEPS hl_features hl_sim LABELS features)
hominglab_add_test(features_klt_test SOURCES klt_test.cpp sim_views.cpp DEPS hl_features hl_sim LABELS features)
hominglab_add_test(features_pipeline_test SOURCES pipeline_test.cpp sim_views.cpp DEPS hl_pipeline hl_sim LABELS features)
# The cache tests inspect the file with SQLite's C API, independently of the class under test.
find_package(SQLite3 REQUIRED)
target_link_libraries(features_cache_test PRIVATE SQLite::SQLite3)
