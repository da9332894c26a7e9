# Benchmarks: Texkit's mappings against VTK's, timed in one program (see TxkMappingBenchmark.cxx).
# Timing is never tested; the bench-smoke test only runs the program on a tiny input.

# Texkit's 2D texture filters against OpenImageIO's TextureSystem (see TxkTextureBenchmark.cxx).
find_package(Threads REQUIRED)
add_executable(TxkTextureBenchmark TxkTextureBenchmark.cxx)
target_link_libraries(TxkTextureBenchmark PRIVATE Texkit::Kernel OpenImageIO::OpenImageIO Threads::Threads)
if (CMAKE_BUILD_TYPE)
  target_compile_definitions(TxkTextureBenchmark PRIVATE TXK_BENCHMARK_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
endif ()
add_test(NAME bench-smoke.TxkTextureBenchmark
  COMMAND "${CMAKE_COMMAND}"
    "-DBENCHMARK=$<TARGET_FILE:TxkTextureBenchmark>"
    "-DTEMP=${TEXKIT_TEST_TEMP_DIR}/TxkTextureBenchmark-smoke"
    "-DCSV=${TEXKIT_TEST_TEMP_DIR}/TxkTextureBenchmark-smoke.csv"
    "-DPLOT=${TEXKIT_TEST_TEMP_DIR}/TxkTextureBenchmark-smoke-plot.png"
    "-DMONTAGE=${TEXKIT_TEST_TEMP_DIR}/TxkTextureBenchmark-smoke-montage.png"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunTextureBenchmarkSmoke.cmake")
set_tests_properties(bench-smoke.TxkTextureBenchmark PROPERTIES LABELS bench-smoke TIMEOUT 300)

find_package(VTK QUIET COMPONENTS FiltersModeling FiltersTexture IOPLY)
if (NOT VTK_FOUND)
  message(STATUS "Texkit: VTK has no FiltersModeling/FiltersTexture/IOPLY; TxkMappingBenchmark is not built.")
  return ()
endif ()

add_executable(TxkMappingBenchmark TxkMappingBenchmark.cxx)
target_link_libraries(TxkMappingBenchmark PRIVATE
  Texkit::FiltersTexture
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  VTK::FiltersCore VTK::FiltersModeling VTK::FiltersSources VTK::FiltersTexture VTK::IOPLY)
if (CMAKE_BUILD_TYPE)
  target_compile_definitions(TxkMappingBenchmark PRIVATE TXK_BENCHMARK_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
endif ()

add_test(NAME bench-smoke.TxkMappingBenchmark
  COMMAND "${CMAKE_COMMAND}"
    "-DBENCHMARK=$<TARGET_FILE:TxkMappingBenchmark>"
    "-DCSV=${TEXKIT_TEST_TEMP_DIR}/TxkMappingBenchmark-smoke.csv"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunMappingBenchmarkSmoke.cmake")
set_tests_properties(bench-smoke.TxkMappingBenchmark PROPERTIES LABELS bench-smoke TIMEOUT 300)
