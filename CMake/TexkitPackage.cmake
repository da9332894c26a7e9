# find_package(Texkit) support, for the build tree and the install tree alike.
include(CMakePackageConfigHelpers)
set(TEXKIT_CMAKE_DESTINATION "${CMAKE_INSTALL_LIBDIR}/cmake/Texkit")
configure_file("${CMAKE_SOURCE_DIR}/CMake/TexkitConfig.cmake.in"
  "${CMAKE_BINARY_DIR}/${TEXKIT_CMAKE_DESTINATION}/TexkitConfig.cmake" @ONLY)
write_basic_package_version_file(
  "${CMAKE_BINARY_DIR}/${TEXKIT_CMAKE_DESTINATION}/TexkitConfigVersion.cmake"
  VERSION "${PROJECT_VERSION}" COMPATIBILITY SameMajorVersion)
install(FILES
  "${CMAKE_BINARY_DIR}/${TEXKIT_CMAKE_DESTINATION}/TexkitConfig.cmake"
  "${CMAKE_BINARY_DIR}/${TEXKIT_CMAKE_DESTINATION}/TexkitConfigVersion.cmake"
  DESTINATION "${TEXKIT_CMAKE_DESTINATION}")
