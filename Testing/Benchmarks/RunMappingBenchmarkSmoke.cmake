# Runs TxkMappingBenchmark on tiny inputs: it must exit 0 (which includes its Texkit-vs-VTK result
# checks), print the table header and write the CSV. Timings are not looked at.
file(REMOVE "${CSV}")
execute_process(
  COMMAND "${BENCHMARK}" --points 10000 --repeat 1 --warmup 0 --csv "${CSV}"
  RESULT_VARIABLE status
  OUTPUT_VARIABLE output
  ERROR_VARIABLE errors)
message("${output}")
if (errors)
  message("stderr:\n${errors}")
endif ()
if (NOT status EQUAL 0)
  message(FATAL_ERROR "TxkMappingBenchmark exited with ${status}")
endif ()
if (NOT output MATCHES "method +input +points +threads +median ms +M points/s +ratio")
  message(FATAL_ERROR "TxkMappingBenchmark did not print the table header")
endif ()
if (NOT output MATCHES "txk plane +sphere")
  message(FATAL_ERROR "TxkMappingBenchmark printed no Texkit row")
endif ()
if (NOT EXISTS "${CSV}")
  message(FATAL_ERROR "TxkMappingBenchmark wrote no CSV file ${CSV}")
endif ()
file(STRINGS "${CSV}" csv_lines)
list(LENGTH csv_lines csv_count)
list(GET csv_lines 0 csv_header)
if (NOT csv_header MATCHES "^method,input,points" OR csv_count LESS 3)
  message(FATAL_ERROR "TxkMappingBenchmark's CSV has no header or no rows")
endif ()
