# Runs TxkVolumeBenchmark on a 32^3 grid: it must exit 0 (which includes its check that every
# trilinear method agrees with the plain loop on the dense grid), print the targets and write the CSV.
include("${CMAKE_CURRENT_LIST_DIR}/BenchmarkSmoke.cmake")
texkit_run_benchmark_smoke(--size 32 --lookups 20000 --repeat 1 --csv "${CSV}")
texkit_require_output("${output}" "texkit sparse" "openvdb box" "vtkImageInterpolator" "vtkProbeFilter"
  "MultiResGrid" "texkit lazy" "Targets")
# 2 scenes x 2 orders x 2 thread counts x 6 methods, plus the pyramid rows.
texkit_require_csv("^section,scene,order,method" 50)
