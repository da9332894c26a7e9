# txk: Texkit's VTK-free kernel library (C++17, GLM). Small value types and pure functions.
add_library(txkKernel
  src/Atlas.cpp
  src/AtlasAttach.cpp
  src/AtlasConformal.cpp
  src/AtlasEvaluate.cpp
  src/AtlasInjective.cpp
  src/AtlasPack.cpp
  src/BoxMapping.cpp
  src/ColorSpline.cpp
  src/ChartSplit.cpp
  src/CylinderMapping.cpp
  src/EnvironmentMap.cpp
  src/Footprint.cpp
  src/FractalNoise.cpp
  src/FrameFit.cpp
  src/GradientNoise.cpp
  src/Hypertexture.cpp
  src/IntermediateSurface.cpp
  src/MappingFrame.cpp
  src/MipPyramid.cpp
  src/PlaneMapping.cpp
  src/PolygonTriangulation.cpp
  src/SeamSplit.cpp
  src/SolidPatterns.cpp
  src/SphereMapping.cpp
  src/SurfaceDetail.cpp
  src/TextureApplication.cpp
  src/TextureImage.cpp
  src/TextureSampler.cpp
  src/DenseVolume.cpp
  src/SparseVolume.cpp
  src/VolumeFootprint.cpp
  src/VolumeGeometry.cpp
  src/VolumeMipSampler.cpp
  src/VolumePyramid.cpp)
add_library(Texkit::Kernel ALIAS txkKernel)
set_target_properties(txkKernel PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  EXPORT_NAME Kernel)
target_compile_features(txkKernel PUBLIC cxx_std_17)
target_include_directories(txkKernel PUBLIC
  "$<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/texkit>")
target_link_libraries(txkKernel PUBLIC glm::glm)
target_link_libraries(txkKernel PRIVATE Eigen3::Eigen)

install(TARGETS txkKernel EXPORT TexkitTargets
  ARCHIVE DESTINATION "${CMAKE_INSTALL_LIBDIR}"
  LIBRARY DESTINATION "${CMAKE_INSTALL_LIBDIR}")
install(DIRECTORY include/txk DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}/texkit")

if (BUILD_TESTING)
  add_subdirectory(Testing)
endif ()
