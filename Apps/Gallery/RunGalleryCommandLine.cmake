# txk-gallery's command line: --help prints the usage on standard output with status 0 and
# renders nothing; an unknown option and an option missing its value give status 2 and the
# usage on standard error.
execute_process(COMMAND "${GALLERY}" --help
  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if (NOT status EQUAL 0 OR NOT out MATCHES "Usage: txk-gallery" OR NOT out MATCHES "--list"
    OR out MATCHES "wrote")
  message(FATAL_ERROR "--help: exit status ${status} (expected 0)\n${out}\n${err}")
endif ()
foreach (arguments "--frobnicate" "--output")
  execute_process(COMMAND "${GALLERY}" ${arguments}
    RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if (NOT status EQUAL 2 OR NOT err MATCHES "'${arguments}'" OR NOT err MATCHES "Usage: txk-gallery"
      OR out MATCHES "wrote")
    message(FATAL_ERROR "${arguments}: exit status ${status} (expected 2)\n${out}\n${err}")
  endif ()
endforeach ()
