# Runs TxkRendererBenchmark tiny (64x64 pixels, one frame per row; needs an X display, e.g. ctest
# under xvfb-run -a): it must exit 0, print the table with Texkit and vtkTexture rows and write the CSV.
include("${CMAKE_CURRENT_LIST_DIR}/BenchmarkSmoke.cmake")
texkit_run_benchmark_smoke(--size 64 --repeat 1 --temp "${TEMP}" --csv "${CSV}")
texkit_require_output("${output}" "lib +method +ms/frame +dB area +max" "txk +anisotropic 16"
  "vtk +vtkTexture mipmap")
texkit_require_csv("." 7)
