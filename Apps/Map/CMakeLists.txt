# txk-map: applies a Texkit texture mapping to a mesh file (VTK, VTP, PLY, OBJ, STL in; VTK, VTP,
# PLY, OBJ out).
add_executable(txk-map txk-map.cxx TxkPLYCheck.cxx)
target_link_libraries(txk-map PRIVATE
  Texkit::FiltersTexture
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::FiltersGeometry
  VTK::IOGeometry VTK::IOLegacy VTK::IOPLY VTK::IOXML)
install(TARGETS txk-map RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

if (BUILD_TESTING)
  # Runs txk-map on the assimp sample models and reads the written files back.
  add_executable(TestTxkMap TestTxkMap.cxx)
  target_link_libraries(TestTxkMap PRIVATE
    Texkit::FiltersTexture GTest::gtest GTest::gtest_main
    VTK::CommonCore VTK::CommonDataModel VTK::IOGeometry VTK::IOLegacy VTK::IOPLY VTK::IOXML)
  target_compile_definitions(TestTxkMap PRIVATE
    TXK_MAP_EXECUTABLE="$<TARGET_FILE:txk-map>"
    TEXKIT_ASSIMP_MODELS="/usr/share/assimp/models"
    TEXKIT_TEST_TEMP_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary/txk-map")
  add_dependencies(TestTxkMap txk-map)
  file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Temporary/txk-map")
  gtest_discover_tests(TestTxkMap
    TEST_PREFIX "app."
    PROPERTIES LABELS unit
    DISCOVERY_TIMEOUT 60)
endif ()
