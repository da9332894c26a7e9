# txk-gallery with an output folder it cannot write into (a regular file stands in its place):
# exit status 1, a "cannot write" message, and no "wrote" line.
file(WRITE "${OUTPUT}" "not a folder")
execute_process(COMMAND "${GALLERY}" --output "${OUTPUT}" texture-checker-point
  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if (NOT status EQUAL 1)
  message(FATAL_ERROR "exit status ${status} (expected 1)\n${out}\n${err}")
endif ()
if (NOT err MATCHES "cannot write")
  message(FATAL_ERROR "no 'cannot write' message:\n${err}")
endif ()
if (out MATCHES "wrote")
  message(FATAL_ERROR "reported a picture it did not write:\n${out}")
endif ()
