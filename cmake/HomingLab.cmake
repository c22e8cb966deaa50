# Helper functions: every library and test is added the same way, with explicit sources.

function(hominglab_warnings target)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wnon-virtual-dtor
                                             -Wold-style-cast -Wconversion -Wno-sign-conversion)
    if(HOMINGLAB_WERROR)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
  endif()
endfunction()

# Build speed (measured in README "CI stage times"): lld links about 4 times faster than the
# default linker and ccache reuses unchanged objects, each when installed; neither changes the
# code. HOMINGLAB_DEBUG_INFO=lines (-g1: line tables, enough for stack traces and sanitizer
# reports) compiles the heaviest files a third faster than full debug info; CI and the sanitizer
# build use it.
set(HOMINGLAB_DEBUG_INFO "full" CACHE STRING "full (-g) or lines (-g1)")
set_property(CACHE HOMINGLAB_DEBUG_INFO PROPERTY STRINGS full lines)
if(HOMINGLAB_DEBUG_INFO STREQUAL "lines")
  add_compile_options(-g1)  # after CMAKE_CXX_FLAGS_<CONFIG>'s -g, so it wins
elseif(NOT HOMINGLAB_DEBUG_INFO STREQUAL "full")
  message(FATAL_ERROR "HOMINGLAB_DEBUG_INFO must be full or lines, not '${HOMINGLAB_DEBUG_INFO}'")
endif()
if(NOT DEFINED HOMINGLAB_LINKER)
  find_program(HOMINGLAB_LLD ld.lld)
  set(HOMINGLAB_LINKER "")
  if(HOMINGLAB_LLD)
    set(HOMINGLAB_LINKER lld)
  endif()
endif()
if(HOMINGLAB_LINKER)
  add_link_options(-fuse-ld=${HOMINGLAB_LINKER})
endif()
# HOMINGLAB_UNITY_BUILD=ON compiles each target's sources in batches of 8 (CMake's unity
# build): the heavy shared headers (Eigen, OpenCV, nlohmann/json, CLI11, GoogleTest) are parsed
# once per batch instead of once per file, which halves a clean build (README, "CI stage
# times"). Off by default, because an edit then recompiles its whole batch; CI turns it on.
# It needs every file's internal names (anonymous namespaces) to differ from its neighbours'.
option(HOMINGLAB_UNITY_BUILD "compile each target's sources in batches (faster clean builds)" OFF)
if(HOMINGLAB_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()
find_program(HOMINGLAB_CCACHE ccache)
if(HOMINGLAB_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${HOMINGLAB_CCACHE})
endif()

if(HOMINGLAB_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# hominglab_add_library(NAME SOURCES a.cpp b.cpp DEPS target...)
# Headers are included as "<module>/<file>.h" relative to core/ (or widgets/).
function(hominglab_add_library name)
  cmake_parse_arguments(ARG "" "INCLUDE_ROOT" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(${name} STATIC ${ARG_SOURCES})
  if(NOT ARG_INCLUDE_ROOT)
    set(ARG_INCLUDE_ROOT ${HOMINGLAB_SOURCE_ROOT}/core)
  endif()
  # Installed, the headers keep their "<module>/<file>.h" paths under include/hominglab/
  # (cmake/Install.cmake), so folders such as dataset/ never land in include/ itself.
  target_include_directories(${name} PUBLIC $<BUILD_INTERFACE:${ARG_INCLUDE_ROOT}>
                                            $<BUILD_INTERFACE:${CMAKE_BINARY_DIR}/generated>
                                            $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/hominglab>)
  target_link_libraries(${name} PUBLIC ${ARG_DEPS} PRIVATE ${ARG_PRIVATE_DEPS})
  hominglab_warnings(${name})
endfunction()

# hominglab_add_test(NAME SOURCES a_test.cpp DEPS target... [LABELS l...] [XVFB])
# Each test runs in its own temporary folder (HOMINGLAB_TEST_TMP) and knows the source root.
function(hominglab_add_test name)
  cmake_parse_arguments(ARG "XVFB" "TIMEOUT" "SOURCES;DEPS;LABELS;ENV" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_DEPS} hl_testing GTest::gtest hl_test_main)
  hominglab_warnings(${name})
  set(cmd $<TARGET_FILE:${name}>)
  if(ARG_XVFB)
    set(cmd xvfb-run -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:${name}>)
  endif()
  add_test(NAME ${name} COMMAND ${cmd})
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 600)
  endif()
  set_tests_properties(${name} PROPERTIES TIMEOUT ${ARG_TIMEOUT} LABELS "${ARG_LABELS}" SKIP_RETURN_CODE 77
    ENVIRONMENT "HOMINGLAB_SOURCE_ROOT=${HOMINGLAB_SOURCE_ROOT};${ARG_ENV}")
  get_property(deferred DIRECTORY PROPERTY HOMINGLAB_TIMEOUTS_SCALED)
  if(HOMINGLAB_SANITIZE AND NOT deferred)
    set_property(DIRECTORY PROPERTY HOMINGLAB_TIMEOUTS_SCALED ON)
    cmake_language(DEFER CALL hominglab_scale_timeouts)
  endif()
endfunction()

# Under ASan + UBSan programs run 2 to 4 times slower: at the end of each test folder every
# test's TIMEOUT (script tests' too) is tripled. ctest's --timeout cannot do this: it applies
# only to tests that have no TIMEOUT of their own.
function(hominglab_scale_timeouts)
  get_property(tests DIRECTORY PROPERTY TESTS)
  foreach(t IN LISTS tests)
    get_test_property(${t} TIMEOUT seconds)
    if(seconds)
      math(EXPR seconds "${seconds} * 3")
      set_tests_properties(${t} PROPERTIES TIMEOUT ${seconds})
    endif()
  endforeach()
endfunction()
