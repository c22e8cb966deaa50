# core/util: CSV, number text, SVG, statistics, the random generators, journals, output paths;
# core/jobs: the parallel loop and its thread budget.
hominglab_add_test(util_test
  SOURCES csv_test.cpp format_test.cpp statistics_test.cpp random_test.cpp journal_test.cpp output_path_test.cpp
          parallel_test.cpp
  DEPS hl_util hl_jobs opencv_core
  LABELS util)
