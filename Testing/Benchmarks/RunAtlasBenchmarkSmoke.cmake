# Runs TxkAtlasBenchmark on its two small inputs: it must exit 0 (no failed atlas, no flipped
# triangle, no overlap), print the table header and a row per input, and write the CSV.
include("${CMAKE_CURRENT_LIST_DIR}/BenchmarkSmoke.cmake")
texkit_run_benchmark_smoke(--smoke --repeat 1 --csv "${CSV}")
texkit_require_output("${output}" "input +triangles +seconds" "uv sphere +[0-9]+")
texkit_require_csv("^input,triangles,seconds" 2)
