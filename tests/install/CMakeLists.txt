add_test(NAME install_from_outside_the_tree
  COMMAND /usr/bin/python3 ${HOMINGLAB_SOURCE_ROOT}/tests/install/check_install.py ${CMAKE_BINARY_DIR}
          ${HOMINGLAB_SOURCE_ROOT})
set_tests_properties(install_from_outside_the_tree PROPERTIES TIMEOUT 600 LABELS install)
add_test(NAME package_debian
  COMMAND /usr/bin/python3 ${HOMINGLAB_SOURCE_ROOT}/tests/install/check_package.py ${CMAKE_BINARY_DIR})
set_tests_properties(package_debian PROPERTIES TIMEOUT 600 LABELS install)
