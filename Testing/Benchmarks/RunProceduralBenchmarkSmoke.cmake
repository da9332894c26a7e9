# Runs TxkProceduralBenchmark tiny (32x32 pixels, 4x4 reference, one repeat): it must exit 0, print
# the table header, a row per pattern and method and the evaluation table, and write the CSV.
# Timings and scores are not looked at.
file(REMOVE "${CSV}")
execute_process(
  COMMAND "${BENCHMARK}" --size 32 --reference 4 --repeat 1 --threads 2 --csv "${CSV}"
  RESULT_VARIABLE status
  OUTPUT_VARIABLE output
  ERROR_VARIABLE errors)
message("${output}")
if (errors)
  message("stderr:\n${errors}")
endif ()
if (NOT status EQUAL 0)
  message(FATAL_ERROR "TxkProceduralBenchmark exited with ${status}")
endif ()
if (NOT output MATCHES "pattern +method +ns/pixel +dB all +rms all +dB minif +rms min +minified")
  message(FATAL_ERROR "TxkProceduralBenchmark did not print the table header")
endif ()
foreach (row IN ITEMS "fbm +point" "fbm +band-limited" "marble +point" "marble +band-limited" "marble +super 4x4"
    "fbm 8 octaves, footprint 0")
  if (NOT output MATCHES "${row}")
    message(FATAL_ERROR "TxkProceduralBenchmark printed no '${row}' row")
  endif ()
endforeach ()
if (NOT EXISTS "${CSV}")
  message(FATAL_ERROR "TxkProceduralBenchmark did not write ${CSV}")
endif ()
file(STRINGS "${CSV}" csv_lines)
list(LENGTH csv_lines csv_count)
list(GET csv_lines 0 csv_header)
if (NOT csv_header MATCHES "^pattern,method,ns_per_pixel" OR csv_count LESS 16)
  message(FATAL_ERROR "TxkProceduralBenchmark's CSV has no header or too few rows")
endif ()
