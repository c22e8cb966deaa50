hominglab_add_test(nav_test SOURCES sonar_histogram_test.cpp DEPS hl_nav LABELS nav)
