# What every module uses and none owns: errors, atomic file writes, CSV, YAML access, number text (number_format.h:
# the one fixed-decimals formatter), option tables, the random generators, statistics, the
# SVG writer and the work journal.
find_package(nlohmann_json REQUIRED)
hominglab_add_library(hl_util
  SOURCES
    atomic_file.cpp
    output_path.cpp
    csv.cpp
    journal.cpp
    number_format.cpp
    option_json.cpp
    option_table.cpp
    random.cpp
    statistics.cpp
    svg.cpp
    text_lists.cpp
    yaml_util.cpp
  DEPS hl_geometry yaml-cpp nlohmann_json::nlohmann_json)
# No fused multiply-add contraction: the random numbers stay bit-identical on platforms whose
# compilers would otherwise fuse.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(hl_util PRIVATE -ffp-contract=off)
endif()
