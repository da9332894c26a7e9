# Runs TxkTextureBenchmark tiny (32x32 pixels, one repeat): it must exit 0, print the table header
# and a Texkit and an OpenImageIO row, and write the CSV, plot and montage.
include("${CMAKE_CURRENT_LIST_DIR}/BenchmarkSmoke.cmake")
set(TEXKIT_SMOKE_OUTPUT_FILES "${PLOT}" "${MONTAGE}")
texkit_run_benchmark_smoke(--size 32 --repeat 1 --threads 2 --temp "${TEMP}"
  --csv "${CSV}" --plot "${PLOT}" --montage "${MONTAGE}")
texkit_require_output("${output}"
  "scene +lib +method +ns/scan +ns/rand +M/s all +dB area +max +dB gauss +max +MB"
  "txk +anisotropic 16" "oiio +anisotropic")
foreach (file IN ITEMS "${PLOT}" "${MONTAGE}")
  if (NOT EXISTS "${file}")
    message(FATAL_ERROR "TxkTextureBenchmark did not write ${file}")
  endif ()
endforeach ()
texkit_require_csv("^scene,engine,method" 18)
