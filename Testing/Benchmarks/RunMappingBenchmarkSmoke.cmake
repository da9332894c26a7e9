# Runs TxkMappingBenchmark on tiny inputs: it must exit 0 (which includes its Texkit-vs-VTK result
# checks), print the table header and write the CSV.
include("${CMAKE_CURRENT_LIST_DIR}/BenchmarkSmoke.cmake")
texkit_run_benchmark_smoke(--points 10000 --repeat 1 --warmup 0 --csv "${CSV}")
texkit_require_output("${output}" "method +input +points +threads +median ms +M points/s +ratio" "txk plane +sphere")
texkit_require_csv("^method,input,points" 3)
