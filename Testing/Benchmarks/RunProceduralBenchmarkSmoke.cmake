# Runs TxkProceduralBenchmark tiny (32x32 pixels, 4x4 reference, one repeat): it must exit 0, print
# the table header, a row per pattern and method and the evaluation table, and write the CSV.
include("${CMAKE_CURRENT_LIST_DIR}/BenchmarkSmoke.cmake")
texkit_run_benchmark_smoke(--size 32 --reference 4 --repeat 1 --threads 2 --csv "${CSV}")
texkit_require_output("${output}"
  "pattern +method +ns/pixel +dB all +rms all +dB minif +rms min +minified"
  "fbm +point" "fbm +band-limited" "marble +point" "marble +band-limited" "marble +super 4x4"
  "fbm 8 octaves, footprint 0")
texkit_require_csv("^pattern,method,ns_per_pixel" 16)
