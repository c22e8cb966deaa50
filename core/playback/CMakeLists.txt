# Playback runs: environments (synthetic worlds, grid databases) and the runner
# that drives every method family step by step. Above hl_homing (which needs hl_nav's sonar
# histogram), so it cannot live in core/nav; its outputs and plots are in core/eval.
hominglab_add_library(hl_playback
  SOURCES
    collision.cpp
    environment_grid.cpp
    environment_world.cpp
    home_matcher.cpp
    match_tracker.cpp
    playback.cpp
    playback_option_table.cpp
    robot.cpp
    route_following.cpp
    run_summary.cpp
  DEPS hl_pipeline hl_features hl_homing hl_sim hl_dataset hl_geometry hl_jobs hl_nav)
