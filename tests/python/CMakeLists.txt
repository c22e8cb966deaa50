# The Python module's tests (pytest), against the built module and CLI.
add_test(NAME python_module
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python_module PROPERTIES TIMEOUT 600 LABELS python
  ENVIRONMENT "PYTHONPATH=$<TARGET_FILE_DIR:hominglab_python>;HOMINGLAB_CLI=$<TARGET_FILE:hominglab-cli>;HOMINGLAB_SOURCE_ROOT=${HOMINGLAB_SOURCE_ROOT}")
