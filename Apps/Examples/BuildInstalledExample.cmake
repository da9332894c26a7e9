# Installs the Texkit build into a scratch prefix, then configures, builds and runs the C++ example
# as an outside project would: find_package(Texkit) against that prefix.
file(REMOVE_RECURSE "${WORK_DIR}")
set(prefix "${WORK_DIR}/prefix")
execute_process(COMMAND "${CMAKE_COMMAND}" --install "${BUILD_DIR}" --prefix "${prefix}"
  RESULT_VARIABLE rc OUTPUT_QUIET)
if (rc)
  message(FATAL_ERROR "installing Texkit failed: ${rc}")
endif ()
execute_process(COMMAND "${CMAKE_COMMAND}" -G "${GENERATOR}" -S "${SOURCE_DIR}" -B "${WORK_DIR}/build"
  "-DTexkit_DIR=${prefix}/lib/cmake/Texkit" RESULT_VARIABLE rc)
if (rc)
  message(FATAL_ERROR "configuring the example against the installed Texkit failed: ${rc}")
endif ()
execute_process(COMMAND "${CMAKE_COMMAND}" --build "${WORK_DIR}/build" RESULT_VARIABLE rc)
if (rc)
  message(FATAL_ERROR "building the example failed: ${rc}")
endif ()
execute_process(COMMAND "${WORK_DIR}/build/txk-example-plane-map" "${TEXTURE}" "${WORK_DIR}/out.vtp"
  RESULT_VARIABLE rc)
if (rc)
  message(FATAL_ERROR "running the example failed: ${rc}")
endif ()
