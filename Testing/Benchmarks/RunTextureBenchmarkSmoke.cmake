# Runs TxkTextureBenchmark tiny (32x32 pixels, one repeat): it must exit 0, print the table header
# and a Texkit and an OpenImageIO row, and write the CSV, plot and montage. Timings are not looked at.
file(REMOVE "${CSV}" "${PLOT}" "${MONTAGE}")
execute_process(
  COMMAND "${BENCHMARK}" --size 32 --repeat 1 --threads 2 --temp "${TEMP}"
    --csv "${CSV}" --plot "${PLOT}" --montage "${MONTAGE}"
  RESULT_VARIABLE status
  OUTPUT_VARIABLE output
  ERROR_VARIABLE errors)
message("${output}")
if (errors)
  message("stderr:\n${errors}")
endif ()
if (NOT status EQUAL 0)
  message(FATAL_ERROR "TxkTextureBenchmark exited with ${status}")
endif ()
if (NOT output MATCHES "scene +lib +method +ns/scan +ns/rand +M/s all +dB area +max +dB gauss +max +MB")
  message(FATAL_ERROR "TxkTextureBenchmark did not print the table header")
endif ()
if (NOT output MATCHES "txk +anisotropic 16" OR NOT output MATCHES "oiio +anisotropic")
  message(FATAL_ERROR "TxkTextureBenchmark printed no Texkit or no OpenImageIO row")
endif ()
foreach (file IN ITEMS "${CSV}" "${PLOT}" "${MONTAGE}")
  if (NOT EXISTS "${file}")
    message(FATAL_ERROR "TxkTextureBenchmark did not write ${file}")
  endif ()
endforeach ()
file(STRINGS "${CSV}" csv_lines)
list(LENGTH csv_lines csv_count)
list(GET csv_lines 0 csv_header)
if (NOT csv_header MATCHES "^scene,engine,method" OR csv_count LESS 18)
  message(FATAL_ERROR "TxkTextureBenchmark's CSV has no header or too few rows")
endif ()
