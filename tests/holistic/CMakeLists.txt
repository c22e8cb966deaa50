# The whole-image methods on synthetic panoramas with a known answer (pure rotations, known
# displacements in a simulated room).
hominglab_add_test(holistic_test SOURCES holistic_test.cpp holistic_methods_test.cpp perfect_memory_test.cpp rotate_views_test.cpp did_test.cpp DEPS hl_holistic hl_homing hl_sim hl_pipeline
                   LABELS holistic)
