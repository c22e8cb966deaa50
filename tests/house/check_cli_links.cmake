# Fails if hominglab-cli is linked against Qt or VTK libraries.
execute_process(COMMAND ldd ${BINARY} OUTPUT_VARIABLE out RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "ldd failed on ${BINARY}")
endif()
if(out MATCHES "libQt|libvtk")
  message(FATAL_ERROR "hominglab-cli links Qt or VTK:\n${out}")
endif()
message(STATUS "hominglab-cli links neither Qt nor VTK")
