# Runs TxkVolumeBenchmark on a 32^3 grid: it must exit 0 (which includes its check that every
# trilinear method agrees with the plain loop on the dense grid), print the targets and write the CSV.
# Timings are not looked at.
file(REMOVE "${CSV}")
execute_process(
  COMMAND "${BENCHMARK}" --size 32 --lookups 20000 --repeat 1 --csv "${CSV}"
  RESULT_VARIABLE status
  OUTPUT_VARIABLE output
  ERROR_VARIABLE errors)
message("${output}")
if (errors)
  message("stderr:\n${errors}")
endif ()
if (NOT status EQUAL 0)
  message(FATAL_ERROR "TxkVolumeBenchmark exited with ${status}")
endif ()
foreach (expected "texkit sparse" "openvdb box" "vtkImageInterpolator" "vtkProbeFilter" "MultiResGrid"
    "texkit lazy" "Targets")
  if (NOT output MATCHES "${expected}")
    message(FATAL_ERROR "TxkVolumeBenchmark printed no '${expected}' row")
  endif ()
endforeach ()
if (NOT EXISTS "${CSV}")
  message(FATAL_ERROR "TxkVolumeBenchmark wrote no CSV file ${CSV}")
endif ()
file(STRINGS "${CSV}" csv_lines)
list(LENGTH csv_lines csv_count)
list(GET csv_lines 0 csv_header)
# 2 scenes x 2 orders x 2 thread counts x 6 methods, plus the pyramid rows.
if (NOT csv_header MATCHES "^section,scene,order,method" OR csv_count LESS 50)
  message(FATAL_ERROR "TxkVolumeBenchmark's CSV has no header or too few rows (${csv_count})")
endif ()
