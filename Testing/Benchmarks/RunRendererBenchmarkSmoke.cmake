# Runs TxkRendererBenchmark tiny (64x64 pixels, one frame per row; needs an X display, e.g. ctest
# under xvfb-run -a): it must exit 0, print the table with Texkit and vtkTexture rows and write the
# CSV. Timings are not looked at.
file(REMOVE "${CSV}")
execute_process(
  COMMAND "${BENCHMARK}" --size 64 --repeat 1 --temp "${TEMP}" --csv "${CSV}"
  RESULT_VARIABLE status
  OUTPUT_VARIABLE output
  ERROR_VARIABLE errors)
message("${output}")
if (errors)
  message("stderr:\n${errors}")
endif ()
if (NOT status EQUAL 0)
  message(FATAL_ERROR "TxkRendererBenchmark exited with ${status}")
endif ()
if (NOT output MATCHES "lib +method +ms/frame +dB area +max")
  message(FATAL_ERROR "TxkRendererBenchmark did not print the table header")
endif ()
if (NOT output MATCHES "txk +anisotropic 16" OR NOT output MATCHES "vtk +vtkTexture mipmap")
  message(FATAL_ERROR "TxkRendererBenchmark printed no Texkit or no vtkTexture row")
endif ()
if (NOT EXISTS "${CSV}")
  message(FATAL_ERROR "TxkRendererBenchmark did not write ${CSV}")
endif ()
file(STRINGS "${CSV}" csv_lines)
list(LENGTH csv_lines csv_count)
if (csv_count LESS 7)
  message(FATAL_ERROR "TxkRendererBenchmark's CSV has too few rows")
endif ()
