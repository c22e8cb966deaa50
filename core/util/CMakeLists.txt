# What every module uses and none owns: errors, CSV, YAML access, number text (number_format.h:
# the one fixed-decimals formatter), option tables.
find_package(nlohmann_json REQUIRED)
hominglab_add_library(hl_util
  SOURCES
    csv.cpp
    number_format.cpp
    option_json.cpp
    option_table.cpp
    yaml_util.cpp
  DEPS yaml-cpp nlohmann_json::nlohmann_json)
