# txk-carve: a density volume carved out of wood or marble, rendered to PNG. The scene pieces are
# a library the demo gallery links too.
add_library(TexkitCarveScene STATIC TxkCarveScene.cxx TxkNIfTICheck.cxx)
target_include_directories(TexkitCarveScene PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(TexkitCarveScene
  PUBLIC
    VTK::CommonCore VTK::RenderingCore Texkit::FiltersProcedural
  PRIVATE
    Texkit::FiltersCarving
    VTK::CommonDataModel VTK::IOImage VTK::ImagingGeneral VTK::RenderingOpenGL2 VTK::RenderingVolume
    VTK::RenderingVolumeOpenGL2 VTK::zlib)
# The GPU ray caster is created in this library: its OpenGL override must be registered here.
vtk_module_autoinit(TARGETS TexkitCarveScene MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)

add_executable(txk-carve txk-carve.cxx)
target_link_libraries(txk-carve PRIVATE
  TexkitCarveScene Texkit::FiltersCarving Texkit::FiltersProcedural
  VTK::CommonCore VTK::CommonDataModel VTK::CommonExecutionModel VTK::IOImage VTK::ImagingCore
  VTK::RenderingCore
  VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
vtk_module_autoinit(TARGETS txk-carve MODULES VTK::RenderingOpenGL2 VTK::RenderingVolumeOpenGL2)
install(TARGETS txk-carve RUNTIME DESTINATION "${CMAKE_INSTALL_BINDIR}")

if (BUILD_TESTING)
  # The NIfTI check against files VTK writes, damaged ones, and VTK's reader on what passes.
  add_executable(TestTxkNIfTICheck TestTxkNIfTICheck.cxx)
  target_link_libraries(TestTxkNIfTICheck PRIVATE
    TexkitCarveScene TexkitTestSupport Texkit::FiltersCarving GTest::gtest GTest::gtest_main
    VTK::CommonCore VTK::CommonDataModel VTK::IOImage VTK::zlib)
  file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Temporary/txk-carve")
  target_compile_definitions(TestTxkNIfTICheck PRIVATE
    TEXKIT_TEST_TEMP_DIR="${CMAKE_BINARY_DIR}/Testing/Temporary/txk-carve")
  gtest_discover_tests(TestTxkNIfTICheck
    TEST_PREFIX "app."
    PROPERTIES LABELS unit
    DISCOVERY_TIMEOUT 60)
  # --help documents every option; a small phantom carved end to end prints its voxel counts.
  add_test(NAME app.txk-carve-help COMMAND txk-carve --help)
  set_tests_properties(app.txk-carve-help PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "Usage: txk-carve.*--cutaway.*--plane.*--no-reference")
  file(MAKE_DIRECTORY "${CMAKE_BINARY_DIR}/Testing/Temporary/txk-carve")
  add_test(NAME app.txk-carve-phantom
    COMMAND txk-carve --phantom 40 --cutaway --size 160,120
      --output "${CMAKE_BINARY_DIR}/Testing/Temporary/txk-carve/phantom.png")
  set_tests_properties(app.txk-carve-phantom PROPERTIES LABELS image RESOURCE_LOCK texkit-x-display
    PASS_REGULAR_EXPRESSION "voxels: 64000 total, [0-9]+ visible .*texture evaluated at [0-9]+.*saved: .*wrote")
  add_test(NAME app.txk-carve-bad-option COMMAND txk-carve --phantom 1 --output x.png)
  set_tests_properties(app.txk-carve-bad-option PROPERTIES LABELS unit WILL_FAIL TRUE)
  # A plane without a normal cuts nothing: refused (it gave the uncut picture).
  add_test(NAME app.txk-carve-zero-plane-normal
    COMMAND txk-carve --phantom 40 --plane 0,0,0,0,0,0 --output x.png)
  set_tests_properties(app.txk-carve-zero-plane-normal PROPERTIES LABELS unit
    PASS_REGULAR_EXPRESSION "normal that is not zero")
endif ()
