add_executable(txkKernelTests
  TestAtlas.cpp
  TestAtlasInjective.cpp
  TestAtlasRectangle.cpp
  TestChartSplit.cpp
  TestCylinderMapping.cpp
  TestEnvironmentMap.cpp
  TestFastMath.cpp
  TestFootprint.cpp
  TestFrameFit.cpp
  TestGradientNoise.cpp
  TestIntermediateSurface.cpp
  TestMipPyramid.cpp
  TestPlaneMapping.cpp
  TestPolygonTriangulation.cpp
  TestSeamSplit.cpp
  TestSolidPatterns.cpp
  TestSphereMapping.cpp
  TestSurfaceDetail.cpp
  TestTextureApplication.cpp
  TestTextureImage.cpp
  TestTextureSampler.cpp
  TestVolumeFootprint.cpp
  TestVolumeGeometry.cpp
  TestVolumePyramid.cpp
  TestVolumeSampler.cpp)
target_link_libraries(txkKernelTests PRIVATE Texkit::Kernel GTest::gtest GTest::gtest_main)
# TestAtlasInjective and TestAtlasRectangle test internal pieces of the atlas (src/AtlasInternal.h);
# TestAtlas checks atlases with its pair search alone.
target_include_directories(txkKernelTests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}/../src")
# The mip pyramid tests start std::threads.
find_package(Threads REQUIRED)
target_link_libraries(txkKernelTests PRIVATE Threads::Threads)
# One ctest entry per GoogleTest case, labelled 'unit'.
gtest_discover_tests(txkKernelTests
  TEST_PREFIX "kernel."
  PROPERTIES LABELS unit
  DISCOVERY_TIMEOUT 60)
