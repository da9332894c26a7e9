# Runs TxkAtlasBenchmark on its two small inputs: it must exit 0 (no failed atlas, no flipped
# triangle, no overlap), print the table header and a row per input, and write the CSV.
# Timings are not looked at.
file(REMOVE "${CSV}")
execute_process(
  COMMAND "${BENCHMARK}" --smoke --repeat 1 --csv "${CSV}"
  RESULT_VARIABLE status
  OUTPUT_VARIABLE output
  ERROR_VARIABLE errors)
message("${output}")
if (errors)
  message("stderr:\n${errors}")
endif ()
if (NOT status EQUAL 0)
  message(FATAL_ERROR "TxkAtlasBenchmark exited with ${status}")
endif ()
if (NOT output MATCHES "input +triangles +seconds")
  message(FATAL_ERROR "TxkAtlasBenchmark did not print the table header")
endif ()
if (NOT output MATCHES "uv sphere +[0-9]+")
  message(FATAL_ERROR "TxkAtlasBenchmark printed no sphere row")
endif ()
file(STRINGS "${CSV}" csv_lines)
list(LENGTH csv_lines csv_count)
list(GET csv_lines 0 csv_header)
if (NOT csv_header MATCHES "^input,triangles,seconds" OR csv_count LESS 2)
  message(FATAL_ERROR "TxkAtlasBenchmark's CSV has no header or no rows")
endif ()
