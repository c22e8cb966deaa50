# One target per core module. No Qt, no VTK here (tests/house checks it).
add_subdirectory(geometry)
add_subdirectory(jobs)
add_subdirectory(dataset)
add_subdirectory(sim)
add_subdirectory(nav)
add_subdirectory(homing)
add_subdirectory(features)
add_subdirectory(eval)
