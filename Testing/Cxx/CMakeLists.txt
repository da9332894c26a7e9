# GoogleTest tests of the VTK filters and readers (no rendering).
add_library(TexkitTestSupport STATIC TxkMessageCatcher.cxx)
target_include_directories(TexkitTestSupport PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(TexkitTestSupport PUBLIC VTK::CommonCore)

function (texkit_add_vtk_gtest name)
  add_executable(${name} ${name}.cxx)
  target_link_libraries(${name} PRIVATE TexkitTestSupport GTest::gtest GTest::gtest_main ${ARGN})
  target_compile_definitions(${name} PRIVATE TEXKIT_TEST_TEMP_DIR="${TEXKIT_TEST_TEMP_DIR}")
  gtest_discover_tests(${name}
    TEST_PREFIX "vtk."
    PROPERTIES LABELS unit
    DISCOVERY_TIMEOUT 60)
endfunction ()

texkit_add_vtk_gtest(TestTxkTextureMapToPlane
  Texkit::FiltersTexture VTK::CommonCore VTK::CommonDataModel VTK::FiltersSources)
texkit_add_vtk_gtest(TestTxkTextureMapToCylinder
  Texkit::FiltersTexture VTK::CommonCore VTK::CommonDataModel VTK::FiltersSources)
texkit_add_vtk_gtest(TestTxkTextureMapToSphere
  Texkit::FiltersTexture VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersSources)
texkit_add_vtk_gtest(TestTxkImageReader
  Texkit::IOImage VTK::CommonCore VTK::CommonDataModel OpenImageIO::OpenImageIO)
texkit_add_vtk_gtest(TestTxkSeamSplitter
  Texkit::FiltersTexture VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersSources)
texkit_add_vtk_gtest(TestTxkTwoStageTextureMap
  Texkit::FiltersTexture VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::FiltersSources)
texkit_add_vtk_gtest(TestTxkAutomaticFrameScales
  Texkit::FiltersTexture VTK::CommonCore VTK::CommonDataModel VTK::FiltersSources)
texkit_add_vtk_gtest(TestTxkAxisMapsFarFromTheOrigin
  Texkit::FiltersTexture VTK::CommonCore VTK::CommonDataModel VTK::CommonMath VTK::FiltersSources)
texkit_add_vtk_gtest(TestTxkApplyTexture
  Texkit::FiltersTexture Texkit::Kernel VTK::CommonCore VTK::CommonDataModel VTK::FiltersSources)
texkit_add_vtk_gtest(TestTxkMappingFastPaths
  Texkit::FiltersTexture VTK::CommonCore VTK::CommonDataModel VTK::FiltersSources)
texkit_add_vtk_gtest(TestTxkPyramidFile
  Texkit::FiltersTexture Texkit::IOImage VTK::CommonCore VTK::CommonDataModel OpenImageIO::OpenImageIO)
texkit_add_vtk_gtest(TestTxkDistributedFrames
  Texkit::FiltersTexture VTK::CommonCore VTK::CommonDataModel VTK::CommonTransforms VTK::FiltersCore
  VTK::FiltersGeneral VTK::FiltersSources VTK::ImagingCore)
texkit_add_vtk_gtest(TestTxkImageReaderExtent
  Texkit::IOImage VTK::CommonCore VTK::CommonDataModel OpenImageIO::OpenImageIO)
texkit_add_vtk_gtest(TestTxkOpenVDB
  Texkit::IOOpenVDB VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel OpenVDB::openvdb)
texkit_add_vtk_gtest(TestTxkSheppLoganSource
  Texkit::FiltersCarving VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel)
texkit_add_vtk_gtest(TestTxkCarveVolume
  Texkit::FiltersCarving Texkit::FiltersProcedural VTK::CommonCore VTK::CommonDataModel
  VTK::CommonExecutionModel VTK::CommonMath)
texkit_add_vtk_gtest(TestTxkCarveSurface
  Texkit::FiltersCarving VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel
  VTK::FiltersCore)
texkit_add_vtk_gtest(TestTxkProbeVolumeTexture
  Texkit::FiltersVolume VTK::CommonCore VTK::CommonDataModel VTK::FiltersCore VTK::ImagingCore)
texkit_add_vtk_gtest(TestTxkProcedural
  Texkit::FiltersProcedural VTK::CommonCore VTK::CommonDataModel VTK::CommonMath VTK::FiltersSources)
texkit_add_vtk_gtest(TestTxkTextureAtlas
  Texkit::FiltersAtlas VTK::CommonComputationalGeometry VTK::CommonCore VTK::CommonDataModel
  VTK::FiltersSources)
texkit_add_vtk_gtest(TestTxkImageSolidTexture
  Texkit::FiltersVolume Texkit::FiltersProcedural Texkit::FiltersCarving Texkit::IOOpenVDB
  VTK::CommonCore VTK::CommonDataModel VTK::FiltersSources VTK::ImagingCore)
texkit_add_vtk_gtest(TestTxkSurfaceDetail
  Texkit::FiltersTexture VTK::CommonCore VTK::CommonDataModel VTK::FiltersSources)
texkit_add_vtk_gtest(TestTxkEnvironmentMap
  Texkit::FiltersTexture VTK::CommonCore VTK::CommonDataModel VTK::FiltersSources)
