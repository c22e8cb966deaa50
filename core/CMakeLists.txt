# One target per core module. No Qt, no VTK here (tests/house checks it).
add_subdirectory(geometry)
add_subdirectory(util)
add_subdirectory(jobs)
add_subdirectory(dataset)
add_subdirectory(sim)
add_subdirectory(nav)
add_subdirectory(holistic)
add_subdirectory(homing)
add_subdirectory(features)
add_subdirectory(pipeline)
add_subdirectory(playback)
add_subdirectory(eval)
add_subdirectory(experiments)

# The whole core as one target: HomingLab::core for projects that find_package(HomingLab)
# (cmake/Install.cmake), each module also as HomingLab::<module>.
add_library(hl_core INTERFACE)
target_link_libraries(hl_core INTERFACE hl_geometry hl_util hl_jobs hl_dataset hl_sim hl_nav hl_holistic hl_homing hl_features
                                        hl_pipeline hl_playback hl_eval hl_experiments)
add_library(HomingLab::core ALIAS hl_core)
