# Synthetic worlds, ray-cast views and sensor models (docs/evaluation.md "Synthetic worlds").
hominglab_add_library(hl_sim
  SOURCES texture.cpp world.cpp worlds.cpp raycast.cpp projection.cpp render.cpp sensors.cpp views.cpp illumination.cpp
    simulate_dataset.cpp simulation_options.cpp
  DEPS hl_dataset hl_geometry hl_jobs opencv_core opencv_imgproc)
# No fused multiply-add contraction: the textures stay bit-identical
# on platforms whose compilers would otherwise fuse.
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  target_compile_options(hl_sim PRIVATE -ffp-contract=off)
endif()
