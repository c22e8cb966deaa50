hominglab_add_test(geometry_test SOURCES geometry_test.cpp DEPS hl_geometry)
