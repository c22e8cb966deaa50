# README figures: every number README.md reports from a command is regenerated and compared
# with a tolerance (readme_figures.py; `readme_figures.py --list` prints the table).
#   readme_figures       fast tier (about a minute): homing_test's measured figures, the home,
#                        field and playback examples, rgbd-office-5, import_test, KLT, defaults
#   readme_figures_slow  the slow figures CI checks (labels readme, slow; HOMINGLAB_README_SLOW)
#   readme_figures_full  the whole slow tier (label full, not in ./dev.sh test): the
#                        match-quality sweeps and the experiments' tables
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
# Which slow figures CI checks (readme_figures_slow): ids or id prefixes, comma-separated (see
# --list). The default takes about 2 minutes on 2 cores (omni-structure 40 s, the bon-fields
# gradient methods 88 s, measured at load 3); the whole slow tier (readme_figures_full, label
# full, about 15 minutes: rhsv-tilt 191 s, its upright run 152 s, rhsv-clutter 69 + 72 s,
# bon-fields PredSearchEDA 167 s, the feature-quality sweeps 99 s) runs with ctest -L full.
set(HOMINGLAB_README_SLOW "experiments.omni-structure,experiments.bon-fields.gradient"
    CACHE STRING "figures of readme_figures_slow, the slow README figures CI checks")

set(readme_args
  --cli $<TARGET_FILE:hominglab-cli> --source ${HOMINGLAB_SOURCE_ROOT} --build ${CMAKE_BINARY_DIR}
  --bin homing_test=$<TARGET_FILE:homing_test>
  --bin import_test=$<TARGET_FILE:import_test>
  --bin features_klt_test=$<TARGET_FILE:features_klt_test>
  --threads 2)

add_test(NAME readme_figures
  COMMAND ${HOMINGLAB_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/readme_figures.py ${readme_args} --tier fast)
set_tests_properties(readme_figures PROPERTIES TIMEOUT 900 LABELS readme SKIP_RETURN_CODE 77
  ENVIRONMENT "HOMINGLAB_SOURCE_ROOT=${HOMINGLAB_SOURCE_ROOT}")

add_test(NAME readme_figures_slow
  COMMAND ${HOMINGLAB_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/readme_figures.py ${readme_args} --only ${HOMINGLAB_README_SLOW})
set_tests_properties(readme_figures_slow PROPERTIES TIMEOUT 1800 LABELS "readme;slow" RUN_SERIAL TRUE SKIP_RETURN_CODE 77
  ENVIRONMENT "HOMINGLAB_SOURCE_ROOT=${HOMINGLAB_SOURCE_ROOT}")

add_test(NAME readme_figures_full
  COMMAND ${HOMINGLAB_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/readme_figures.py ${readme_args} --tier slow)
set_tests_properties(readme_figures_full PROPERTIES TIMEOUT 5400 LABELS "readme;slow;full" RUN_SERIAL TRUE SKIP_RETURN_CODE 77
  ENVIRONMENT "HOMINGLAB_SOURCE_ROOT=${HOMINGLAB_SOURCE_ROOT}")
