# Shared by the Run*BenchmarkSmoke.cmake scripts: runs a benchmark on a tiny input and checks what every
# benchmark must do (exit 0, print its table, write its CSV). Timings are never looked at.

# Runs ${BENCHMARK} with the given arguments after removing the files it should write; prints its output,
# fails unless it exits 0, and leaves what it printed in ${output}.
macro (texkit_run_benchmark_smoke)
  file(REMOVE "${CSV}" ${TEXKIT_SMOKE_OUTPUT_FILES})
  get_filename_component(_texkit_benchmark_name "${BENCHMARK}" NAME_WE)
  execute_process(
    COMMAND "${BENCHMARK}" ${ARGN}
    RESULT_VARIABLE _texkit_status
    OUTPUT_VARIABLE output
    ERROR_VARIABLE _texkit_errors)
  message("${output}")
  if (_texkit_errors)
    message("stderr:\n${_texkit_errors}")
  endif ()
  if (NOT _texkit_status EQUAL 0)
    message(FATAL_ERROR "${_texkit_benchmark_name} exited with ${_texkit_status}")
  endif ()
endmacro ()

# Fails unless the output matches each pattern (the table header first, then the rows expected).
function (texkit_require_output output)
  foreach (pattern IN LISTS ARGN)
    if (NOT output MATCHES "${pattern}")
      message(FATAL_ERROR "${_texkit_benchmark_name} printed nothing matching '${pattern}'")
    endif ()
  endforeach ()
endfunction ()

# Fails unless ${CSV} exists, its first line matches header_pattern and it has at least min_lines lines.
function (texkit_require_csv header_pattern min_lines)
  if (NOT EXISTS "${CSV}")
    message(FATAL_ERROR "${_texkit_benchmark_name} wrote no CSV file ${CSV}")
  endif ()
  file(STRINGS "${CSV}" csv_lines)
  list(LENGTH csv_lines csv_count)
  list(GET csv_lines 0 csv_header)
  if (NOT csv_header MATCHES "${header_pattern}" OR csv_count LESS min_lines)
    message(FATAL_ERROR "${_texkit_benchmark_name}'s CSV has no header or too few rows (${csv_count})")
  endif ()
endfunction ()
