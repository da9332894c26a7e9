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

# Procedural textures: aliasing of point-sampled vs band-limited vs supersampled fBm and marble on a
# minified plane against a supersampled reference, and ns per evaluation (TxkProceduralBenchmark.cxx).
add_executable(TxkProceduralBenchmark TxkProceduralBenchmark.cxx)
target_link_libraries(TxkProceduralBenchmark PRIVATE Texkit::Kernel Threads::Threads)
add_test(NAME bench-smoke.TxkProceduralBenchmark
  COMMAND "${CMAKE_COMMAND}"
    "-DBENCHMARK=$<TARGET_FILE:TxkProceduralBenchmark>"
    "-DCSV=${TEXKIT_TEST_TEMP_DIR}/TxkProceduralBenchmark-smoke.csv"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunProceduralBenchmarkSmoke.cmake")
set_tests_properties(bench-smoke.TxkProceduralBenchmark PROPERTIES LABELS bench-smoke TIMEOUT 60)

# Bump and normal maps against the analytic normal of a displaced plane, and ns per point
# (TxkSurfaceDetailBenchmark.cxx).
add_executable(TxkSurfaceDetailBenchmark TxkSurfaceDetailBenchmark.cxx)
target_link_libraries(TxkSurfaceDetailBenchmark PRIVATE Texkit::Kernel)
add_test(NAME bench-smoke.TxkSurfaceDetailBenchmark COMMAND TxkSurfaceDetailBenchmark --smoke)
set_tests_properties(bench-smoke.TxkSurfaceDetailBenchmark PROPERTIES LABELS bench-smoke TIMEOUT 60)

# Environment-map lookups of a mirror sphere against a supersampled reference, and ns per point
# (TxkEnvironmentMapBenchmark.cxx).
add_executable(TxkEnvironmentMapBenchmark TxkEnvironmentMapBenchmark.cxx)
target_link_libraries(TxkEnvironmentMapBenchmark PRIVATE Texkit::Kernel)
add_test(NAME bench-smoke.TxkEnvironmentMapBenchmark COMMAND TxkEnvironmentMapBenchmark --smoke)
set_tests_properties(bench-smoke.TxkEnvironmentMapBenchmark PROPERTIES LABELS bench-smoke TIMEOUT 60)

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

# Texkit's texture atlas on real and analytic meshes, next to xatlas's figures (TxkAtlasBenchmark.cxx).
add_executable(TxkAtlasBenchmark TxkAtlasBenchmark.cxx)
target_link_libraries(TxkAtlasBenchmark PRIVATE
  Texkit::Kernel Texkit::FiltersTexture VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::IOGeometry VTK::IOImage
  VTK::IOPLY)
add_test(NAME bench-smoke.TxkAtlasBenchmark
  COMMAND "${CMAKE_COMMAND}"
    "-DBENCHMARK=$<TARGET_FILE:TxkAtlasBenchmark>"
    "-DCSV=${TEXKIT_TEST_TEMP_DIR}/TxkAtlasBenchmark-smoke.csv"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunAtlasBenchmarkSmoke.cmake")
set_tests_properties(bench-smoke.TxkAtlasBenchmark PROPERTIES LABELS bench-smoke TIMEOUT 120)

# 3D texture lookups and 3D pyramids against vtkImageInterpolator, vtkProbeFilter and OpenVDB
# (see TxkVolumeBenchmark.cxx).
add_executable(TxkVolumeBenchmark TxkVolumeBenchmark.cxx)
target_link_libraries(TxkVolumeBenchmark PRIVATE
  Texkit::Kernel OpenVDB::openvdb Threads::Threads
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::ImagingCore)
if (CMAKE_BUILD_TYPE)
  target_compile_definitions(TxkVolumeBenchmark PRIVATE TXK_BENCHMARK_BUILD_TYPE="${CMAKE_BUILD_TYPE}")
endif ()
add_test(NAME bench-smoke.TxkVolumeBenchmark
  COMMAND "${CMAKE_COMMAND}"
    "-DBENCHMARK=$<TARGET_FILE:TxkVolumeBenchmark>"
    "-DCSV=${TEXKIT_TEST_TEMP_DIR}/TxkVolumeBenchmark-smoke.csv"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunVolumeBenchmarkSmoke.cmake")
set_tests_properties(bench-smoke.TxkVolumeBenchmark PROPERTIES LABELS bench-smoke TIMEOUT 120)

# A whole picture of the texture benchmark's scene (a): vtkTxkTextureRenderer against VTK's
# vtkTexture in a real render window, frame time and PSNR against the same reference
# (TxkRendererBenchmark.cxx). Needs an X display (xvfb-run -a).
add_executable(TxkRendererBenchmark TxkRendererBenchmark.cxx)
target_link_libraries(TxkRendererBenchmark PRIVATE
  Texkit::FiltersTexture
  VTK::CommonCore VTK::CommonDataModel VTK::RenderingCore VTK::RenderingOpenGL2)
vtk_module_autoinit(TARGETS TxkRendererBenchmark MODULES VTK::RenderingOpenGL2)
add_test(NAME bench-smoke.TxkRendererBenchmark
  COMMAND "${CMAKE_COMMAND}"
    "-DBENCHMARK=$<TARGET_FILE:TxkRendererBenchmark>"
    "-DTEMP=${TEXKIT_TEST_TEMP_DIR}/TxkRendererBenchmark-smoke"
    "-DCSV=${TEXKIT_TEST_TEMP_DIR}/TxkRendererBenchmark-smoke.csv"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/RunRendererBenchmarkSmoke.cmake")
set_tests_properties(bench-smoke.TxkRendererBenchmark PROPERTIES
  LABELS bench-smoke TIMEOUT 120 RESOURCE_LOCK texkit-x-display)

# Issue 5: accuracy of minified 3D lookups (nearest, trilinear, 3D pyramid) against a supersampled
# reference, and the pyramid's build cost (TxkVolumeAccuracy.cxx; prints, tests nothing but that it runs).
add_executable(TxkVolumeAccuracy TxkVolumeAccuracy.cxx)
target_link_libraries(TxkVolumeAccuracy PRIVATE Texkit::Kernel)
add_test(NAME bench-smoke.TxkVolumeAccuracy COMMAND TxkVolumeAccuracy --size 32 --quick)
set_tests_properties(bench-smoke.TxkVolumeAccuracy PROPERTIES LABELS bench-smoke TIMEOUT 120)
