# Fails if the AVX2 object (core/homing/dense_update_avx2.cpp) defines a code or data symbol
# that another object could also define, i.e. one the linker might pick for the default build
# and run on a CPU without AVX2: only its own functions and the renamed Eigen may appear.
execute_process(COMMAND nm -C --defined-only ${OBJECTS} OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "nm failed on ${OBJECTS}")
endif()
string(REPLACE "\n" ";" lines "${out}")
set(bad "")
foreach(line IN LISTS lines)
  # Global (T, D, B, R) and weak (W, V, u) definitions; local ones (t, d, r, ...) cannot clash.
  if(line MATCHES "^[0-9a-f]+ [TDBRWVu] (.*)$")
    set(name "${CMAKE_MATCH_1}")
    # A name that involves the renamed Eigen (its functions, guard variables, std templates
    # over its types) exists in no other object.
    if(NOT name MATCHES "hl_eigen_avx2::|^hl::detail::dense[A-Za-z]+Avx2\\(|^DW\\.ref\\.__gxx_personality_v0$")
      list(APPEND bad "${name}")
    endif()
  endif()
endforeach()
if(bad)
  list(JOIN bad "\n  " text)
  message(FATAL_ERROR "the AVX2 object defines shared symbols outside its namespace:\n  ${text}")
endif()
message(STATUS "the AVX2 object defines nothing another object could share")
