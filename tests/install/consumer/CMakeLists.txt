# A project outside HomingLab that uses its installed CMake package, as a user's would:
#   cmake -S tests/install/consumer -B b -DCMAKE_PREFIX_PATH=PREFIX && cmake --build b
cmake_minimum_required(VERSION 3.25)
project(HomingLabConsumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(HomingLab 0.1 REQUIRED)

add_executable(consumer consumer.cpp)
target_link_libraries(consumer PRIVATE HomingLab::core)

# Every installed header compiles on its own include paths: one file that includes them all.
get_target_property(dirs HomingLab::geometry INTERFACE_INCLUDE_DIRECTORIES)
list(GET dirs 0 include_dir)
file(GLOB_RECURSE headers RELATIVE ${include_dir} ${include_dir}/*.h)
list(LENGTH headers header_count)
set(text "")
foreach(h ${headers})
  string(APPEND text "#include \"${h}\"\n")
endforeach()
string(APPEND text "int main() { return 0; }\n")
file(WRITE ${CMAKE_BINARY_DIR}/all_headers.cpp "${text}")
add_executable(all_headers ${CMAKE_BINARY_DIR}/all_headers.cpp)
target_link_libraries(all_headers PRIVATE HomingLab::core)
message(STATUS "HomingLab ${HomingLab_VERSION}: ${header_count} headers in ${include_dir}")
