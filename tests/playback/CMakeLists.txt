# Environments (rendering, sensors, collisions, nearest grid image) and the playback runner.
hominglab_add_test(playback_test
  SOURCES environment_test.cpp match_tracker_test.cpp playback_test.cpp route_following_test.cpp run_summary_test.cpp
  DEPS hl_playback hl_eval hl_sim hl_dataset
  LABELS playback
  TIMEOUT 900)

# RHSV against HSV on level free ground, played back from 12 starts (24 rendered runs: "slow",
# so the sanitizer stage, which the experiments test already takes through RHSV, skips it).
hominglab_add_test(playback_rhsv_level_test
  SOURCES rhsv_level_test.cpp
  DEPS hl_playback hl_sim
  LABELS playback slow
  TIMEOUT 900)
