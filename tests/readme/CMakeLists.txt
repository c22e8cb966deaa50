# README figures: every number README.md reports from a command is regenerated and compared
# with a tolerance (readme_figures.py; `readme_figures.py --list` prints the table).
#   readme_figures       fast tier (about a minute): homing_test's measured figures, the home,
#                        field and playback examples, rgbd-office-5, import_test, KLT, defaults
#   readme_figures_slow  slow tier (label slow): the match-quality sweeps and the experiments'
#                        tables (rhsv-tilt, rhsv-clutter, omni-structure, bon-fields at test size)
# Both also fail when a README anchor is missing or ambiguous (a reworded README).
# Not in the sanitizer build: the commands are the code its own test programs already cover,
# and under ASan they take several times as long.
if(HOMINGLAB_SANITIZE)
  return()
endif()
find_program(HOMINGLAB_PYTHON3 NAMES python3 HINTS /usr/bin)
if(NOT HOMINGLAB_PYTHON3 OR NOT TARGET hominglab-cli)
  message(STATUS "readme_figures: no python3 or no hominglab-cli; the README check is not registered")
  return()
endif()
# Which figures readme_figures_slow checks: ids or id prefixes, comma-separated (see --list;
# e.g. experiments.rhsv-clutter,experiments.bon-fields.gradient); empty: the whole slow tier.
set(HOMINGLAB_README_SLOW "" CACHE STRING "figures of readme_figures_slow (empty: the whole slow tier)")
set(slow_selection --tier slow)
if(HOMINGLAB_README_SLOW)
  set(slow_selection --only ${HOMINGLAB_README_SLOW})
endif()

set(readme_args
  --cli $<TARGET_FILE:hominglab-cli> --source ${HOMINGLAB_SOURCE_ROOT} --build ${CMAKE_BINARY_DIR}
  --bin homing_test=$<TARGET_FILE:homing_test>
  --bin import_test=$<TARGET_FILE:import_test>
  --bin features_klt_test=$<TARGET_FILE:features_klt_test>
  --threads 2)

add_test(NAME readme_figures
  COMMAND ${HOMINGLAB_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/readme_figures.py ${readme_args} --tier fast)
set_tests_properties(readme_figures PROPERTIES TIMEOUT 900 LABELS readme
  ENVIRONMENT "HOMINGLAB_SOURCE_ROOT=${HOMINGLAB_SOURCE_ROOT}")

add_test(NAME readme_figures_slow
  COMMAND ${HOMINGLAB_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/readme_figures.py ${readme_args} ${slow_selection})
set_tests_properties(readme_figures_slow PROPERTIES TIMEOUT 5400 LABELS "readme;slow" RUN_SERIAL TRUE
  ENVIRONMENT "HOMINGLAB_SOURCE_ROOT=${HOMINGLAB_SOURCE_ROOT}")
