# The README's C++ example, built here against the built modules; the 'unit' test example.cxx-installed
# also builds it as an outside project against an installed Texkit.
add_subdirectory(CxxPlaneMap)

if (BUILD_TESTING)
  add_test(NAME example.cxx-built
    COMMAND txk-example-plane-map "${CMAKE_SOURCE_DIR}/Data/Textures/uv-grid.png"
      "${TEXKIT_TEST_TEMP_DIR}/example-built.vtp")
  set_tests_properties(example.cxx-built PROPERTIES LABELS unit PASS_REGULAR_EXPRESSION "u in \\[")

  add_test(NAME example.cxx-installed
    COMMAND "${CMAKE_COMMAND}"
      -DBUILD_DIR=${CMAKE_BINARY_DIR}
      -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/CxxPlaneMap
      -DWORK_DIR=${TEXKIT_TEST_TEMP_DIR}/example-installed
      -DTEXTURE=${CMAKE_SOURCE_DIR}/Data/Textures/uv-grid.png
      -DGENERATOR=${CMAKE_GENERATOR}
      -P "${CMAKE_CURRENT_SOURCE_DIR}/BuildInstalledExample.cmake")
  set_tests_properties(example.cxx-installed PROPERTIES LABELS unit TIMEOUT 600
    PASS_REGULAR_EXPRESSION "u in \\[")
endif ()
