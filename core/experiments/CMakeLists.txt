# The papers' experiments behind one registry (experiments.h), one folder per family:
# bearing_only/ (the bearing-only paper's vector fields and sweeps), playback/ (Fang & Lyons'
# playback tables), omni_structure/ (Goedemé et al.'s structure-based homing) and holistic/ (the
# whole-image methods against the correspondence ones over view width and light).
hominglab_add_library(hl_experiments
  SOURCES
    experiments.cpp
    experiment_units.cpp
    bearing_only/bearing_only_fields.cpp
    bearing_only/bearing_only_fields_experiment.cpp
    bearing_only/bearing_only_fields_report.cpp
    bearing_only/bearing_only_fields_units.cpp
    bearing_only/bearing_only_simulation.cpp
    bearing_only/bearing_only_sweeps.cpp
    holistic/holistic_sweep.cpp
    holistic/holistic_sweep_experiment.cpp
    omni_structure/omni_structure_experiment.cpp
    playback/playback_report.cpp
    playback/playback_trials.cpp
    playback/rhsv_experiments.cpp
    playback/rhsv_option_tables.cpp
  DEPS hl_eval hl_playback hl_pipeline hl_features hl_homing hl_sim hl_dataset hl_geometry hl_jobs hl_util Eigen3::Eigen)
